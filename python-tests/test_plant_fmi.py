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
from fmpy.validation import validate_fmu

from fmusim import Slave, expect, fmu_path, last_error

PLANT = "FlexibleJointPlant"
ERROR, DISCARD = 3, 2


@pytest.fixture
def plant():
    s = Slave(fmu_path(PLANT), instance_name="plant")
    yield s
    s.free()


# -- validity ---------------------------------------------------------------------------------

MODELS = [PLANT, "FlexibleJointController"]


@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validate_finds_no_problems(model, version):
    assert validate_fmu(str(fmu_path(model, version))) == []


@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("model", MODELS)
def test_fmutool_check_passes(model, version):
    fmutool = Path(sys.executable).with_name("fmutool")
    r = subprocess.run([str(fmutool), "-input", str(fmu_path(model, version)), "-check"],
                       capture_output=True, text=True)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert f"compliant with FMI-{version}.0" in out and "No semantic error" in out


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
    # The states are outputs of their own; f2 depends on the states (Model Exchange's knowns).
    assert deps["theta1"] == [] and deps["f21"] == ["dtheta1", "dtheta2", "dtheta5", "dtheta6", "theta1", "theta2"]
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
        for fmu_type, guid in [(2, md.guid.encode()), (1, None)]:
            assert inst(b"x", fmu_type, guid, b"", byref(s.callbacks), 0, 0) is None
        assert "fmi2ModelExchange (0) and fmi2CoSimulation (1)" in s.messages[-2][2] and "NULL" in s.messages[-1][2]
        assert inst(b"x", 1, md.guid.encode(), b"", None, 0, 0) is None
    finally:
        s.free()


# -- simulation ---------------------------------------------------------------------------------

@pytest.mark.parametrize("version", [2, 3])
def test_simulate_fmu_with_an_input_signal(version):
    signal = np.array([(0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (0.5, 0.8, -0.6), (2.0, 0.8, -0.6)],
                      dtype=[("time", np.float64), ("u1", np.float64), ("u2", np.float64)])
    messages = []
    res = simulate_fmu(str(fmu_path(PLANT, version)), stop_time=2.0, output_interval=0.001, input=signal,
                       output=["theta1", "theta2", "tau1", "T1"], debug_logging=True,
                       logger=lambda *a: messages.append(a), start_values={"disturbance.enabled": False})
    status = 2 if version == 2 else 1  # the logger's arguments: (env, name, status, ...) or (env, status, ...)
    assert [m for m in messages if m[status] >= 1] == []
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
