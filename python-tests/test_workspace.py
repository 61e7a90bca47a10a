"""The whole workspace through the FMUs (README, "The whole workspace"): a step command
(3, −3) rad, the square wave of amplitude 24 (±3 rad), θ1 up two turns and back, and 8 sin /
−6 sin then hold, each within twice the bars over its last 10 s at 1 ms and at the longest step
served (4 ms), under the Jacobi order, with the user's command never clamped (the controller's θd
stays on the user's reference) and no supervisor action."""

import pytest

from workspace import CASES, run_case
from yardstick import within


@pytest.mark.parametrize("step", [0.001, 0.004])
@pytest.mark.parametrize("case", list(CASES))
def test_every_case_of_the_workspace_is_within_twice_the_bars_unclamped(case, step):
    run, m = run_case(case, step=step)
    print(case, step, {k: v for k, v in m.items() if k != "status"})
    assert run.status == "finished", run.status
    assert not m["diverged"], m
    assert not m["reference_moved"], m  # no clamp, no restart of the user's reference
    assert run.supervisor_actions == 0, run.supervisor_actions
    assert within(m, 2.0), m


def test_the_judgement_can_fail_a_case():
    # The same case with the reference limit of the earlier default (2 rad) switched on: the
    # command is clamped, θd leaves the user's reference and the arm stops 1 rad short.
    run, m = run_case("step command (3, −3) rad", changes={"reference.limit": 2.0})
    assert m["reference_moved"] and not within(m, 2.0), m
    assert 0.9 < m["rms1"] < 1.1, m
