"""FMI behaviour of FlexibleJointPlant.fmu through real importers: fmpy (validate, simulate_fmu,
FMU2Slave), fmu-manipulation-toolbox, libcosimpy; and the answers to bad input."""

import math
import subprocess
import sys
from ctypes import byref, c_double, c_int
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from fmusim import Slave, fmu_path

PLANT = "FlexibleJointPlant"
ERROR, DISCARD = 3, 2


@pytest.fixture
def plant():
    s = Slave(fmu_path(PLANT), instance_name="plant")
    yield s
    s.free()


def expect(status, call, *args):
    with pytest.raises(FMICallException) as e:
        call(*args)
    assert e.value.status == status, e.value


def last_error(s):
    errors = s.errors()
    assert errors, "a refused call must log why"
    return errors[-1][2]


# -- validity ---------------------------------------------------------------------------------

MODELS = [PLANT, "FlexibleJointController"]


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validate_finds_no_problems(model):
    assert validate_fmu(str(fmu_path(model))) == []


@pytest.mark.parametrize("model", MODELS)
def test_fmutool_check_passes(model):
    fmutool = Path(sys.executable).with_name("fmutool")
    r = subprocess.run([str(fmutool), "-input", str(fmu_path(model)), "-check"],
                       capture_output=True, text=True)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "compliant with FMI-2.0" in out and "No semantic error" in out


def test_model_description_is_complete():
    md = read_model_description(str(fmu_path(PLANT)))
    assert md.guid.startswith("{") and len(md.guid) == 38
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert md.defaultExperiment.startTime == "0" or float(md.defaultExperiment.startTime) == 0
    assert float(md.defaultExperiment.stopTime) == 40 and float(md.defaultExperiment.stepSize) == 0.001
    names = {v.name for v in md.modelVariables}
    for n in ["u1", "u2", "theta1", "theta2", "dtheta1", "dtheta2", "theta5", "theta6", "dtheta5",
              "dtheta6", "tau1", "tau2", "T1", "T2", "f21", "f22", "payload_scale",
              "deadzone.enabled", "backlash.enabled", "disturbance.enabled", "disturbance.atan_gain",
              "noise.std", "noise.seed", "payload.enabled", "payload.factor", "payload.first_on",
              "payload.duration", "payload.period", "payload.count", "initial.theta1", "K1[1]", "J[2]"]:
        assert n in names, n
    for v in md.modelVariables:
        assert v.description, v.name
        if v.type == "Real":
            assert v.unit, v.name
    deps = {o.variable.name: sorted(d.name for d in o.dependencies) for o in md.outputs}
    assert deps["theta1"] == [] and deps["f21"] == []
    assert deps["tau1"] == ["u1"] and deps["T2"] == ["u2"]


def test_guid_is_the_fingerprint_compiled_into_the_binary(tmp_path):
    """A modelDescription with another GUID is refused by the binary."""
    md = read_model_description(str(fmu_path(PLANT)))
    s = Slave(fmu_path(PLANT))
    try:
        inst = s.fmu._functions["fmi2Instantiate"]
        comp = inst(b"x", 1, b"{00000000-0000-0000-0000-000000000000}", b"", byref(s.callbacks), 0, 0)
        assert comp is None
        assert "wrong fmuGUID" in s.messages[-1][2] and md.guid in s.messages[-1][2]
        for fmu_type, guid in [(0, md.guid.encode()), (1, None)]:
            assert inst(b"x", fmu_type, guid, b"", byref(s.callbacks), 0, 0) is None
        assert "fmi2CoSimulation" in s.messages[-2][2] and "NULL" in s.messages[-1][2]
        assert inst(b"x", 1, md.guid.encode(), b"", None, 0, 0) is None
    finally:
        s.free()


# -- simulation ---------------------------------------------------------------------------------

