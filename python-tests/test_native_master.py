"""The native master (native-master/, `fmu-cosim`) gives the fmpy master's closed loop, bit for
bit, in both master orders and with fixed or random steps, and the same figures of merit: its
yardstick (crates/yardstick) and python-tests/yardstick.py, two implementations, compute the same
user's reference and the same figures."""

import json
import subprocess

import numpy as np
import pytest

from closed_loop import metrics, schedule, simulate
from fmusim import DIST, REPO

COSIM = REPO / "target" / "release" / "fmu-cosim"


@pytest.mark.parametrize("order, step", [("gauss-seidel", "0.001"), ("jacobi", "0.001"),
                                         ("jacobi", "0.0005:0.002")])
def test_native_master_runs_the_fmpy_loop_bit_for_bit(tmp_path, order, step):
    assert COSIM.is_file(), "built by tools/test.sh (cargo build --release -p fmu-cosim)"
    csv = tmp_path / "native.csv"
    r = subprocess.run([str(COSIM), "--dist", str(DIST), "--stop", "3", "--csv", str(csv),
                        "--order", order, "--step", step, "--step-seed", "5", "--metrics",
                        "--set", "plant.disturbance.atan_gain=0.01"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    native = np.genfromtxt(csv, delimiter=",", names=True)
    steps = (*map(float, step.split(":")), 5) if ":" in step else None
    run = simulate(stop=3.0, plant_params={"disturbance.atan_gain": 0.01}, order=order,
                   step=float(step.split(":")[0]), steps=steps)
    assert run.status == "finished"
    assert len(native) == len(run.data)
    for name in ["time", "theta1", "theta2", "u1", "u2", "theta_d1", "theta_d2"]:
        assert np.array_equal(native[name], run[name]), (name, np.abs(native[name] - run[name]).max())
    for name in ["theta_ref1", "theta_ref2"]:
        assert np.abs(native[name] - run[name]).max() < 1e-12, name
    assert np.abs(run["theta1"]).max() > 0.01  # the loop moved the arm
    if steps:
        h = np.diff(native["time"])
        assert h[:-1].min() >= 0.0005 and h.max() <= 0.002 and h.std() > 1e-4
    figures, expected = json.loads(r.stdout.strip().splitlines()[-1]), metrics(run)
    assert set(expected) <= set(figures)
    for key, value in expected.items():
        if isinstance(value, (bool, str)):
            assert figures[key] == value, key
        elif "stray" in key:
            assert figures[key] == pytest.approx(value, abs=1e-12), key
        else:
            assert figures[key] == pytest.approx(value, rel=1e-9, abs=1e-15), key


def test_random_steps_are_the_project_generator():
    # SplitMix64 of seed 0 (the reference vector of Steele, Lea, Flood 2014; crates/common tests it too): the first
    # output is 0xE220A8397B1DCDAF; the first step is low + (high - low)·((bits >> 11) + 1)/2^53.
    first = ((0xE220A8397B1DCDAF >> 11) + 1) / 2.0 ** 53
    points = schedule(0.01, steps=(0.001, 0.003, 0))
    assert points[0] == (0.0, 0.001 + 0.002 * first)
    assert points[-1][0] == pytest.approx(0.01, abs=1e-15) and points[-1][1] is None
    assert sum(h for _, h in points[:-1]) == pytest.approx(0.01, abs=1e-15)


def test_native_master_reports_bad_arguments(tmp_path):
    r = subprocess.run([str(COSIM), "--dist", str(DIST), "--stop", "0.01", "--set", "plant.no_such=1"],
                       capture_output=True, text=True)
    assert r.returncode == 1 and "no variable no_such" in r.stderr
    r = subprocess.run([str(COSIM), "--set", "nonsense"], capture_output=True, text=True)
    assert r.returncode == 2 and "expected FMU.NAME=VALUE" in r.stderr


def test_a_failed_run_keeps_its_csv_up_to_the_failure(tmp_path):
    # Section IV as printed, with g^1(0) = g^3(0) = I (docs/paper-notes.md, "Paper-literal"):
    # the adaptive VSC gains run away and the law fails within the first 0.1 s.
    csv = tmp_path / "failed.csv"
    sets = REPO / "parameters" / "controller"
    r = subprocess.run([str(COSIM), "--dist", str(DIST), "--stop", "1", "--csv", str(csv),
                        "--parameters", str(sets / "paper-literal.ssv"),
                        "--parameters", str(sets / "g-identity.ssv")], capture_output=True, text=True)
    assert r.returncode == 1
    assert "fmi2Discard" in r.stderr and "up to the failure" in r.stderr, r.stderr
    rows = np.genfromtxt(csv, delimiter=",", names=True)
    assert 0.03 < rows["time"][-1] < 0.1
    assert np.all(np.isfinite(rows["u1"]))
