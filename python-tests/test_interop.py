"""The interop matrix (tools/interop.py) through the real engines: OMSimulator (its SSP API, an
SSP of its own API with the plant as Model Exchange, and its CLI), fmusim, fmuCheck, fmpy
(FMU2Slave, FMU3Slave, its ME driver, simulate_fmu, simulate_ssp), libcosim and the native master
run every variant of dist/FlexibleJointLoop.ssp and each FMU alone. No cell crashes, hangs, or
stops on a status the FMU should not have returned; every variant reaches 40 s but the
paper-literal ones, which stop where the paper as printed fails, with the cause the FMU logged;
what an engine cannot run at all is one of its known limits; and the README's tables are what
the engines did."""

import os
import re
import sys

import pytest

import engines
import yardstick
from fmusim import REPO

sys.path.append(str(REPO / "tools"))
import interop  # noqa: E402

STOP = 40.0


@pytest.fixture(scope="module")
def cells():
    for name in ("OMSIMULATOR", "OMSIMULATOR_PYTHON", "FMUSIM", "FMUCHECK"):
        engines.require(name)
    return interop.all_cells(STOP, jobs=2)


def loop_cells(cells):
    for key, label, version in interop.LOOP_ROWS:
        for variant in interop.variants():
            c = cells[f"{key}|{variant}"]
            if c["status"] != "absent":  # said by the test below
                yield label, variant, c


def absent(cells):
    """The cells whose engine is not here (a platform's runner: wine, qemu-user)."""
    return sorted({c["cause"] for c in cells.values() if c["status"] == "absent"})


def say_what_is_absent(cells):
    """Fails under CI=true if an engine is absent; elsewhere says so in one line and skips."""
    missing = absent(cells)
    if missing:
        line = "engines absent, their cells not run: " + "; ".join(missing)
        if os.environ.get("CI") == "true":
            pytest.fail(line + " (CI has them)")
        pytest.skip(line)


def test_no_cell_crashes_hangs_or_misses_its_engine(cells):
    bad = {k: c for k, c in cells.items()
           if c["status"] not in ("finished", "stopped", "refused", "unsupported", "absent")}
    assert bad == {}
    # "unsupported" only where the engine itself cannot (interop.ENGINE_LIMITS)
    limits = {tuple(k.split("|")[0].split(":")[1:3]) + (k.split(":")[4],) for k, c in cells.items()
              if c["status"] == "unsupported"}
    assert limits == set(interop.ENGINE_LIMITS), limits
    say_what_is_absent(cells)


def test_every_variant_reaches_the_stop_time_but_those_the_paper_stops(cells):
    for label, variant, c in loop_cells(cells):
        where = (label, variant, c)
        if variant in interop.EXPECTED_STOPS:
            assert c["status"] == "stopped", where
            # the FMU's own Discard, with the cause the paper's controller fails on
            assert re.match(r"Discard at t = 0\.0\d\d: ", c["cause"]), where
            assert interop.EXPECTED_STOPS[variant] in c["cause"], where
        else:
            assert c["status"] == "finished" and c["reached"] >= STOP - 1e-9, where
            assert not c["figures"]["diverged"], where


def test_the_headline_is_within_the_bars_under_every_engine(cells):
    for label, variant, c in loop_cells(cells):
        if variant == "headline":
            assert yardstick.within(c["figures"], 1.0), (label, c["figures"])


def test_each_fmu_alone_runs_under_every_engine_and_a_step_too_long_is_refused_naming_the_limit(cells):
    for engine, _ in interop.ALONE_ENGINES:
        for version in ("2.0", "3.0"):
            for model in ("FlexibleJointPlant", "FlexibleJointController"):
                for interface, step in interop.ALONE_RUNS:
                    key = interop.alone_key(engine, version, model, interface, step) + "|-"
                    if interface == "me" and model == "FlexibleJointController":
                        assert key not in cells  # the controller is Co-Simulation only
                        continue
                    if (engine, version, interface) in interop.ENGINE_LIMITS:
                        assert cells[key]["status"] == "unsupported", key
                        continue
                    c = cells[key]
                    if model == "FlexibleJointController" and step > 0.004:
                        assert c["status"] == "refused", (key, c)
                        assert c["cause"] == "the largest step this controller serves is 0.004 s", (key, c)
                    else:
                        assert c["status"] == "finished" and c["reached"] >= STOP - 1e-9, (key, c)


def test_the_readme_tables_are_what_the_engines_did(cells):
    say_what_is_absent(cells)
    loop, alone = interop.tables(cells, STOP)
    readme = (REPO / "README.md").read_text()
    for name, table in (("interop", loop), ("interop-alone", alone)):
        block = readme.split(f"<!-- {name}: begin -->\n", 1)[1].split(f"<!-- {name}: end -->", 1)[0]
        assert block.strip() == table.strip(), f"README block {name}: run .venv/bin/python tools/interop.py --write"
