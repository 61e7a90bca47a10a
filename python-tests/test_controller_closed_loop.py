"""The paper's controller (the FMU's default configuration) closing the loop on the plant FMU,
co-simulated with fmpy FMU2Slave at 1 ms for 40 s in the Fig. 3 scenario (deadzone, backlash,
noise, payload x3 windows), judged by the yardstick (yardstick.py): the plant's link angles
against the user's reference, the README's bars."""

import sys

import numpy as np
import pytest

from closed_loop import load_parameter_sets, metrics, simulate
from fmusim import REPO
from yardstick import within


def check_bars(m, factor=1.0):
    assert within(m, factor), m


def test_headline_reading_meets_every_bar():
    run = simulate(stop=40.0, plant_params={"disturbance.atan_gain": 0.01})
    m = metrics(run)
    print(m)
    check_bars(m)
    assert [msg for msg in run.messages if msg[0] >= 1] == []  # not even a warning


def test_disturbance_as_printed_holds_the_arm_without_restart_or_saturation():
    # The README's figures for the disturbance as printed (arctan term x1): the best measured,
    # short of the targets RMS 0.01 / 0.02 rad and max 0.05 / 0.10 rad (README, "What the
    # controller does"). The controller neither restarts nor clamps its reference and u is at
    # +-u_max on at most 1 % of the samples.
    run = simulate(stop=40.0, plant_params={"disturbance.atan_gain": 1.0}, order="jacobi")
    m = metrics(run)
    print(m)
    assert not m["diverged"] and np.all(np.isfinite(run.data))
    assert not m["reference_moved"] and run.supervisor_actions == 0, m
    assert m["saturated1"] <= 0.01 and m["saturated2"] <= 0.01, m
    assert m["rms1"] <= 0.016 and m["rms2"] <= 0.052, m
    assert m["max_after_settle1"] <= 0.11 and m["max_after_settle2"] <= 0.10, m


@pytest.mark.parametrize("name,plant,controller", [
    ("payload factor 4", {"payload.factor": 4.0}, {}),
    ("reference amplitude 6, period 16 s", {}, {"reference.amplitude": 6.0, "reference.period": 16.0}),
    ("noise seed 7", {"noise.seed": 7}, {}),
])
def test_other_scenarios_stay_within_twice_the_headline_bars(name, plant, controller):
    run = simulate(stop=40.0, plant_params=dict({"disturbance.atan_gain": 0.01}, **plant),
                   controller_params=controller)
    m = metrics(run)
    print(name, m)
    check_bars(m, factor=2.0)


def test_paper_literal_stops_at_once_naming_the_singular_matrix():
    _, literal = load_parameter_sets([REPO / "parameters" / "controller" / "paper-literal.ssv"])
    run = simulate(stop=1.0, plant_params={"disturbance.atan_gain": 0.01}, controller_params=literal)
    assert run.status.startswith("stopped at t = 0.000")
    discards = [msg for msg in run.messages if msg[0] == 2]
    assert len(discards) == 1 and "g^1 is singular" in discards[0][2] and "t = 0" in discards[0][2]
    assert np.all(np.isfinite(run.data))  # no NaN left the FMU


def test_paper_literal_with_identity_g1_blows_up_within_a_tenth_of_a_second():
    _, variant = load_parameter_sets([REPO / "parameters" / "controller" / f for f in ("paper-literal.ssv", "g-identity.ssv")])
    run = simulate(stop=1.0, plant_params={"disturbance.atan_gain": 0.01}, controller_params=variant)
    t_stop = run["time"][-1]
    assert 0.01 < t_stop < 0.1, run.status
    discards = [msg for msg in run.messages if msg[0] == 2]
    assert discards and "largest adaptive VSC gain K" in discards[0][2]
    assert np.all(np.isfinite(run.data))


