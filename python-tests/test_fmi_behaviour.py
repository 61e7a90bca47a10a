"""The FMI behaviour of FlexibleJointPlant.fmu in both versions of the standard, one suite run on
the FMI 2.0 FMU (dist/) and on the FMI 3.0 FMU (dist/fmi3/) through fmpy: the state machine, the
answer to every bad input (the Error status with a message naming the function, the variable
and the value; a refused call changes no value), and a divergence reported, never a NaN.

Where the standards differ the test says so: a call that FMI 3.0 answers with fmi3Error leaves
the instance Terminated (3.0, 2.3), where this FMI 2.0 FMU stays usable; FMI 3.0 reads start
values before initialization; a discarded 3.0 step asks the importer to stop through
`terminateSimulation`, where 2.0 answers fmi2GetBooleanStatus(fmi2Terminated)."""

import math
from ctypes import byref, c_bool, c_double, c_int

import pytest
from fmpy.fmi1 import FMICallException

from fmusim import expect, last_error, slave

PLANT = "FlexibleJointPlant"
ERROR, DISCARD = 3, 2


@pytest.fixture(params=[2, 3], ids=["fmi2", "fmi3"])
def plant(request):
    s = slave(PLANT, request.param, instance_name="plant")
    yield s
    s.free()


def still_usable_after_an_error(s):
    """FMI 2.0: the instance steps on. FMI 3.0: every fmi3Error terminates it; a reset and a new
    initialization bring it back."""
    if s.version == 2:
        s.step(0.001)
        return
    expect(ERROR, s.do_step, s.time, 0.001)
    assert "not allowed in state Terminated" in last_error(s)
    s.fmu.reset()
    s.initialize()
    s.step(0.001)


def test_reset_returns_to_start_values(plant):
    plant.initialize(**{"initial.theta1": 0.2})
    plant.set(u1=1.0)
    for _ in range(100):
        plant.step(0.001)
    assert plant.get("theta1")[0] != 0.2
    plant.fmu.reset()
    plant.initialize()
    assert plant.get("theta1", "u1", "theta2") == [0.0, 0.0, 0.0]


def test_unknown_value_reference(plant):
    plant.initialize()
    expect(ERROR, plant.get_real, [9999])
    msg = last_error(plant)
    assert plant.name("GetReal") in msg and "9999" in msg
    still_usable_after_an_error(plant)


def test_type_mismatch(plant):
    plant.initialize()
    expect(ERROR, plant.get_integer, [plant.vr["theta1"]])
    assert plant.name("GetInteger") in last_error(plant) and "'theta1'" in last_error(plant)
    still_usable_after_an_error(plant)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_input_is_refused_and_not_applied(plant, bad):
    plant.initialize()
    plant.set(u1=0.5)
    expect(ERROR, plant.set_real, [plant.vr["u2"], plant.vr["u1"]], [0.1, bad])
    msg = last_error(plant)
    assert plant.name("SetReal") in msg and "'u1'" in msg and str(bad).lower() in msg.lower()
    assert plant.get("u1", "u2") == [0.5, 0.0]  # nothing of the refused call was applied


def test_out_of_range_parameter(plant):
    expect(ERROR, plant.set_real, [plant.vr["noise.std"]], [-1.0])
    assert "'noise.std'" in last_error(plant) and "-1" in last_error(plant)
    if plant.version == 2:
        expect(ERROR, plant.set_integer, [plant.vr["payload.count"]], [-3])
        plant.initialize()


def test_outputs_and_fixed_parameters_cannot_be_set_in_step_mode(plant):
    plant.initialize()
    expect(ERROR, plant.set_real, [plant.vr["theta1"]], [1.0])
    assert "output" in last_error(plant)
    if plant.version == 3:
        plant.fmu.reset()
        plant.initialize()
    expect(ERROR, plant.set_real, [plant.vr["K1[1]"]], [1.0])
    assert "fixed parameter" in last_error(plant) and "'K1[1]'" in last_error(plant)
    still_usable_after_an_error(plant)


@pytest.mark.parametrize("h", [0.0, -0.001, math.nan, math.inf])
def test_bad_step_size(plant, h):
    plant.initialize()
    expect(ERROR, plant.do_step, 0.0, h)
    assert plant.name("DoStep") in last_error(plant) and "communicationStepSize" in last_error(plant)
    still_usable_after_an_error(plant)


