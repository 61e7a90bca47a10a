"""The robustness study's machinery on a few short runs: a local Dask cluster, and an existing
scheduler given by its address; a CSV of every run and the PNG."""

import csv
import subprocess
import sys

import pytest

from fmusim import REPO

SCRIPT = REPO / "tools" / "robustness_study.py"


def check(out, runs):
    with open(out / "robustness.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == runs
    assert {"run", "payload.factor", "noise.seed", "reference.amplitude", "rms1", "rms2",
            "max_after_settle1", "diverged", "within_2x_bars"} <= set(rows[0])
    assert sorted(int(r["run"]) for r in rows) == list(range(runs))
    assert all(float(r["rms1"]) < 0.1 for r in rows)
    assert (out / "robustness.png").stat().st_size > 10_000


def test_a_short_sweep_on_the_local_cluster(tmp_path):
    r = subprocess.run([sys.executable, str(SCRIPT), "--runs", "4", "--stop", "2", "--out", str(tmp_path)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "4 runs" in r.stdout and "closed-loop runs" in r.stderr  # the progress bar
    check(tmp_path, 4)


def test_a_short_sweep_on_an_existing_scheduler(tmp_path):
    from dask.distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        r = subprocess.run([sys.executable, str(SCRIPT), "--runs", "3", "--stop", "1", "--out", str(tmp_path),
                            "--scheduler", cluster.scheduler_address],
                           capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    check(tmp_path, 3)
