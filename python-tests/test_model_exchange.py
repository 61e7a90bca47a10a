"""The plant FMU as Model Exchange, FMI 2.0 and 3.0, under importers that integrate it with their
own solvers: fmpy (its CVode and forward Euler, through simulate_fmu and through the master of
model_exchange.py), fmusim, OMSimulator (its CLI, its Python API, and an SSP of the Model
Exchange plant with the Co-Simulation controller) and fmuCheck. The same physics as the
Co-Simulation FMU: the Model Exchange plant under CVode and the Co-Simulation plant under its RK4
agree to the bound their two errors give; under a continuous input it agrees with an
independent integration that resolves every kink of the deadzone and the backlash; and the
closed loop with it is within the README's bars.

Each test runs alone; a third-party engine is found by engines.py (a missing one fails under
CI=true and is skipped with one line elsewhere)."""

from __future__ import annotations

import csv
import json
import os
import subprocess
import sys
import textwrap
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

import closed_loop
import engines
import omsimulator_me
import model_exchange as me
import reference_plant as ref
import yardstick
from fmusim import fmu_path

PLANT = "FlexibleJointPlant"
HEADLINE = {"disturbance.atan_gain": 0.01}
STATES = ("theta1", "theta2", "dtheta1", "dtheta2", "theta5", "theta6", "dtheta5", "dtheta6")
VERSIONS = [2, 3]


def error_bound(events, rtol, states):
    """The error of the Model Exchange run the tests allow: fmpy's CVode restarts at every event
    (each time, state and input event); between two restarts its local error test keeps each
    step's error within rtol |x| + atol (atol = rtol x nominal, nominal 1), and a 1 ms interval
    takes a few such steps whose errors mostly stay below the tolerance, so over N restarts the
    error grows at most to about N (rtol max|x| + atol) (no error amplification: the plant is
    damped and the runs are seconds long)."""
    return events * (rtol * np.abs(states).max() + rtol)


def rk4_error(path, stop, parameters, h):
    """Richardson's estimate of the error of the Co-Simulation plant's RK4 at substep h:
    16/15 |x_h - x_(h/2)| (fourth order)."""
    a = me.open_loop_cs(path, stop, outputs=STATES, parameters=dict(parameters, **{"solver.max_substep": h}))
    b = me.open_loop_cs(path, stop, outputs=STATES, parameters=dict(parameters, **{"solver.max_substep": h / 2}))
    return a, 16.0 / 15.0 * np.abs(a - b).max()


# -- what the model descriptions declare ------------------------------------------------------

@pytest.mark.parametrize("version", VERSIONS)
def test_both_interfaces_the_states_their_derivatives_and_the_indicators_are_declared(version):
    md = read_model_description(str(fmu_path(PLANT, version)))
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == PLANT
    # The states of eq. (1), in order, each with its derivative.
    assert [d.variable.derivative.name for d in md.derivatives] == list(STATES)
    assert [d.variable.name for d in md.derivatives] == [f"der({s})" for s in STATES]
    assert md.numberOfEventIndicators == 8
    # The backlash memory is a buffer taken at every accepted step: fmpy must call
    # fmiCompletedIntegratorStep (2.0: completedIntegratorStepNotNeeded is false).
    assert md.modelExchange.needsCompletedIntegratorStep
    flag = {2: "providesDirectionalDerivative", 3: "providesDirectionalDerivatives"}[version]
    xml = zipfile.ZipFile(fmu_path(PLANT, version)).read("modelDescription.xml").decode()
    me_element, cs_element = (xml.split(f"<{kind}", 1)[1].split(">", 1)[0] for kind in ("ModelExchange", "CoSimulation"))
    assert f'{flag}="true"' in me_element and f'{flag}="false"' in cs_element
    if version == 3:
        assert [e.variable.name for e in md.eventIndicators][:2] == ["indicator.backlash_push1", "indicator.backlash_push2"]
    # The dependencies of the derivatives follow eq. (1): the motor of joint 1 is driven by u1
    # only, the motor angles' derivatives are their rates.
    deps = {d.variable.name: {v.name for v in d.dependencies} for d in md.derivatives}
    assert deps["der(theta5)"] == {"dtheta5"}
    assert deps["der(dtheta5)"] == {"theta1", "dtheta1", "theta5", "dtheta5", "u1"}
    assert deps["der(dtheta6)"] == {"theta1", "theta2", "dtheta2", "theta6", "dtheta6", "u2"}
    assert deps["der(dtheta1)"] == set(STATES)
    outputs = {o.variable.name: {v.name for v in o.dependencies} for o in md.outputs}
    assert outputs["T1"] == {"u1"} and outputs["theta1"] == set()
    assert outputs["f21"] == {"theta1", "theta2", "dtheta1", "dtheta2", "dtheta5", "dtheta6"}