def test_communication_point_must_be_the_fmu_time(plant):
    plant.initialize()
    plant.step(0.001)
    expect(ERROR, plant.do_step, 0.5, 0.001)
    msg = last_error(plant)
    assert "currentCommunicationPoint" in msg and "0.5" in msg and "0.001" in msg


def test_step_past_the_stop_time(plant):
    plant.initialize(stop_time=0.002)
    plant.step(0.001)
    expect(ERROR, plant.do_step, 0.001, 0.01)
    assert "stop time" in last_error(plant)
    if plant.version == 2:
        plant.step(0.001)  # up to the stop time exactly is fine


def test_illegal_call_sequences(plant):
    expect(ERROR, plant.do_step, 0.0, 0.001)
    instantiated = "instantiated" if plant.version == 2 else "Instantiated"
    assert "illegal call sequence" in last_error(plant) and instantiated in last_error(plant)
    if plant.version == 2:
        expect(ERROR, plant.fmu.exitInitializationMode)
        expect(ERROR, plant.get_real, [0])  # FMI 2.0 reads nothing before initialization
        expect(ERROR, plant.fmu.terminate)
    else:
        plant.fmu.reset()
        assert plant.get_real([plant.vr["noise.std"]]) == [0.001]  # 3.0: start values
    plant.initialize()
    plant.step(0.001)
    before = plant.get("theta1")
    plant.fmu.terminate()
    expect(ERROR, plant.do_step, 0.001, 0.001)
    assert "erminated" in last_error(plant)
    assert plant.get("theta1") == before  # gettable after terminate


def test_debug_logging_categories(plant):
    if plant.version == 3:
        # Only logEvents on: the refusal is not logged (FMI 3.0 logs only what is switched on).
        plant.fmu.setDebugLogging(False, [])
        plant.fmu.setDebugLogging(True, ["logEvents"])
        expect(ERROR, plant.fmu.setDebugLogging, True, ["noSuchCategory"])
        assert plant.errors() == []
        plant.fmu.reset()
        plant.fmu.setDebugLogging(True, [])
    plant.fmu.setDebugLogging(True, ["logEvents"])
    expect(ERROR, plant.fmu.setDebugLogging, True, ["noSuchCategory"])
    if plant.version == 3:
        plant.fmu.reset()
    assert "noSuchCategory" in last_error(plant) and "logStatusError" in last_error(plant)
    plant.initialize()
    assert any(m[1] == "logEvents" and "initialized" in m[2] for m in plant.messages)


def test_unsupported_functions_say_so(plant):
    plant.initialize()
    f = plant.fmu._functions if plant.version == 2 else None
    if plant.version == 2:
        calls = [("fmi2CancelStep", ()), ("fmi2GetRealOutputDerivatives", (None, 0, None, None)),
                 ("fmi2SetRealInputDerivatives", (None, 0, None, None)),
                 ("fmi2GetDirectionalDerivative", (None, 0, None, 0, None, None))]
        for name, args in calls:
            assert f[name](plant.fmu.component, *args) == ERROR, name
            assert name in last_error(plant)
        assert "not supported" in last_error(plant)
        plant.step(0.001)
    else:
        for name in ("fmi3EnterEventMode", "fmi3EnterStepMode", "fmi3EnterConfigurationMode",
                     "fmi3EvaluateDiscreteStates"):
            expect(ERROR, getattr(plant.fmu, name), plant.fmu.component)
            assert name in last_error(plant) and "not supported" in last_error(plant)
            plant.fmu.reset()
            plant.initialize()
        # A function of Model Exchange, on a Co-Simulation instance.
        expect(ERROR, plant.fmu.fmi3EnterContinuousTimeMode, plant.fmu.component)
        assert last_error(plant) == ("fmi3EnterContinuousTimeMode: not available: a function of Model "
                                     "Exchange, and this instance was instantiated for Co-Simulation")
        plant.fmu.reset()
        plant.initialize()