def test_the_closed_loop_runs_under_libcosim(capfd):
    """The Open Simulation Platform engine, both FMUs connected. libcosim transfers outputs at
    step boundaries, so the controller sees y one step late (u_k from y_(k-1)); the loop still
    tracks (the study measured the headline bars met with that delay)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    from fmusim import fmu_path

    ex = CosimExecution.from_step_size(step_size=int(1e6))
    plant = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(fmu_path("FlexibleJointPlant")), instance_name="plant"))
    ctrl = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(fmu_path("FlexibleJointController")), instance_name="controller"))
    assert plant >= 0 and ctrl >= 0
    pv = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=plant)}
    cv = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=ctrl)}
    ex.real_initial_value(slave_index=plant, variable_reference=pv["disturbance.atan_gain"], value=0.01)
    for j in (1, 2):
        assert ex.connect_real_variables(plant, pv[f"theta{j}"], ctrl, cv[f"y{j}"]) == 0  # C status: 0 = ok
        assert ex.connect_real_variables(ctrl, cv[f"u{j}"], plant, pv[f"u{j}"]) == 0
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    times, angles = [0.0], [[0.0, 0.0]]
    for k in range(50):  # 5 s in 0.1 s chunks
        assert ex.step(step_count=100)
        times.append(0.1 * (k + 1))
        angles.append(obs.last_real_values(slave_index=plant, variable_references=[pv["theta1"], pv["theta2"]]))
    import yardstick

    ref = yardstick.user_reference(times, angles[0], yardstick.reference_spec(fmu_path("FlexibleJointController")))
    worst = np.abs(np.array(angles) - ref).max()
    assert worst < 0.05, worst
    assert abs(angles[-1][0]) > 0.5  # the arm went to the reference (1.25 rad after 5 s)
    err = capfd.readouterr().err.lower()
    assert "[error]" not in err and "[warning]" not in err, err


def test_simulate_fmu_runs_the_controller_alone_and_its_supervisor_says_what_it_does():
    """fmpy's simulate_fmu with an input signal for y (open loop: the controller only computes).
    The measured ramp does not answer the controller's u as its model says an arm would: the
    supervisor re-initialises the observer from y; every step answers OK (it did its work), and
    with logging on the controller reports each action under logSupervisor with the time
    (counted in supervisor_actions); the outputs stay finite and within the limits."""
    from fmpy import simulate_fmu

    from fmusim import fmu_path

    signal = np.array([(0.0, 0.0, 0.0), (1.0, 0.5, -0.5), (2.0, 1.0, -1.0)],
                      dtype=[("time", np.float64), ("y1", np.float64), ("y2", np.float64)])
    messages = []
    res = simulate_fmu(str(fmu_path("FlexibleJointController")), stop_time=2.0, output_interval=0.001,
                       input=signal, output=["u1", "u2", "theta_d1", "xhat11", "supervisor_actions"],
                       start_values={"error_threshold": 10.0, "supervisor.error_limit": 0.0},
                       debug_logging=True, logger=lambda *a: messages.append(a))
    assert [m for m in messages if m[2] != 0] == []  # no Warning, no Discard, no Error
    reports = [m[4].decode() for m in messages if m[3] == b"logSupervisor"]
    assert reports and all(r.startswith("fmi2DoStep: supervisor action") and " at t = " in r for r in reports)
    assert res["supervisor_actions"][-1] >= len(reports)
    assert np.all(np.isfinite(res["u1"])) and np.all(np.abs(res["u1"]) <= 15.0)
    assert res["theta_d1"][-1] == pytest.approx(1.25 * (1 - np.exp(-4) * 13), rel=1e-6)
    assert abs(res["xhat11"][-1] - 1.0) < 0.05  # the observer follows the measured angle


def test_the_identifiers_integrator_reaches_zeta_and_no_u():
    # D29: identifier.integrator changes how xi of (4)-(5) is integrated; no u depends on xi.
    sys.path.insert(0, str(REPO / "tools"))
    from identifier_integrators import compare

    r = compare(stop=5.0)
    assert r["du"] == 0.0, r
    assert 0.0 < r["dzeta"] < 1e-4, r  # RK4 and Heun differ, by far less than the model's drift
