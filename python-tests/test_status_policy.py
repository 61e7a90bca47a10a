"""A step that did its work answers OK (docs/reliability.md, "Status policy"): the controller's
supervisor actions, its governor, a reference beyond reference.limit and the tracking alarm are
counted and reported under the log category logSupervisor, which a user switches on; they never
turn fmi2DoStep / fmi3DoStep into Warning (OMSimulator and PyFMI stop a co-simulation on any
status but OK and Discard). Both versions, through the raw DoStep, so that its status is seen."""

from ctypes import byref

import pytest
from fmpy.fmi3 import fmi3Boolean, fmi3Float64

from fmusim import slave

CONTROLLER = "FlexibleJointController"
OK = 0


def raw_do_step(s, t, h):
    """The DoStep status itself (fmpy's doStep hides it)."""
    if s.version == 2:
        return s.fmu.fmi2DoStep(s.fmu.component, t, h, 1)
    flags = [fmi3Boolean() for _ in range(3)]
    last = fmi3Float64()
    return s.fmu.fmi3DoStep(s.fmu.component, t, h, True, *(byref(f) for f in flags), byref(last))


def provoked(version, categories):
    """The controller alone; at 1 ms y jumps by 2 rad (beyond supervisor.innovation_limit) and
    the reference limit is 0.5 rad below the square wave's 1.25: three steps, their statuses."""
    s = slave(CONTROLLER, version, instance_name="controller", logging_on=categories is not None)
    if categories is not None:
        s.fmu.setDebugLogging(False, [])  # every category off, then those asked for on
        s.fmu.setDebugLogging(True, categories)
    s.initialize(**{"reference.limit": 0.5})
    statuses = [raw_do_step(s, 0.0, 0.001)]
    s.set(y1=2.0)
    statuses += [raw_do_step(s, 0.001, 0.001), raw_do_step(s, 0.002, 0.001)]
    actions = s.get_integer([s.vr["supervisor_actions"]])[0]
    messages = list(s.messages)
    s.free()
    return statuses, actions, messages


@pytest.mark.parametrize("version", [2, 3])
def test_an_action_is_counted_and_the_step_answers_ok(version):
    statuses, actions, messages = provoked(version, None)
    assert statuses == [OK, OK, OK]
    assert actions >= 1
    assert messages == []  # logging off: nothing, and nothing formatted for nobody


@pytest.mark.parametrize("version", [2, 3])
def test_a_user_who_switches_logsupervisor_on_is_told_what_and_when(version):
    statuses, actions, messages = provoked(version, ["logSupervisor"])
    assert statuses == [OK, OK, OK]
    reports = [m for m in messages if m[1] == "logSupervisor"]
    assert all(m[0] == OK for m in messages), messages
    name = "fmi2DoStep" if version == 2 else "fmi3DoStep"
    texts = [m[2] for m in reports]
    assert any(t.startswith(f"{name}: the reference passed reference.limit = 0.5 rad at t = 0") for t in texts), texts
    assert any(t.startswith(f"{name}: supervisor action 1 at t = 0.001: observer innovation") for t in texts), texts
    assert actions >= 1


@pytest.mark.parametrize("version", [2, 3])
def test_other_categories_do_not_carry_the_reports(version):
    _, _, messages = provoked(version, ["logEvents"])
    assert [m for m in messages if m[1] == "logSupervisor" or "supervisor action" in m[2]] == []