# -- the same physics under both interfaces ---------------------------------------------------

@pytest.mark.parametrize("version", VERSIONS)
def test_under_cvode_it_agrees_with_the_co_simulation_rk4_to_the_bound_of_their_errors(version):
    """10 s of the held input of model_exchange.held_input (deadzone, backlash, noise, the first
    payload window from 5 to 9 s), u changed every millisecond: fmpy's CVode at rtol 1e-12
    against the RK4 of the Co-Simulation FMU at solver.max_substep = 0.1 ms."""
    path, stop, rtol = fmu_path(PLANT, version), 10.0, 1e-12
    cs, rk4 = rk4_error(path, stop, HEADLINE, 1e-4)
    states, plant = me.open_loop_me(path, stop, parameters=HEADLINE, relative_tolerance=rtol, outputs=STATES)
    assert plant.errors() == []
    events = sum(plant.events.values())
    bound = error_bound(events, rtol, cs) + rk4
    err = np.abs(states - cs).max()
    print(f"FMI {version}.0: max |ME - CS| = {err:.2e} over {events} events (max |x| = "
          f"{np.abs(cs).max():.2f}); bound {bound:.2e} (CVode {error_bound(events, rtol, cs):.2e}, RK4 {rk4:.1e}); "
          f"ratio {err / bound:.2f}")
    assert np.abs(cs[:, :2]).max() > 1.0, "the arm moves"
    assert plant.events["time"] >= stop / 0.001, "every noise sample is a time event"
    assert err <= bound
    # The noise is in it at far more than the bound: the same run without noise goes elsewhere.
    quiet = me.open_loop_cs(path, stop, outputs=STATES, parameters=dict(HEADLINE, **{"noise.std": 0.0}))
    assert np.abs(quiet - cs).max() > 100 * bound


@pytest.mark.parametrize("version", VERSIONS)
def test_a_continuous_input_is_integrated_across_every_kink_of_deadzone_and_backlash(version):
    """u(t) linear between knots 50 ms apart (reversing at the knots, crossing both corners of the
    deadzone and both edges of the gap), set at every time CVode evaluates: the event indicators
    stop the solver at each kink, and the run agrees with reference_plant.simulate_continuous,
    which finds every kink by bisection and integrates between them with DOP853 (rtol 1e-11);
    the same input held per millisecond (Co-Simulation) differs by four orders of magnitude more."""
    stop, rtol = 1.0, 1e-12
    knots = np.arange(0.0, stop + 1e-9, 0.05)
    rng = np.random.default_rng(3)
    values = np.clip(np.cumsum(rng.uniform(-0.35, 0.35, size=(len(knots), 2)), axis=0) * [1.0, 0.8], -0.9, 0.9)

    def u(t):
        return float(np.interp(t, knots, values[:, 0])), float(np.interp(t, knots, values[:, 1]))

    reference = ref.simulate_continuous(knots, values, stop, p=dict(ref.PAPER, atan_gain=0.01))
    plant = me.Plant(fmu_path(PLANT, version), relative_tolerance=rtol, input_function=u)
    rows = []
    try:
        plant.initialize(stop_time=stop, inputs=dict(zip(("u1", "u2"), u(0.0))), **HEADLINE)
        rows.append(plant.get(*STATES))
        for k in range(1, round(stop / 0.001) + 1):
            plant.advance(k * 0.001)
            rows.append(plant.get(*STATES))
        assert plant.errors() == []
    finally:
        plant.free()
    rows = np.array(rows)
    events = sum(plant.events.values())
    bound = error_bound(events, rtol, reference)
    err = np.abs(rows - reference).max()
    held = np.abs(me.open_loop_cs(fmu_path(PLANT, version), stop, inputs=u, outputs=STATES,
                                  parameters=dict(HEADLINE, **{"solver.max_substep": 1e-4})) - reference).max()
    print(f"FMI {version}.0: max |ME - reference| = {err:.2e} ({plant.events['state']} state events), "
          f"bound {bound:.2e}; the input held per ms: {held:.2e}")
    assert plant.events["state"] >= 10, "the kinks are state events"
    assert err <= bound
    assert held > 1e4 * err


