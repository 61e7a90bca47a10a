"""The robustness study's machinery on a few short runs: a local Dask cluster with either master,
and an existing scheduler whose worker runs in a process of its own that cannot see this
checkout (the repository hidden by a mount namespace), as on a cluster of other machines."""

import csv
import json
import os
import shutil
import subprocess
import sys
import time

import pytest

from fmusim import REPO

SCRIPT = REPO / "tools" / "robustness_study.py"


def check(out, runs):
    with open(out / "robustness.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == runs
    assert {"run", "order", "step", "payload.factor", "noise.seed", "J[1]", "K1[2]", "reference.amplitude",
            "rms1", "rms2", "max_after_settle1", "diverged", "within_2x_bars"} <= set(rows[0])
    assert sorted(int(r["run"]) for r in rows) == list(range(runs))
    assert {r["order"] for r in rows} == {"gauss-seidel", "jacobi"}
    # the physical constants vary within +-30 % of Section IV (J1 = 0.017 kg.m2)
    assert all(0.7 * 0.017 <= float(r["J[1]"]) <= 1.3 * 0.017 for r in rows)
    assert len({r["J[1]"] for r in rows}) == runs
    assert all(float(r["end_time"]) > 0 and r["status"] for r in rows)
    assert (out / "robustness.png").stat().st_size > 10_000
    return rows


@pytest.mark.parametrize("master", ["fmpy", "native"])
def test_a_short_sweep_on_the_local_cluster(tmp_path, master):
    r = subprocess.run([sys.executable, str(SCRIPT), "--runs", "4", "--stop", "2.5", "--out", str(tmp_path),
                        "--master", master], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "4 runs" in r.stdout and "closed-loop runs" in r.stderr  # the progress bar
    check(tmp_path, 4)


def test_both_masters_give_the_same_runs(tmp_path):
    rows = {}
    for master in ("fmpy", "native"):
        out = tmp_path / master
        r = subprocess.run([sys.executable, str(SCRIPT), "--runs", "2", "--stop", "2.5", "--out", str(out),
                            "--master", master, "--seed", "7"], capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stderr[-2000:]
        rows[master] = check(out, 2)
    for a, b in zip(rows["fmpy"], rows["native"]):
        assert (a["end_time"], a["status"][:8]) == (b["end_time"], b["status"][:8])
        for key in ("rms1", "rms2", "saturated1", "mean_du2"):
            assert float(a[key]) == pytest.approx(float(b[key]), rel=1e-9, abs=1e-15), key


def hidden_worker(tmp_path, scheduler_file):
    """A dask worker process in a mount namespace where the checkout is an empty tmpfs; the
    Python environment, when it lives inside the checkout, is bound to a path outside it."""
    unshare = shutil.which("unshare")
    assert unshare, "the test needs util-linux unshare (mount namespaces)"
    prefix = os.path.realpath(sys.prefix)
    python = sys.executable
    binds = ""
    if prefix.startswith(str(REPO) + os.sep):
        env_dir = tmp_path / "python-env"
        env_dir.mkdir()
        binds = f'mount --bind "{prefix}" "{env_dir}" && '
        python = str(env_dir / os.path.relpath(sys.executable, sys.prefix))
    local = tmp_path / "worker-space"
    local.mkdir()
    script = (f'{binds}mount -t tmpfs none "{REPO}" && exec "{python}" -m distributed.cli.dask_worker '
              f'--scheduler-file "{scheduler_file}" --nthreads 1 --no-dashboard --local-directory "{local}"')
    namespace = ["-m"] if os.geteuid() == 0 else ["-r", "-m"]
    return subprocess.Popen([unshare, *namespace, "sh", "-c", script], cwd=tmp_path,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def test_a_sweep_on_a_scheduler_whose_worker_cannot_see_the_checkout(tmp_path):
    from dask.distributed import Client

    scheduler_file = tmp_path / "scheduler.json"
    scheduler = subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler", "--no-dashboard",
                                  "--port", "0", "--scheduler-file", str(scheduler_file)],
                                 cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    worker = None
    try:
        for _ in range(300):
            if scheduler_file.is_file() and scheduler_file.stat().st_size:
                break
            time.sleep(0.1)
        address = json.loads(scheduler_file.read_text())["address"]
        worker = hidden_worker(tmp_path, scheduler_file)
        with Client(address, timeout=60) as client:
            client.wait_for_workers(1, timeout=60)

            def what_the_worker_sees(repo):
                import importlib.util
                import os

                return (os.listdir(repo), importlib.util.find_spec("closed_loop") is None)

            seen, no_loop_module = client.submit(what_the_worker_sees, str(REPO), pure=False).result()
            assert seen == [] and no_loop_module  # the worker sees none of the checkout
        for master in ("fmpy", "native"):
            out = tmp_path / master
            r = subprocess.run([sys.executable, str(SCRIPT), "--runs", "3", "--stop", "2.5", "--out", str(out),
                                "--scheduler", address, "--master", master],
                               capture_output=True, text=True, timeout=300)
            assert r.returncode == 0, r.stderr[-3000:]
            check(out, 3)
    finally:
        if worker is not None:
            worker.terminate()
            worker.wait(timeout=30)
        scheduler.terminate()
        scheduler.wait(timeout=30)
