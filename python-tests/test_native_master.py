"""The native master (native-master/, `fmu-cosim`) agrees with the fmpy master to 1e-9."""

import subprocess

import numpy as np

from closed_loop import simulate
from fmusim import DIST, REPO

COSIM = REPO / "target" / "release" / "fmu-cosim"


def test_native_master_agrees_with_fmpy(tmp_path):
    assert COSIM.is_file(), "built by tools/test.sh (cargo build --release -p fmu-cosim)"
    csv = tmp_path / "native.csv"
    r = subprocess.run([str(COSIM), "--dist", str(DIST), "--stop", "5", "--csv", str(csv),
                        "--set", "plant.disturbance.atan_gain=0.01"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "real-time factor" in r.stdout
    native = np.genfromtxt(csv, delimiter=",", names=True)
    run = simulate(stop=5.0, plant_params={"disturbance.atan_gain": 0.01})
    assert len(native) == len(run.data)
    for name in ["time", "theta1", "theta2", "u1", "u2", "theta_d1", "theta_d2"]:
        diff = np.abs(native[name] - run[name]).max()
        assert diff <= 1e-9, (name, diff)
    assert np.abs(run["theta1"]).max() > 0.01  # the loop moved the arm


def test_native_master_reports_bad_arguments(tmp_path):
    r = subprocess.run([str(COSIM), "--dist", str(DIST), "--stop", "0.01", "--set", "plant.no_such=1"],
                       capture_output=True, text=True)
    assert r.returncode == 1 and "no variable no_such" in r.stderr
    r = subprocess.run([str(COSIM), "--set", "nonsense"], capture_output=True, text=True)
    assert r.returncode == 2 and "expected FMU.NAME=VALUE" in r.stderr


def test_a_failed_run_keeps_its_csv_up_to_the_failure(tmp_path):
    # D7 reverted (the smooth VSC of (8) with unbounded adaptive gains) fails at t = 0.17 s.
    csv = tmp_path / "failed.csv"
    r = subprocess.run([str(COSIM), "--dist", str(DIST), "--stop", "1", "--csv", str(csv),
                        "--set", "controller.backstepping.vsc_enabled=true"], capture_output=True, text=True)
    assert r.returncode == 1
    assert "fmi2Discard" in r.stderr and "up to the failure" in r.stderr, r.stderr
    rows = np.genfromtxt(csv, delimiter=",", names=True)
    assert 0.1 < rows["time"][-1] < 1.0
    assert np.all(np.isfinite(rows["u1"]))