def test_simulate_fmu_with_an_input_signal():
    signal = np.array([(0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (0.5, 0.8, -0.6), (2.0, 0.8, -0.6)],
                      dtype=[("time", np.float64), ("u1", np.float64), ("u2", np.float64)])
    messages = []
    res = simulate_fmu(str(fmu_path(PLANT)), stop_time=2.0, output_interval=0.001, input=signal,
                       output=["theta1", "theta2", "tau1", "T1"],
                       logger=lambda *a: messages.append(a), start_values={"disturbance.enabled": False})
    assert [m for m in messages if m[2] >= 1] == []
    t, th1 = res["time"], res["theta1"]
    assert abs(t[-1] - 2.0) < 1e-9
    assert np.all(np.isfinite(th1))
    assert np.all(th1[t < 0.5] == 0)  # nothing moves before the torque steps
    assert th1[-1] > 0.05
    assert res["tau1"][-1] == pytest.approx(0.7) and res["T1"][-1] == pytest.approx(0.6)


def test_hand_written_loop_two_instances_identical_and_independent():
    a = Slave(fmu_path(PLANT), instance_name="a")
    b = Slave(fmu_path(PLANT), instance_name="b")
    c = Slave(fmu_path(PLANT), instance_name="c")
    try:
        for s in (a, b):
            s.initialize(stop_time=1.0)
        c.initialize(stop_time=1.0, **{"noise.seed": 99})
        for k in range(1000):
            u = (0.5 * math.sin(0.01 * k), 0.3)
            for s in (a, b, c):
                s.set(u1=u[0], u2=u[1])
                s.step(0.001)
        ya, yb, yc = (s.get("theta1", "theta2", "dtheta5") for s in (a, b, c))
        assert ya == yb
        assert ya != yc
        for s in (a, b, c):
            s.fmu.terminate()
    finally:
        for s in (a, b, c):
            s.free()


def test_variable_communication_steps_match_fixed_steps():
    def run(steps):
        s = Slave(fmu_path(PLANT))
        s.initialize(**{"disturbance.enabled": False})
        s.set(u1=0.7, u2=-0.5)
        for h in steps:
            s.step(h)
        y = s.get("theta1", "theta2")
        s.free()
        return np.array(y)

    fixed = run([0.001] * 500)
    mixed = run([0.0005] * 200 + [0.002] * 100 + [0.001] * 190 + [0.0003] * 10 + [0.0007] * 10)
    assert np.abs(fixed - mixed).max() < 1e-9


def test_libcosimpy_runs_it(capfd):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    ex = CosimExecution.from_step_size(step_size=int(1e6))  # 1 ms, in ns
    idx = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(fmu_path(PLANT)), instance_name="plant"))
    assert idx >= 0
    vrs = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=idx)}
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    man = CosimManipulator.create_override()
    ex.add_manipulator(manipulator=man)
    man.slave_real_values(slave_index=idx, variable_references=[vrs["u1"], vrs["u2"]], values=[0.8, -0.6])
    assert ex.step(step_count=1000)
    th = obs.last_real_values(slave_index=idx, variable_references=[vrs["theta1"], vrs["theta2"]])
    assert all(math.isfinite(x) for x in th) and abs(th[0]) > 1e-3
    # The same run through fmpy gives the same numbers.
    s = Slave(fmu_path(PLANT))
    s.initialize()
    s.set(u1=0.8, u2=-0.6)
    for _ in range(1000):
        s.step(0.001)
    assert s.get("theta1", "theta2") == pytest.approx(th, abs=1e-12)
    s.free()
    err = capfd.readouterr().err.lower()
    assert "[error]" not in err and "[warning]" not in err, err


def test_reset_returns_to_start_values(plant):
    plant.initialize(**{"initial.theta1": 0.2})
    plant.set(u1=1.0)
    for _ in range(100):
        plant.step(0.001)
    assert plant.get("theta1")[0] != 0.2
    plant.fmu.reset()
    plant.fmu.setupExperiment(startTime=0.0)
    plant.fmu.enterInitializationMode()
    plant.fmu.exitInitializationMode()
    plant.time = 0.0
    assert plant.get("theta1", "u1", "theta2") == [0.0, 0.0, 0.0]


