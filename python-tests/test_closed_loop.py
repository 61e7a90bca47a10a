"""Plant FMU + controller FMU in closed loop through fmpy (the master of tools/closed_loop.py):
the co-simulation mechanics every control law relies on."""

import math

import numpy as np
import pytest

from closed_loop import metrics, simulate
from fmusim import Slave, fmu_path


def test_the_loop_runs_finite_and_quiet_for_five_seconds():
    run = simulate(stop=5.0, plant_params={"disturbance.atan_gain": 0.01})
    assert run.status == "finished"
    assert np.all(np.isfinite(run.data))
    assert [m for m in run.messages if m[0] >= 2] == []
    m = metrics(run)
    assert m["end_time"] == pytest.approx(5.0)
    # The reference of Section IV: 1/(s+2)^3 of a +10 step reaches 10/8 (1 - e^-10 (1 + 10 + 50)).
    t = run["time"]
    k = int(np.argmin(np.abs(t - 5.0)))
    assert run["theta_d1"][k] == pytest.approx(1.25 * (1 - math.exp(-10) * 61), rel=1e-6)


def test_u_comes_from_the_measurement_of_the_step_before_whatever_the_call_order():
    """No direct feedthrough: the u read at t_k was computed at the end of the step from
    t_(k-1) and does not change when y_k is set; the y set at t_k acts on the u of t_(k+1)
    (checked on the PD law, whose u is known in closed form)."""
    us = []
    for y in (0.0, -1.0):
        c = Slave(fmu_path("FlexibleJointController"))
        try:
            # θd(0) = 0 whatever y(0) is, so that u measures y alone.
            c.initialize(control_law=1, **{"reference.init_from_y": False})
            c.set(y1=y)
            c.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.001)
            before = c.get("u1")[0]
            c.set(y1=5.0)  # the measurement of t = 1 ms: u(1 ms) must not move
            assert c.get("u1")[0] == before
            us.append(before)
            kp1 = c.fmu.getReal([c.vr["pd.kp[1]"]])[0]
        finally:
            c.free()
    assert us[1] - us[0] == pytest.approx(kp1 * 1.0, rel=1e-6)


def test_the_tracking_alarm_is_reported_once_with_the_time():
    run = simulate(stop=3.0, controller_params={"error_threshold": 0.05, "control_law": 1},
                   plant_params={"disturbance.atan_gain": 0.01})
    assert [m for m in run.messages if m[0] != 0] == []  # the steps did their work: OK
    reports = [m for m in run.messages if m[1] == "logSupervisor"]
    assert len(reports) == 1 and "error_threshold = 0.05" in reports[0][2] and "t = " in reports[0][2]


def test_external_command_through_the_unit_gain_prefilter():
    run = simulate(stop=2.0, controller_params={"reference.source": 1},
                   command=lambda t: (0.5, -0.25))
    assert run["theta_d1"][-1] == pytest.approx(0.5 * (1 - math.exp(-4) * (1 + 4 + 8)), rel=1e-6)
    assert run["theta_d2"][-1] == pytest.approx(-0.25 * (1 - math.exp(-4) * 13), rel=1e-6)
