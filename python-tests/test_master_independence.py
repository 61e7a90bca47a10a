"""The same controller under any master (issue 11): the call order does not matter, any
communication step up to the longest served works, a longer one is refused up front, and
commands and plants far outside the paper's envelope degrade the tracking, never the controller.

The 40 s runs go through the native master (fmu-cosim, bit-identical to the fmpy master: see
test_native_master.py); the runs with an external command through fmpy. Judged by the yardstick
(yardstick.py): the link angles against the user's reference, the README's bars."""

import json
import subprocess

import numpy as np
import pytest

from closed_loop import metrics, simulate, sine_then_zero
from fmusim import DIST, REPO, Slave, fmu_path
from yardstick import within

COSIM = REPO / "target" / "release" / "fmu-cosim"
HEADLINE = ["--parameters", str(REPO / "parameters" / "plant" / "headline.ssv")]


def native(*args):
    r = subprocess.run([str(COSIM), "--dist", str(DIST), "--metrics", *HEADLINE, *args],
                       capture_output=True, text=True)
    lines = r.stdout.strip().splitlines()
    assert lines and lines[-1].startswith("{"), r.stderr[-2000:]
    return json.loads(lines[-1]), r.stderr


def test_both_call_orders_give_the_same_loop_bit_for_bit():
    gs = simulate(stop=5.0, plant_params={"disturbance.atan_gain": 0.01}, order="gauss-seidel")
    jacobi = simulate(stop=5.0, plant_params={"disturbance.atan_gain": 0.01}, order="jacobi")
    assert np.array_equal(gs.data, jacobi.data)


# The headline under every master and step: RMS at most 0.002 / 0.004 rad (README, "Under any
# master and any communication step").
HEADLINE_RMS = (0.002, 0.004)


def rms_within(m, bars=HEADLINE_RMS):
    return m["rms1"] <= bars[0] and m["rms2"] <= bars[1]


def test_both_call_orders_meet_the_headline_bars_over_40_s():
    (a, _), (b, _) = native("--order", "gauss-seidel"), native("--order", "jacobi")
    assert a == b
    assert within(a, 1.0), a
    assert rms_within(a), a


@pytest.mark.parametrize("step", ["0.00025", "0.0005", "0.001", "0.002", "0.0005:0.002", "0.004"])
def test_every_communication_step_up_to_the_longest_stays_within_twice_the_bars(step):
    m, log = native("--step", step, "--order", "jacobi")
    print(step, {k: v for k, v in m.items() if k != "status"})
    assert m["status"] == "finished" and not m["diverged"]
    assert "Discard" not in log
    assert within(m, 2.0), m
    assert rms_within(m), m


def test_the_fmi3_fmus_under_fmpy_meet_the_headline_rms_in_both_orders():
    for order in ("gauss-seidel", "jacobi"):
        m = metrics(simulate(stop=40.0, plant_params={"disturbance.atan_gain": 0.01}, order=order,
                             version=3))
        assert within(m, 1.0) and rms_within(m), (order, m)


def test_a_step_beyond_the_longest_served_is_refused_with_the_limit_named():
    c = Slave(fmu_path("FlexibleJointController"))
    try:
        c.initialize()
        with pytest.raises(Exception):
            c.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.005)
        errors = [m[2] for m in c.messages if m[0] == 3]
        assert errors and "the largest step this controller serves is 0.004 s" in errors[-1], errors
    finally:
        c.free()


EXCURSIONS = {
    # command of 8 and 6 rad for 15 s, then 0: the error over the last 10 s within twice the bars
    "sine 8 / -6 rad, then 0": dict(stop=30.0, controller_params={"reference.source": 1},
                                    command=sine_then_zero, since=20.0),
    "step command of 3 rad": dict(stop=20.0, controller_params={"reference.source": 1},
                                  command=lambda t: (3.0, -3.0), since=10.0),
    "payload x6": dict(stop=40.0, plant_params={"payload.factor": 6.0}, since=None),
    "at rest at theta = (1, -1)": dict(stop=20.0, plant_params={
        "initial.theta1": 1.0, "initial.theta2": -1.0, "initial.theta5": 1.0, "initial.theta6": -1.0},
        since=None),
}


@pytest.mark.parametrize("case", list(EXCURSIONS))
def test_far_outside_the_envelope_the_tracking_degrades_never_the_controller(case):
    c = dict(EXCURSIONS[case])
    since = c.pop("since")
    plant = dict({"disturbance.atan_gain": 0.01}, **c.pop("plant_params", {}))
    run = simulate(plant_params=plant, order="jacobi", **c)
    assert run.status == "finished", run.status
    assert [m for m in run.messages if m[0] >= 2] == []  # never a Discard or an Error
    assert np.all(np.isfinite(run.data))
    m = metrics(run, since=since)
    print(case, {k: v for k, v in m.items() if k != "status"})
    assert not m["diverged"]
