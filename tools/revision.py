"""The FMUs of an earlier git revision, for a before/after measurement made in one run: packed in a
temporary worktree of this repository, the build cached in target/before/ (tools/cost.py,
tools/callgrind.py)."""

import os
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def this_fmu_profile() -> dict:
    """This tree's `[profile.fmu]` settings that an earlier revision may lack (link-time
    optimisation, codegen units), as the environment variables that impose them on its build."""
    import tomllib

    profile = tomllib.loads((REPO / "Cargo.toml").read_text())["profile"]["fmu"]
    return {f"CARGO_PROFILE_FMU_{key.upper().replace('-', '_')}": str(profile[key]).lower()
            for key in ("lto", "codegen-units") if key in profile}


def short_commit(rev: str) -> str:
    """The abbreviated commit of a git revision (a commit, a tag, HEAD~3)."""
    return subprocess.run(["git", "rev-parse", "--short", rev], cwd=REPO, check=True,
                          capture_output=True, text=True).stdout.strip()


def before_builds(commit: str) -> list[tuple[str, dict | None]]:
    """The builds of `commit` a before/after comparison measures, as (label, profile override):
    as it was built, and, when this tree's FMU profile sets what an earlier one may lack, with
    that profile too (what the code costs, apart from what the build gains)."""
    settings = this_fmu_profile()
    builds = [(f"the build of commit {commit}", None)]
    if settings:
        described = ", ".join(f"{k.removeprefix('CARGO_PROFILE_FMU_').lower().replace('_', '-')} = {v}"
                              for k, v in settings.items())
        builds.append((f"commit {commit} built with this build's profile ({described})", settings))
    return builds


def build_revision(commit: str, tmp: Path, profile: dict | None = None) -> Path:
    """Packs the FMUs of `commit` into `tmp`/dist (its fmu-pack, every platform it packs) and
    returns that directory; the worktree is removed again. `profile`: environment variables that
    override its build profile (see `this_fmu_profile`)."""
    tree = tmp / "tree"
    subprocess.run(["git", "worktree", "add", "-q", "--detach", str(tree), commit], cwd=REPO, check=True)
    try:
        # The revision's own profile unless `profile` says otherwise, whatever the shell sets.
        env = {k: v for k, v in os.environ.items() if not k.startswith("CARGO_PROFILE_FMU_")}
        env.update(CARGO_TARGET_DIR=str(REPO / "target" / "before"), **(profile or {}))
        subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-pack", "--", "--out", str(tmp / "dist")],
                       cwd=tree, env=env, check=True, stdout=subprocess.DEVNULL)
    finally:
        subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=REPO, check=True)
    return tmp / "dist"
