"""The FMUs of an earlier git revision, for a before/after measurement made in one run: packed in a
temporary worktree of this repository, the build cached in target/before/ (tools/cost.py,
tools/callgrind.py)."""

import os
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def build_revision(commit: str, tmp: Path) -> Path:
    """Packs the FMUs of `commit` into `tmp`/dist (its fmu-pack, every platform it packs) and
    returns that directory; the worktree is removed again."""
    tree = tmp / "tree"
    subprocess.run(["git", "worktree", "add", "-q", "--detach", str(tree), commit], cwd=REPO, check=True)
    try:
        env = dict(os.environ, CARGO_TARGET_DIR=str(REPO / "target" / "before"))
        subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-pack", "--", "--out", str(tmp / "dist")],
                       cwd=tree, env=env, check=True, stdout=subprocess.DEVNULL)
    finally:
        subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=REPO, check=True)
    return tmp / "dist"
