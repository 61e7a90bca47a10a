import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))


import pytest  # noqa: E402


@pytest.fixture(autouse=True)
def _live_fmpy_logger_proxy():
    """After each test, fmpy's global logger proxy points at a logger that is never freed (see
    fmusim.reset_logger_proxy): a test's own logger must not outlive it in fmpy's native code."""
    yield
    from fmusim import reset_logger_proxy

    reset_logger_proxy()
