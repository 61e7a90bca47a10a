"""The closed loop as one container FMU (fmu-manipulation-toolbox's fmucontainer): fmpy's
simulate_fmu runs it, and it agrees with the two-FMU run of the python-tests master within what
the container's parallel (Jacobi) scheduling costs, one sample of delay: 0.01 rad over 5 s."""

import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from closed_loop import simulate
from fmusim import DIST, REPO

CONTAINER = DIST / "FlexibleJointLoopContainer.fmu"


@pytest.fixture(scope="module")
def container():
    r = subprocess.run([sys.executable, str(REPO / "tools" / "container_fmu.py")], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    return CONTAINER


def test_the_container_is_valid_with_the_declared_interface(container):
    assert validate_fmu(str(container)) == []
    md = read_model_description(str(container))
    names = {v.name: v.causality for v in md.modelVariables}
    for n in ["theta1", "theta2", "theta_d1", "theta_d2", "u1", "u2"]:
        assert names.get(n) == "output", n
    assert names.get("r1") == "input" and names.get("r2") == "input"


def test_simulate_fmu_runs_the_container_like_the_two_fmus(container):
    res = simulate_fmu(str(container), stop_time=5.0, output_interval=0.001,
                       output=["theta1", "theta2", "theta_d1", "theta_d2"])
    master = simulate(stop=5.0, plant_params={"disturbance.atan_gain": 0.01})
    t = res["time"]
    for j in (1, 2):
        ref = np.interp(t, master["time"], master[f"theta_ref{j}"])  # the user's reference
        assert np.abs((res[f"theta{j}"] - ref)[t >= 2.0]).max() < 0.05
        diff = np.abs(res[f"theta{j}"] - np.interp(t, master["time"], master[f"theta{j}"])).max()
        print(f"joint {j}: max |theta_container - theta_two_fmus| = {diff:.2e} rad")
        assert diff < 0.01
