"""The closed loop (native master, both FMU libraries loaded with dlopen) under valgrind
memcheck: no invalid access, no definite or indirect leak. A short run: 0.3 s of simulated time."""

import os
import re
import shutil
import subprocess

from fmusim import DIST, REPO

COSIM = REPO / "target" / "release" / "fmu-cosim"


def test_closed_loop_under_memcheck():
    valgrind = shutil.which("valgrind")
    assert valgrind, "valgrind is part of this machine kind's toolchain"
    r = subprocess.run([valgrind, "--error-exitcode=99", "--leak-check=full",
                        "--show-leak-kinds=definite,indirect", "--errors-for-leak-kinds=definite,indirect",
                        str(COSIM), "--dist", str(DIST), "--stop", "0.3",
                        "--set", "plant.disturbance_atan_gain=0.01"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-3000:]
    assert re.search(r"ERROR SUMMARY: 0 errors", r.stderr), r.stderr[-3000:]
    assert "definitely lost: 0 bytes" in r.stderr and "indirectly lost: 0 bytes" in r.stderr


def test_api_fuzzer_under_memcheck():
    """A short run of tests/fuzz_api.rs (random calls, NULLs, bad bytes) under memcheck."""
    valgrind = shutil.which("valgrind")
    assert valgrind
    built = subprocess.run(["cargo", "test", "--release", "--test", "fuzz_api", "--no-run"],
                           cwd=REPO, capture_output=True, text=True)
    assert built.returncode == 0, built.stderr
    m = re.search(r"Executable tests/fuzz_api\.rs \((\S+)\)", built.stderr)
    assert m, built.stderr
    env = dict(os.environ, FUZZ_CALLS="3000", FUZZ_SEED="11")
    r = subprocess.run([valgrind, "--error-exitcode=99", "--leak-check=full",
                        "--errors-for-leak-kinds=definite,indirect", str(REPO / m.group(1))],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "ERROR SUMMARY: 0 errors" in r.stderr
