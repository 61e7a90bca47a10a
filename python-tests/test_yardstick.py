"""The yardstick lives in the master (yardstick.py, crates/yardstick): the figures are the link
angles against the reference the user asked for, computed from what the controller was given,
and a run whose controller moved its reference is outside the bars whatever its figures."""

import json
import math
import re
import subprocess

import numpy as np
import pytest

import yardstick
from closed_loop import metrics, schedule, simulate
from fmusim import DIST, REPO, fmu_path

COSIM = REPO / "target" / "release" / "fmu-cosim"
HEADLINE = {"disturbance.atan_gain": 0.01}


def native(*args):
    assert COSIM.is_file(), "built by tools/test.sh (cargo build --release -p fmu-cosim)"
    r = subprocess.run([str(COSIM), "--dist", str(DIST), "--metrics", *args], capture_output=True, text=True)
    lines = [line for line in r.stdout.splitlines() if line.startswith("{")]
    assert lines, r.stderr[-2000:]
    return json.loads(lines[-1])


def step_response(x):
    return 1.0 - math.exp(-x) * (1.0 + x + 0.5 * x * x)


def test_the_square_wave_reference_is_the_closed_form_of_section_iv():
    spec = yardstick.reference_spec(fmu_path("FlexibleJointController"))
    assert spec["reference.amplitude"] == 10.0 and spec["reference.pole"] == 2.0
    t = np.arange(0, 40001) * 1e-3
    ref = yardstick.user_reference(t, [0.0, 0.0], spec)
    for k in (0, 5000, 10000, 12345, 25000, 39999):
        want = 1.25 * step_response(2 * t[k])
        for i, edge in enumerate((10.0, 20.0, 30.0)):
            if t[k] >= edge:
                want += (-2.5 if i % 2 == 0 else 2.5) * step_response(2 * (t[k] - edge))
        assert ref[k, 0] == pytest.approx(want, abs=1e-12) and ref[k, 1] == ref[k, 0]


def test_the_masters_reference_equals_the_controllers_theta_d_where_no_supervisor_acts():
    # The headline and an external sine, both orders: no supervisor action, and the controller's
    # theta_d within 1e-4 rad of the user's reference computed by the master.
    sine = lambda t: (0.8 * math.sin(0.5 * t), -0.6 * math.sin(0.3 * t))  # noqa: E731
    for kw in (dict(), dict(controller_params={"reference.source": 1}, command=sine, order="jacobi")):
        run = simulate(stop=20.0, plant_params=HEADLINE, **kw)
        assert run.status == "finished"
        assert not [m for m in run.messages if "supervisor action" in m[2]]
        stray = np.abs(run["theta_d1"][1:] - run["theta_ref1"][1:]).max(), \
            np.abs(run["theta_d2"][1:] - run["theta_ref2"][1:]).max()
        assert max(stray) < 1e-4, stray
        assert np.abs(run["theta_ref1"]).max() > 0.5  # the reference went somewhere
        m = metrics(run)
        assert not m["reference_moved"] and m["within_bars"], m


def test_a_run_with_a_tracking_restart_is_judged_outside():
    # The arm starts 0.3 rad from a reference that starts at 0 (reference.init_from_y false): the
    # tracking restart (supervisor.error_limit 0.1 rad) moves theta_d to the arm. Over the last
    # 10 s the arm tracks well, by either ruler, yet the run is outside: its reference moved.
    plant = dict(HEADLINE, **{"initial.theta1": 0.3, "initial.theta5": 0.3})
    run = simulate(stop=20.0, plant_params=plant, controller_params={"reference.init_from_y": False,
                                                                 "supervisor.error_limit": 0.1})
    assert any("supervisor action" in m[2] and "tracking" in m[2] for m in run.messages), run.messages[:3]
    m = metrics(run, since=10.0)
    print(m)
    assert m["reference_moved"] and m["reference_stray1"] > 0.1
    assert not m["within_bars"] and not m["within_2x_bars"]
    assert m["rms1"] < 0.01  # good figures: outside only because the controller moved its reference
    # The same run judged with the controller's own theta_d would have been within:
    late = run["time"] >= 10.0
    assert np.sqrt(np.mean((run["theta1"] - run["theta_d1"])[late] ** 2)) < 0.01


def test_a_command_clamped_by_reference_limit_is_judged_against_the_command():
    m = native("--parameters", str(REPO / "parameters" / "plant" / "headline.ssv"), "--stop", "20",
               "--set", "controller.reference.source=1", "--set", "controller.reference.limit=2",
               "--command", "3,-3", "--since", "10", "--order", "jacobi")
    print(m)
    assert m["status"] == "finished" and m["reference_moved"]
    # The arm stops at the limit, 1 rad short of the command: that is the error.
    assert m["rms1"] == pytest.approx(1.0, abs=0.02) and m["rms2"] == pytest.approx(1.0, abs=0.02)
    assert not m["within_2x_bars"]
    free = native("--parameters", str(REPO / "parameters" / "plant" / "headline.ssv"), "--stop", "20",
                  "--set", "controller.reference.source=1", "--set", "controller.reference.limit=0",
                  "--command", "1.5,-1.5", "--since", "10", "--order", "jacobi")
    assert not free["reference_moved"] and free["reference_stray1"] < 1e-9, free


@pytest.mark.parametrize("step", ["0.0015", "0.0007", "0.0035"])
def test_a_step_that_does_not_divide_the_stop_time_ends_at_it(step):
    m = native("--parameters", str(REPO / "parameters" / "plant" / "headline.ssv"), "--step", step,
               "--order", "jacobi")
    assert m["status"] == "finished" and m["end_time"] == 40.0 and not m["diverged"], m
    assert m["reference_stray1"] < 1e-9  # a square-wave edge inside a step is taken at its time
    points = schedule(40.0, float(step))
    assert points[-1] == (40.0, None) and 0 < points[-2][1] < float(step)
    assert all(h == float(step) for _, h in points[:-2])


def test_the_bars_are_the_readmes_and_crates_yardsticks():
    readme = (REPO / "README.md").read_text()
    assert yardstick.bars_text() in readme and yardstick.bars_text(2.0) in readme
    rust = (REPO / "crates" / "yardstick" / "src" / "figures.rs").read_text()
    block = rust[rust.index("pub const BARS: Bars = Bars {"):]
    block = block[:block.index("};")]
    for key, bar in yardstick.BARS.items():
        assert float(re.search(rf"{key}: ([0-9.e-]+),", block).group(1)) == bar, key
    for name in ("SETTLE", "STRAY_TOLERANCE"):
        value = re.search(rf"pub const {name}: f64 = ([0-9.e-]+);", rust).group(1)
        assert float(value) == getattr(yardstick, name), name
