"""Both FMUs in the FMI Cross-Check layout pass fmpy's own cross-check validator."""

import subprocess
import sys
from pathlib import Path

import pytest
from fmpy.cross_check.validate_vendor_repo import validate_test_fmu
from fmpy.util import read_csv

from fmusim import REPO


@pytest.fixture(scope="module")
def layout(tmp_path_factory):
    out = tmp_path_factory.mktemp("cross-check")
    r = subprocess.run([sys.executable, str(REPO / "tools" / "cross_check_export.py"), "--stop", "5",
                        "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return out


@pytest.mark.parametrize("model", ["FlexibleJointPlant", "FlexibleJointController"])
def test_the_cross_check_validator_finds_no_problem(layout, model):
    dirs = list(Path(layout).glob(f"fmus/2.0/cs/linux64/flexible-joint-fmu/*/{model}"))
    assert len(dirs) == 1
    d = dirs[0]
    for name in [f"{model}.fmu", f"{model}_ref.csv", f"{model}_in.csv", f"{model}_ref.opt", "ReadMe.md"]:
        assert (d / name).is_file(), name
    assert validate_test_fmu(str(d)) == []
    ref = read_csv(d / f"{model}_ref.csv")
    assert len(ref) == 501 and ref["time"][-1] == pytest.approx(5.0)
