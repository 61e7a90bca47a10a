"""fmpy loads, instantiates, frees and unloads (dlclose) each FMU, FMI 2.0 and FMI 3.0, 200 times
in one process: no crash, and the resident set size does not grow.

The process itself needs a warm-up before its RSS settles (Python's and the allocator's caches
fill: about 2 MiB over the first few hundred cycles, whichever FMU comes first), so a
module fixture cycles both FMUs 300 times before any measurement."""

import gc
import shutil

import pytest
from fmpy import extract

from fmusim import Slave, Slave3, fmu_path

MODELS = [(m, v) for v in (2, 3) for m in ["FlexibleJointPlant", "FlexibleJointController"]]


def rss_kib():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS")


def cycles(model, unzip, n):
    name, version = model
    kind = Slave if version == 2 else Slave3
    for i in range(n):
        s = kind(fmu_path(name, version), instance_name=f"cycle{i}", unzip_dir=unzip)
        s.initialize()
        for _ in range(5):
            s.step(0.001)
        s.fmu.terminate()
        s.free()  # FreeInstance, then fmpy dlcloses the library


@pytest.fixture(scope="module")
def unzipped():
    dirs = {m: extract(str(fmu_path(*m))) for m in MODELS}
    for m in MODELS:
        cycles(m, dirs[m], 300)
    yield dirs
    for d in dirs.values():
        shutil.rmtree(d, ignore_errors=True)


@pytest.mark.parametrize("model", MODELS, ids=[f"{m}-fmi{v}" for m, v in MODELS])
def test_200_load_instantiate_free_unload_cycles(model, unzipped):
    gc.collect()
    before = rss_kib()
    cycles(model, unzipped[model], 200)
    gc.collect()
    after = rss_kib()
    print(f"{model}: RSS {before} KiB before 200 cycles, {after} KiB after")
    assert after - before < 96, f"RSS grew by {after - before} KiB over 200 cycles"
