"""The closed loop (native master, both FMU libraries loaded with dlopen) under valgrind
memcheck: no invalid access, no definite or indirect leak. A short run: 0.3 s of simulated time."""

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