def test_null_pointers_are_refused(plant):
    plant.initialize()
    c = plant.fmu.component
    if plant.version == 2:
        f = plant.fmu._functions
        assert f["fmi2GetReal"](c, None, 2, None) == ERROR
        assert "NULL" in last_error(plant) and "fmi2GetReal" in last_error(plant)
        assert f["fmi2SetReal"](c, None, 1, None) == ERROR
        assert f["fmi2DoStep"](None, 0.0, 0.001, 1) == ERROR  # NULL component
        assert f["fmi2GetReal"](c, None, 0, None) == 0  # nothing asked, nothing read
        value = c_double()
        assert f["fmi2GetRealStatus"](c, 2, byref(value)) == 0
        assert f["fmi2GetRealStatus"](c, 2, None) == ERROR
        plant.step(0.001)
    else:
        fmu = plant.fmu
        assert fmu.fmi3GetFloat64(c, None, 0, None, 0) == 0  # nothing asked, nothing read
        expect(ERROR, fmu.fmi3GetFloat64, c, None, 2, None, 2)
        assert "NULL" in last_error(plant) and "fmi3GetFloat64" in last_error(plant)
        expect(ERROR, fmu.fmi3DoStep, None, 0.0, 0.001, True, None, None, None, None)
        fmu.reset()
        plant.initialize()
        flags = [c_bool(), c_bool(), c_bool()]
        expect(ERROR, fmu.fmi3DoStep, c, 0.0, 0.001, True, *map(byref, flags), None)
        assert "lastSuccessfulTime is NULL" in last_error(plant)


def test_divergence_is_a_discard_never_nan(plant):
    plant.initialize(**{"deadzone.enabled": False, "backlash.enabled": False})
    plant.step(0.001)
    before = plant.get("theta1", "dtheta5")
    plant.set(u1=1e307)
    if plant.version == 2:
        expect(DISCARD, plant.do_step, plant.time, 0.001)
    else:
        # fmpy raises on fmi3Discard; the raw call shows the output arguments.
        flags, last = [c_bool(), c_bool(), c_bool()], c_double()
        expect(DISCARD, plant.fmu.fmi3DoStep, plant.fmu.component, plant.time, 0.001, True,
               *map(byref, flags), byref(last))
        event, terminate, early = (f.value for f in flags)
        assert (event, terminate, early, last.value) == (False, True, False, plant.time)
    msg = [m for m in plant.messages if m[0] == DISCARD][-1][2]
    assert "non-finite" in msg and "t = 0.001" in msg
    assert plant.get("theta1", "dtheta5") == before
    if plant.version == 2:
        terminated = c_int()
        f = plant.fmu._functions
        assert f["fmi2GetBooleanStatus"](plant.fmu.component, 3, byref(terminated)) == 0
        assert terminated.value == 1  # a master stops instead of retrying
        expect(ERROR, plant.do_step, plant.time, 0.001)  # stepFailed: no more steps
    plant.fmu.terminate()


@pytest.mark.parametrize("version", [2, 3])
def test_simulate_fmu_stops_cleanly_on_a_failed_step(version):
    import numpy as np
    from fmpy import simulate_fmu

    from fmusim import fmu_path

    messages = []
    signal = np.array([(0.0, 1e307, 0.0), (1.0, 1e307, 0.0)],
                      dtype=[("time", np.float64), ("u1", np.float64), ("u2", np.float64)])
    start = {"deadzone.enabled": False, "backlash.enabled": False}
    if version == 2:
        res = simulate_fmu(str(fmu_path(PLANT)), stop_time=1.0, output_interval=0.001, input=signal,
                           output=["theta1"], logger=lambda *a: messages.append(a), start_values=start)
        assert np.all(np.isfinite(res["theta1"]))
        assert any(m[2] == DISCARD for m in messages)
    else:
        # fmpy's FMI 3.0 loop raises on fmi3Discard: the run stops with the cause named.
        with pytest.raises(FMICallException) as e:
            simulate_fmu(str(fmu_path(PLANT, 3)), stop_time=1.0, output_interval=0.001, input=signal,
                         output=["theta1"], logger=lambda *a: messages.append(a), start_values=start,
                         debug_logging=True)
        assert e.value.status == DISCARD
        assert any(m[1] == DISCARD and b"non-finite" in m[3] for m in messages)
