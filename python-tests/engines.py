"""Where the third-party FMI engines are: OMSimulator (its CLI and its Python package), fmusim and
fmuCheck, prebuilt beside the checkout in ../shared/tools/ on every development machine and in
CI, or wherever the environment variables OMSIMULATOR (the CLI), OMSIMULATOR_PYTHON (the folder
holding the OMSimulator package), FMUSIM and FMUCHECK point."""

from __future__ import annotations

import os
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
SHARED_TOOLS = REPO.parent / "shared" / "tools"

DEFAULTS = {
    "OMSIMULATOR": SHARED_TOOLS / "omsimulator" / "bin" / "OMSimulator",
    "OMSIMULATOR_PYTHON": SHARED_TOOLS / "omsimulator" / "lib" / "x86_64-linux-gnu",
    "FMUSIM": SHARED_TOOLS / "fmusim" / "fmusim",
    "FMUCHECK": SHARED_TOOLS / "fmucheck" / "fmuCheck.linux64",
}


def find(name: str) -> Path | None:
    """The engine's path (an environment variable first, then ../shared/tools/), or None."""
    path = Path(os.environ.get(name, DEFAULTS[name]))
    return path if path.exists() else None


def missing_line(name: str) -> str:
    return (f"{name} not found (set {name} or put it at {DEFAULTS[name].relative_to(REPO.parent)} "
            "beside the checkout)")


def require(name: str) -> Path:
    """For a test: the engine's path; without it the test fails under CI=true and is skipped with
    one line saying so elsewhere."""
    import pytest

    path = find(name)
    if path is None:
        if os.environ.get("CI") == "true":
            pytest.fail(missing_line(name) + ": CI has it")
        pytest.skip(missing_line(name))
    return path