# -- bad input: fmi2Error with a message naming function, variable and value; still usable -------

def test_unknown_value_reference(plant):
    plant.initialize()
    expect(ERROR, plant.fmu.getReal, [9999])
    msg = last_error(plant)
    assert "fmi2GetReal" in msg and "9999" in msg
    assert plant.get("theta1") == [0.0]  # still usable


def test_type_mismatch(plant):
    plant.initialize()
    expect(ERROR, plant.fmu.getInteger, [plant.vr["theta1"]])
    assert "fmi2GetInteger" in last_error(plant) and "'theta1'" in last_error(plant)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_input_is_refused_and_not_applied(plant, bad):
    plant.initialize()
    plant.set(u1=0.5)
    expect(ERROR, plant.fmu.setReal, [plant.vr["u2"], plant.vr["u1"]], [0.1, bad])
    msg = last_error(plant)
    assert "fmi2SetReal" in msg and "'u1'" in msg and str(bad).lower() in msg.lower()
    plant.step(0.001)
    assert plant.get("u1", "u2") == [0.5, 0.0]  # nothing of the refused call was applied


def test_out_of_range_parameter(plant):
    expect(ERROR, plant.fmu.setReal, [plant.vr["noise.std"]], [-1.0])
    assert "'noise.std'" in last_error(plant) and "-1" in last_error(plant)
    expect(ERROR, plant.fmu.setInteger, [plant.vr["payload.count"]], [-3])
    plant.initialize()


def test_outputs_and_fixed_parameters_cannot_be_set_in_step_mode(plant):
    plant.initialize()
    expect(ERROR, plant.fmu.setReal, [plant.vr["theta1"]], [1.0])
    assert "output" in last_error(plant)
    expect(ERROR, plant.fmu.setReal, [plant.vr["K1[1]"]], [1.0])
    assert "fixed parameter" in last_error(plant) and "'K1[1]'" in last_error(plant)
    plant.step(0.001)


@pytest.mark.parametrize("h", [0.0, -0.001, math.nan, math.inf])
def test_bad_step_size(plant, h):
    plant.initialize()
    expect(ERROR, plant.fmu.doStep, 0.0, h)
    assert "fmi2DoStep" in last_error(plant) and "communicationStepSize" in last_error(plant)
    plant.step(0.001)


def test_communication_point_must_be_the_fmu_time(plant):
    plant.initialize()
    plant.step(0.001)
    expect(ERROR, plant.fmu.doStep, 0.5, 0.001)
    msg = last_error(plant)
    assert "currentCommunicationPoint" in msg and "0.5" in msg and "0.001" in msg
    plant.step(0.001)


def test_step_past_the_stop_time(plant):
    plant.initialize(stop_time=0.002)
    plant.step(0.001)
    expect(ERROR, plant.fmu.doStep, 0.001, 0.01)
    assert "stop time" in last_error(plant)
    plant.step(0.001)  # up to the stop time exactly is fine


def test_illegal_call_sequences(plant):
    expect(ERROR, plant.fmu.doStep, 0.0, 0.001)
    assert "illegal call sequence" in last_error(plant) and "instantiated" in last_error(plant)
    expect(ERROR, plant.fmu.exitInitializationMode)
    expect(ERROR, plant.fmu.getReal, [0])
    expect(ERROR, plant.fmu.terminate)
    plant.initialize()
    expect(ERROR, plant.fmu.enterInitializationMode)
    plant.step(0.001)
    before = plant.get("theta1")
    plant.fmu.terminate()
    expect(ERROR, plant.fmu.doStep, 0.001, 0.001)
    assert "terminated" in last_error(plant)
    assert plant.get("theta1") == before  # gettable after terminate


