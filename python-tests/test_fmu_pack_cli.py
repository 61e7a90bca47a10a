"""fmu-pack's command line: --help documents every option, and failures are clear."""

import os
import subprocess

from fmusim import REPO

FMU_PACK = REPO / "target" / "release" / "fmu-pack"


def run(*args, env=None):
    assert FMU_PACK.is_file(), "built by tools/test.sh (cargo run --release -p fmu-pack)"
    return subprocess.run([str(FMU_PACK), *args], capture_output=True, text=True, env=env)


def test_help_documents_every_option():
    r = run("--help")
    assert r.returncode == 0
    for option in ["--out DIR", "--debug", "--skip-build", "-h, --help"]:
        assert option in r.stdout, option
    assert "FlexibleJointLoop.ssp" in r.stdout and "binaries/linux64" in r.stdout


def test_unknown_option_and_missing_value():
    r = run("--frobnicate")
    assert r.returncode == 2 and "unknown option '--frobnicate'" in r.stderr
    r = run("--out")
    assert r.returncode == 2 and "--out needs a directory" in r.stderr


def test_unwritable_output_directory(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    r = run("--skip-build", "--out", str(blocker / "dist"))
    assert r.returncode == 1
    assert "fmu-pack: error: cannot create" in r.stderr and str(blocker) in r.stderr


def test_missing_toolchain():
    env = dict(os.environ, CARGO="/nonexistent/cargo")
    r = run("--out", "/tmp/fmu-pack-unused", env=env)
    assert r.returncode == 1
    assert "cannot run '/nonexistent/cargo' (is the Rust toolchain installed?)" in r.stderr
