"""The closed loop (native master, both FMU libraries loaded with dlopen), the API fuzzer (both
interfaces) and the Model Exchange C-API tests under valgrind memcheck: no invalid access, no
definite or indirect leak. Short runs: 0.3 s of simulated time, 3000 fuzzer calls."""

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


def _test_binary_under_memcheck(target, env=None):
    """Builds the Rust test binary `target` and runs it under memcheck."""
    valgrind = shutil.which("valgrind")
    assert valgrind
    built = subprocess.run(["cargo", "test", "--release", "--test", target, "--no-run"],
                           cwd=REPO, capture_output=True, text=True)
    assert built.returncode == 0, built.stderr
    m = re.search(rf"Executable tests/{target}\.rs \((\S+)\)", built.stderr)
    assert m, built.stderr
    r = subprocess.run([valgrind, "--error-exitcode=99", "--leak-check=full",
                        "--errors-for-leak-kinds=definite,indirect", str(REPO / m.group(1))],
                       capture_output=True, text=True, env=dict(os.environ, **(env or {})))
    assert r.returncode == 0, r.stderr[-3000:]
    assert "ERROR SUMMARY: 0 errors" in r.stderr
    return r


@pytest.mark.parametrize("fmu", ["plant", "controller"])
def test_api_fuzzer_under_memcheck(fmu):
    """A short run of the API fuzzer (tests/fuzz: random calls of both interfaces, NULLs, bad
    bytes) on each FMU under memcheck."""
    _test_binary_under_memcheck(f"fuzz_{fmu}", {"FUZZ_CALLS": "3000", "FUZZ_SEED": "11"})


def test_model_exchange_api_tests_under_memcheck():
    """tests/model_exchange.rs under memcheck: the Model Exchange master, every call in every
    state, the hostile arguments, FMU states through bytes, the directional derivatives."""
    r = _test_binary_under_memcheck("model_exchange")
    assert "test result: ok. 9 passed" in r.stdout, r.stdout[-2000:]
