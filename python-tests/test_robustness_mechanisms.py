"""The runs of the robustness study (tools/robustness_study.py, seed 2026, 500 runs: the plant's
constants +-30 %, Jacobi half the time, random steps) that each of the two mechanisms behind its
result rescues (docs/paper-notes.md, D19 and D20), run again through the FMUs with the native
master, with and without the mechanism, so that reverting either is seen. Judged by the
yardstick (python-tests/yardstick.py); neither run is within twice the bars (samples at +-u_max
remain): what each mechanism buys is asserted, not a verdict it does not reach."""

import json
import subprocess
import sys

import pytest

from fmusim import REPO
from yardstick import BARS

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


# Arms lighter than Section IV's whose u chatters between +-u_max without the governor.
@pytest.mark.parametrize("index", [346, 305])
def test_the_governor_stops_the_chatter_of_an_arm_with_a_larger_input_gain(index):
    m = run(index)
    off = run(index, "controller.governor.enabled=false")
    assert not m["diverged"] and not off["diverged"]
    chatter = lambda r: max(r["du_per_ms1"], r["du_per_ms2"])  # noqa: E731
    limit = lambda r: max(r["saturated1"], r["saturated2"])  # noqa: E731
    assert chatter(off) > 20 * BARS["du_per_ms"] and limit(off) > 0.5, off
    assert chatter(m) < chatter(off) / 10 and limit(m) < 0.02, m


# Runs in which a re-initialisation with the rates at 0 repeats every sample until the arm is
# lost (--set controller.supervisor.reinit_rates=false on the whole study: the two that diverge;
# which runs lose the arm so depends on the last bits of the models' arithmetic).
@pytest.mark.parametrize("index", [189, 494])
def test_rates_from_y_end_the_reinitialisation_loop(index):
    m = run(index)
    assert not m["diverged"] and m["supervisor_actions"] < 100, m
    off = run(index, "controller.supervisor.reinit_rates=false")
    assert off["diverged"] and off["supervisor_actions"] > 1000, off