def test_debug_logging_categories(plant):
    plant.fmu.setDebugLogging(True, ["logEvents"])
    expect(ERROR, plant.fmu.setDebugLogging, True, ["noSuchCategory"])
    assert "noSuchCategory" in last_error(plant) and "logStatusError" in last_error(plant)
    plant.initialize()
    assert any(m[1] == "logEvents" and "initialized" in m[2] for m in plant.messages)


def test_unsupported_functions_say_so(plant):
    plant.initialize()
    f = plant.fmu._functions
    for name, args in [("fmi2CancelStep", ()),
                       ("fmi2GetRealOutputDerivatives", (None, 0, None, None)),
                       ("fmi2SetRealInputDerivatives", (None, 0, None, None)),
                       ("fmi2GetDirectionalDerivative", (None, 0, None, 0, None, None))]:
        assert f[name](plant.fmu.component, *args) == ERROR, name
        assert name in last_error(plant)
    plant.step(0.001)


def test_null_pointers_are_refused(plant):
    plant.initialize()
    f = plant.fmu._functions
    assert f["fmi2GetReal"](plant.fmu.component, None, 2, None) == ERROR
    assert "NULL" in last_error(plant) and "fmi2GetReal" in last_error(plant)
    assert f["fmi2SetReal"](plant.fmu.component, None, 1, None) == ERROR
    assert f["fmi2DoStep"](None, 0.0, 0.001, 1) == ERROR  # NULL component
    assert f["fmi2GetReal"](plant.fmu.component, None, 0, None) == 0  # nothing asked, nothing read
    value = c_double()
    assert f["fmi2GetRealStatus"](plant.fmu.component, 2, byref(value)) == 0
    assert f["fmi2GetRealStatus"](plant.fmu.component, 2, None) == ERROR
    plant.step(0.001)


def test_divergence_is_a_discard_never_nan(plant):
    plant.initialize(**{"deadzone.enabled": False, "backlash.enabled": False})
    plant.step(0.001)
    before = plant.get("theta1", "dtheta5")
    plant.set(u1=1e307)
    expect(DISCARD, plant.fmu.doStep, plant.time, 0.001)
    msg = [m for m in plant.messages if m[0] == DISCARD][-1][2]
    assert "non-finite" in msg and "t = 0.001" in msg
    assert plant.get("theta1", "dtheta5") == before
    terminated = c_int()
    f = plant.fmu._functions
    assert f["fmi2GetBooleanStatus"](plant.fmu.component, 3, byref(terminated)) == 0
    assert terminated.value == 1  # a master stops instead of retrying
    expect(ERROR, plant.fmu.doStep, plant.time, 0.001)  # stepFailed: no more steps
    plant.fmu.terminate()


def test_simulate_fmu_stops_cleanly_on_a_failed_step():
    messages = []
    signal = np.array([(0.0, 1e307, 0.0), (1.0, 1e307, 0.0)],
                      dtype=[("time", np.float64), ("u1", np.float64), ("u2", np.float64)])
    res = simulate_fmu(str(fmu_path(PLANT)), stop_time=1.0, output_interval=0.001, input=signal,
                       output=["theta1"], logger=lambda *a: messages.append(a),
                       start_values={"deadzone.enabled": False, "backlash.enabled": False})
    assert np.all(np.isfinite(res["theta1"]))
    assert any(m[2] == DISCARD for m in messages)


def test_the_bench_pass_through_fmu_is_valid_and_passes_through():
    from fmusim import DIST
    path = DIST / "bench" / "PassThrough.fmu"
    assert validate_fmu(str(path)) == []
    s = Slave(path)
    try:
        s.initialize()
        s.set(in1=0.25, in2=-4.0)
        assert s.get("out1", "out2") == [0.25, -4.0]
        s.step(0.001)
    finally:
        s.free()
