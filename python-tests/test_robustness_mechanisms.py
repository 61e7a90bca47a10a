"""The runs of the robustness study (tools/robustness_study.py, seed 2026, 500 runs: the plant's
constants +-30 %, Jacobi half the time, random steps) that each of the two mechanisms behind its
result rescues (docs/paper-notes.md, D19 and D20), run again through the FMUs with the native
master: within twice the bars with the default configuration, and not without the mechanism,
so that reverting either is seen."""

import json
import subprocess
import sys

import pytest

from fmusim import REPO

sys.path.insert(0, str(REPO / "tools"))
import robustness_study as study  # noqa: E402

DIST = REPO / "dist"
CASES = study.draw_cases(500, 2026, study.nominal_plant())


def run(index, *changes):
    assert study.COSIM.is_file(), "built by tools/test.sh (cargo build --release -p fmu-cosim)"
    words = study.case_options(CASES[index])
    for change in changes:
        words += ["--set", change]
    r = subprocess.run([str(study.COSIM), "--dist", str(DIST), "--stop", "40", "--metrics", *words],
                       capture_output=True, text=True, timeout=120)
    lines = [line for line in r.stdout.splitlines() if line.startswith("{")]
    assert lines, r.stderr[-2000:]
    m = json.loads(lines[-1])
    assert m["status"] == "finished", m["status"]
    return m


def within(m):
    return not m["diverged"] and all(
        m[f"{key}{j}"] <= 2 * bar for key, bar in study.BARS.items() for j in (1, 2))


# Arms lighter than Section IV's whose u chatters between +-u_max without the governor.
@pytest.mark.parametrize("index", [346, 305])
def test_the_governor_stops_the_chatter_of_an_arm_with_a_larger_input_gain(index):
    m = run(index)
    assert within(m), m
    off = run(index, "controller.governor.enabled=false")
    assert not off["diverged"]
    assert max(off["du_per_ms1"], off["du_per_ms2"]) > 4 * study.BARS["du_per_ms"], off
    assert max(m["du_per_ms1"], m["du_per_ms2"]) < study.BARS["du_per_ms"], m


# The run in which a re-initialisation with the rates at 0 repeats every sample until the arm is
# lost (runs 40 and 87 did too while the models took sin, exp, ... from the C library: which runs
# lose the arm so depends on the last bits).
@pytest.mark.parametrize("index", [494])
def test_rates_from_y_end_the_reinitialisation_loop(index):
    m = run(index)
    assert within(m), m
    assert m["supervisor_actions"] < 100, m
    off = run(index, "controller.supervisor.reinit_rates=false")
    assert off["diverged"] and off["supervisor_actions"] > 1000, off
