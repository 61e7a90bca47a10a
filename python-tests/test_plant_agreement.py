"""The plant FMU, driven by fmpy, against an independent scipy integration of eq. (1)."""

import math

import numpy as np
import pytest

import reference_plant as ref
from fmusim import Slave, fmu_path

H = 0.001
STATES = ["theta1", "theta2", "dtheta1", "dtheta2", "theta5", "theta6", "dtheta5", "dtheta6"]


def torque_profile(n):
    """A torque profile that crosses the deadzone and reverses through the backlash."""
    return [(0.6 * math.sin(2 * math.pi * 0.5 * k * H) + 0.3,
             0.4 * math.cos(2 * math.pi * 0.7 * k * H)) for k in range(n)]


def run_fmu(inputs, **parameters):
    s = Slave(fmu_path("FlexibleJointPlant"))
    try:
        s.initialize(**parameters)
        out = [s.get(*STATES)]
        for u in inputs:
            s.set(u1=u[0], u2=u[1])
            s.step(H)
            out.append(s.get(*STATES))
        assert s.errors() == []
        return np.array(out)
    finally:
        s.free()


def test_agrees_to_1e_6_rad_without_actuator_nonlinearities_and_disturbances():
    inputs = torque_profile(3000)
    fmu = run_fmu(inputs, **{"deadzone.enabled": False, "backlash.enabled": False,
                             "disturbance.enabled": False, "payload.enabled": False})
    _, reference = ref.simulate(inputs, H, deadzone_on=False, backlash_on=False,
                                disturbance=False, payload_on=False)
    assert np.abs(reference[:, :2]).max() > 0.3, "the arm must actually move"
    err = np.abs(fmu[:, :2] - reference[:, :2]).max()
    print(f"max |theta_fmu - theta_ref| = {err:.3e} rad")
    assert err <= 1e-6
    assert np.abs(fmu - reference).max() <= 1e-5


def test_agrees_to_1e_4_rad_with_deadzone_backlash_disturbances_and_payload():
    inputs = torque_profile(3000)
    p = dict(ref.PAPER, payload=(3.0, 1.0, 0.5, 1.0, 2))
    fmu = run_fmu(inputs, **{"payload.first_on": 1.0, "payload.duration": 0.5, "payload.period": 1.0,
                             "payload.count": 2})
    _, reference = ref.simulate(inputs, H, p=p)
    # The disturbances matter: without them the reference goes elsewhere.
    _, undisturbed = ref.simulate(inputs, H, p=p, disturbance=False)
    assert np.abs(undisturbed[:, :2] - reference[:, :2]).max() > 1e-2
    err = np.abs(fmu[:, :2] - reference[:, :2]).max()
    print(f"max |theta_fmu - theta_ref| = {err:.3e} rad")
    assert err <= 1e-4


def test_reference_noise_generator_is_standard_normal():
    draws = np.array([ref.noise_sample(1, k) for k in range(5000)]).ravel()
    assert abs(draws.mean()) < 0.03 and abs(draws.std() - 1) < 0.03


@pytest.mark.parametrize("seed", [1, 2])
def test_noise_seed_parameter_reaches_the_plant(seed):
    inputs = [(0.0, 0.0)] * 200
    a = run_fmu(inputs, **{"noise.seed": seed, "deadzone.enabled": False})
    b = run_fmu(inputs, **{"noise.seed": seed + 10, "deadzone.enabled": False})
    assert np.array_equal(a, run_fmu(inputs, **{"noise.seed": seed, "deadzone.enabled": False}))
    assert not np.array_equal(a, b)
