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


def test_u_is_computed_from_the_present_measurement():
    """Direct feedthrough: reading u after setting y gives u(y_k), with no sample of delay
    (checked on the PD law, whose u is known in closed form)."""
    c = Slave(fmu_path("FlexibleJointController"))
    try:
        c.initialize(control_law=1)
        c.set(y1=0.0)
        u_zero = c.get("u1")[0]
        c.set(y1=-1.0)
        u_neg = c.get("u1")[0]
        kp1 = c.fmu.getReal([c.vr["pd.kp[1]"]])[0]
        assert u_neg - u_zero == pytest.approx(kp1 * 1.0, rel=1e-9)
    finally:
        c.free()


def test_the_tracking_alarm_is_a_warning_with_the_time():
    run = simulate(stop=3.0, controller_params={"error_threshold": 0.05, "control_law": 1},
                   plant_params={"disturbance.atan_gain": 0.01})
    warnings = [m for m in run.messages if m[0] == 1]
    assert len(warnings) == 1 and "error_threshold = 0.05" in warnings[0][2] and "t = " in warnings[0][2]


def test_external_command_through_the_unit_gain_prefilter():
    run = simulate(stop=2.0, controller_params={"reference.source": 1},
                   command=lambda t: (0.5, -0.25))
    assert run["theta_d1"][-1] == pytest.approx(0.5 * (1 - math.exp(-4) * (1 + 4 + 8)), rel=1e-6)
    assert run["theta_d2"][-1] == pytest.approx(-0.25 * (1 - math.exp(-4) * 13), rel=1e-6)