@pytest.mark.parametrize("version", VERSIONS)
def test_the_closed_loop_with_the_me_plant_under_cvode_is_within_the_bars(version):
    """The Fig. 3 loop for 40 s: the plant as Model Exchange under fmpy's CVode (rtol 1e-8), the
    controller as Co-Simulation (fmpy FMU2Slave / FMU3Slave), u held over each 1 ms step."""
    run = closed_loop.simulate(stop=40.0, plant_params=HEADLINE, plant_interface="me", version=version,
                               relative_tolerance=1e-8)
    m = closed_loop.metrics(run)
    print(f"FMI {version}.0, Model Exchange plant: " + json.dumps(yardstick.cells(m)))
    assert run.status == "finished" and m["end_time"] == 40.0
    assert not [x for x in run.messages if x[0] >= 2], run.messages[-3:]
    assert yardstick.within(m, 1.0), m


# -- fmpy's simulate_fmu ----------------------------------------------------------------------

@pytest.mark.parametrize("version", VERSIONS)
def test_fmpy_simulate_fmu_runs_it_with_cvode_and_with_euler(version):
    """simulate_fmu(fmi_type='ModelExchange') with an input signal (fmpy interpolates it
    linearly and applies it where its solver asks): CVode (rtol 1e-9) and forward Euler (fmpy
    takes one Euler step per output interval: 1 ms and 0.25 ms) run 2 s and log nothing above
    OK; Euler converges to CVode at first order."""
    t = np.arange(0.0, 2.001, 0.05)
    signal = np.array(list(zip(t, 0.6 * np.sin(3 * t), -0.4 + 0.3 * np.cos(5 * t))),
                      dtype=[("time", float), ("u1", float), ("u2", float)])
    points = [round(k * 1e-3, 9) for k in range(2001)]

    def run(solver, interval):
        log = []
        r = simulate_fmu(str(fmu_path(PLANT, version)), fmi_type="ModelExchange", solver=solver,
                         step_size=interval, output_interval=interval, stop_time=2.0, input=signal,
                         start_values=HEADLINE, relative_tolerance=1e-9, logger=lambda *a: log.append(a))
        assert [m for m in log if m[2] > 0] == [], (solver, log[-3:])
        # fmpy records a point twice at an event (before and after it), CVode's state events
        # too: the millisecond points, each at its last record.
        last = {round(t, 9): i for i, t in enumerate(r["time"])}
        assert set(points) <= set(last)
        return len(last), np.column_stack([r[n][[last[t] for t in points]] for n in ("theta1", "theta2")])

    n_cvode, cvode = run("CVode", 1e-3)
    assert n_cvode > len(points), "CVode stopped at state events between the output points"
    errors = [np.abs(run("Euler", h)[1] - cvode).max() for h in (1e-3, 2.5e-4)]
    print(f"FMI {version}.0: |Euler - CVode| = {errors[0]:.2e} rad at 1 ms, {errors[1]:.2e} at 0.25 ms")
    assert np.abs(cvode[:, 0]).max() > 0.1
    assert errors[1] < 1e-2 and 3.0 < errors[0] / errors[1] < 5.0


# -- fmusim -----------------------------------------------------------------------------------

def _csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    names = [n.strip().strip('"') for n in rows[0]]
    return names, np.array([[float(x) for x in r] for r in rows[1:]])


