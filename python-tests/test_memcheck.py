"""The closed loop (native master, both FMU libraries loaded with dlopen) under valgrind
memcheck: no invalid access, no definite or indirect leak. A short run: 0.3 s of simulated time."""

import os
import re
import shutil
import subprocess

import pytest

from fmusim import DIST, REPO

COSIM = REPO / "target" / "release" / "fmu-cosim"


def test_closed_loop_under_memcheck():
    valgrind = shutil.which("valgrind")
    assert valgrind, "valgrind is part of this machine kind's toolchain"
    r = subprocess.run([valgrind, "--error-exitcode=99", "--leak-check=full",
                        "--show-leak-kinds=definite,indirect", "--errors-for-leak-kinds=definite,indirect",
                        str(COSIM), "--dist", str(DIST), "--stop", "0.3",
                        "--set", "plant.disturbance.atan_gain=0.01"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-3000:]
    assert re.search(r"ERROR SUMMARY: 0 errors", r.stderr), r.stderr[-3000:]
    assert "definitely lost: 0 bytes" in r.stderr and "indirectly lost: 0 bytes" in r.stderr


@pytest.mark.parametrize("fmu", ["plant", "controller"])
def test_api_fuzzer_under_memcheck(fmu):
    """A short run of the API fuzzer (tests/fuzz: random calls, NULLs, bad bytes) on each FMU
    under memcheck."""
    valgrind = shutil.which("valgrind")
    assert valgrind
    target = f"fuzz_{fmu}"
    built = subprocess.run(["cargo", "test", "--release", "--test", target, "--no-run"],
                           cwd=REPO, capture_output=True, text=True)
    assert built.returncode == 0, built.stderr
    m = re.search(rf"Executable tests/{target}\.rs \((\S+)\)", built.stderr)
    assert m, built.stderr
    env = dict(os.environ, FUZZ_CALLS="3000", FUZZ_SEED="11")
    r = subprocess.run([valgrind, "--error-exitcode=99", "--leak-check=full",
                        "--errors-for-leak-kinds=definite,indirect", str(REPO / m.group(1))],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "ERROR SUMMARY: 0 errors" in r.stderr
