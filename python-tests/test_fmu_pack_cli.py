"""fmu-pack's command line: --help documents every option, and failures are clear."""

import os
import subprocess
import zipfile
from pathlib import Path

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


def test_a_missing_cross_toolchain_leaves_its_platforms_out_in_one_line(tmp_path):
    """On a PATH without the cross compilers fmu-pack packs the host's platform and says, in one
    line, which platforms it left out, why, and what tools/toolchains.sh could not install."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    for d in os.environ["PATH"].split(os.pathsep):
        if not os.path.isdir(d):
            continue
        for f in sorted(Path(d).iterdir()):
            link = bin_dir / f.name
            if f.name.startswith(("x86_64-w64-mingw32-", "aarch64-linux-gnu-")) or link.exists():
                continue
            link.symlink_to(f)
    env = dict(os.environ, PATH=str(bin_dir),
               FMU_PACK_TOOLCHAINS_NOTE="toolchains: gcc-mingw-w64-x86-64-win32 not installed (apt-get needs root)")
    r = run("--out", str(tmp_path / "dist"), env=env)
    assert r.returncode == 0, r.stderr
    lines = [line for line in r.stdout.splitlines() if "left out" in line]
    assert lines == [
        "fmu-pack: left out win64, x86_64-windows (no x86_64-w64-mingw32-gcc), aarch64-linux "
        "(no aarch64-linux-gnu-gcc): the FMUs carry linux64, x86_64-linux only; toolchains: "
        "gcc-mingw-w64-x86-64-win32 not installed (apt-get needs root)"], r.stdout
    for fmu, binaries in [("FlexibleJointPlant.fmu", ["binaries/linux64/FlexibleJointPlant.so"]),
                          ("fmi3/FlexibleJointPlant.fmu", ["binaries/x86_64-linux/FlexibleJointPlant.so"])]:
        with zipfile.ZipFile(tmp_path / "dist" / fmu) as z:
            assert [n for n in z.namelist() if n.startswith("binaries/")] == binaries