def test_fmusim_runs_the_fmi2_plant_as_model_exchange(tmp_path):
    """fmusim simulate --interface-type me (its CVode): 5 s with the payload window from 5 s
    and the noise as time events, no input (u = 0): the link angles agree with the Co-Simulation
    FMU's to fmusim's tolerance."""
    fmusim = engines.require("FMUSIM")
    out, log = tmp_path / "me.csv", tmp_path / "me.log"
    r = subprocess.run([str(fmusim), "simulate", str(fmu_path(PLANT, 2)), "--interface-type", "me",
                        "--stop-time", "6", "--output-interval", "0.001", "--tolerance", "1e-10",
                        "--set-tolerance", "--start-value", "disturbance.atan_gain=0.01",
                        "--start-value", "initial.dtheta1=2", "--output-file", str(out), "--log-file", str(log)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr + log.read_text()
    names, data = _csv(out)
    cs = me.open_loop_cs(fmu_path(PLANT, 2), 6.0, inputs=lambda t: (0.0, 0.0), outputs=("theta1", "theta2"),
                         parameters=dict(HEADLINE, **{"initial.dtheta1": 2.0, "solver.max_substep": 1e-4}))
    # fmusim writes a point twice where it handles an event at it: the last one counts.
    rows = {round(t, 9): row for t, row in zip(data[:, 0], data)}
    got = np.array([[rows[round(k * 0.001, 9)][names.index(n)] for n in ("theta1", "theta2")]
                    for k in range(len(cs))])
    err = np.abs(got - cs).max()
    print(f"fmusim ME (FMI 2.0): max |theta - CS| = {err:.2e} rad over 6 s")
    assert np.abs(cs[:, 0]).max() > 0.5
    assert err < 1e-4


def test_fmusim_cannot_instantiate_an_fmi3_model_exchange_fmu_of_this_version(tmp_path):
    """fmusim 0.8.0 (fmi-rs d94fd12) checks the instance pointer it has not stored yet after
    fmi3InstantiateModelExchange (fmi-rs/src/fmi3/mod.rs: `if fmu.instance.is_null()` before
    `mut_fmu.instance = instance`), so it stops with "FMI call failed" although the FMU returned
    an instance. Pinned here so that a fixed fmusim shows up."""
    fmusim = engines.require("FMUSIM")
    r = subprocess.run([str(fmusim), "simulate", str(fmu_path(PLANT, 3)), "--interface-type", "me",
                        "--stop-time", "0.01", "--log-fmi-calls", "--output-file", str(tmp_path / "o.csv")],
                       capture_output=True, text=True, timeout=120)
    out = r.stdout + r.stderr
    assert r.returncode != 0, out
    assert "fmi3InstantiateModelExchange(" in out and "-> 0x" in out and "-> 0x0" not in out, out
    assert "FMI call failed" in out, out
    assert "fmi3EnterInitializationMode" not in out, out


# -- OMSimulator ------------------------------------------------------------------------------

def _omsimulator(script, tmp_path, timeout=900):
    """Runs `script` in a Python process of its own with OMSimulator's package on the path (its
    library keeps global state): (return code, output)."""
    package = engines.require("OMSIMULATOR_PYTHON")
    env = dict(os.environ, PYTHONPATH=str(package))
    r = subprocess.run([sys.executable, "-c", textwrap.dedent(script)], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=timeout)
    return r.returncode, r.stdout + r.stderr


def test_omsimulator_cli_runs_the_fmi2_plant_as_model_exchange(tmp_path):
    """OMSimulator --mode=me (its CVode): 6 s, no error in its log, the angles within its
    tolerance of the Co-Simulation FMU's."""
    oms = engines.require("OMSIMULATOR")
    r = subprocess.run([str(oms), "--mode=me", "--solver=cvode", "--tolerance=1e-10", "--stopTime=6",
                        "--stepSize=0.001", "--resultFile=me.csv", "--suppressPath=true", str(fmu_path(PLANT, 2))],
                       cwd=tmp_path, capture_output=True, text=True, timeout=600)
    out = r.stdout + r.stderr
    assert r.returncode == 0 and "(model-exchange)" in out and "error" not in out, out
    names, data = _csv(tmp_path / "me.csv")
    theta = data[:, [next(i for i, n in enumerate(names) if n == v or n.endswith(f".{v}")) for v in ("theta1", "theta2")]]
    cs = me.open_loop_cs(fmu_path(PLANT, 2), 6.0, inputs=lambda t: (0.0, 0.0), outputs=("theta1", "theta2"),
                         parameters={"solver.max_substep": 1e-4})
    rows = {round(t, 9): row for t, row in zip(data[:, 0], theta)}
    got = np.array([rows[round(k * 0.001, 9)] for k in range(len(cs))])
    err = np.abs(got - cs).max()
    print(f"OMSimulator CLI, ME (FMI 2.0): max |theta - CS| = {err:.2e} rad; the noise moved it {np.abs(cs).max():.1e}")
    assert np.abs(cs).max() > 1e-5
    assert err < 1e-2 * np.abs(cs).max()


def test_omsimulator_of_this_version_has_no_fmi3_model_exchange(tmp_path):
    """OMSimulator v3.0.0.post114 puts every FMU of a strongly coupled (Model Exchange) system
    into its FMI 2.0 Model Exchange component (System::addSubModel; FMI 3.0 Model Exchange came
    later): the FMI 3.0 plant is refused as "Unsupported FMI version: 3". Pinned so that a newer
    OMSimulator shows up."""
    oms = engines.require("OMSIMULATOR")
    r = subprocess.run([str(oms), "--mode=me", "--stopTime=0.01", "--resultFile=me3.csv", str(fmu_path(PLANT, 3))],
                       cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert "Unsupported FMI version: 3" in r.stdout + r.stderr, r.stdout + r.stderr




def test_an_ssp_of_the_me_plant_and_the_cs_controller_runs_under_omsimulator_within_the_bars(tmp_path):
    """The loop as an SSP in which the plant is Model Exchange in a strongly coupled system under
    OMSimulator's CVode and the controller Co-Simulation at 1 ms: 40 s, no error, within the bars."""
    code, out = _omsimulator(omsimulator_me.ssp_script(fmu_path(PLANT, 2), fmu_path("FlexibleJointController", 2),
                                                       40.0, HEADLINE, {}), tmp_path)
    assert code == 0 and "SSP DONE" in out and "0 errors" in out, out
    with zipfile.ZipFile(tmp_path / "loop_me.ssp") as z:
        ssd = z.read("SystemStructure.ssd").decode()
    assert 'name="mechanics"' in ssd and "VariableStepSolver" in ssd, ssd[:2000]
    names, data = _csv(tmp_path / "loop_me.csv")
    column = lambda end: data[:, next(i for i, n in enumerate(names) if n.endswith(end))]  # noqa: E731
    # OMSimulator writes a point twice where it handles an event at it: the last one counts.
    keep = np.append(np.diff(data[:, 0]) > 0, True)
    time = data[keep, 0]
    pair = lambda a, b: np.column_stack([column(a)[keep], column(b)[keep]])  # noqa: E731
    theta = pair("plant.theta1", "plant.theta2")
    spec = yardstick.reference_spec(fmu_path("FlexibleJointController"))
    reference = yardstick.user_reference(time, theta[0], spec)
    m = yardstick.judge(time, theta, pair("controller.u1", "controller.u2"),
                        pair("controller.theta_d1", "controller.theta_d2"), reference)
    print("OMSimulator SSP, ME plant + CS controller: " + json.dumps(yardstick.cells(m)))
    assert time[-1] == pytest.approx(40.0)
    assert yardstick.within(m, 1.0), m


# -- fmuCheck ---------------------------------------------------------------------------------

def test_fmucheck_simulates_the_fmi2_plant_as_model_exchange_without_errors(tmp_path):
    """fmuCheck -k me (its forward Euler with event handling): 40 s at 1 ms; its log counts no
    error and no warning (its exit status can be 0 with errors: the count is read)."""
    check = engines.require("FMUCHECK")
    log = tmp_path / "check.log"
    r = subprocess.run([str(check), "-k", "me", "-s", "40", "-h", "0.001", "-o", str(tmp_path / "out.csv"),
                        "-e", str(log), str(fmu_path(PLANT, 2))], capture_output=True, text=True, timeout=600)
    text = log.read_text() + r.stdout + r.stderr
    assert r.returncode == 0, text
    assert "\t0 Error(s)" in text and "\t0 Warning(s)" in text, text
    assert "Simulation finished successfully at time 40" in text, text
