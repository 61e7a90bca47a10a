"""The FMUs on every platform they ship for: each archive carries a binary for each platform its
FMI version names (FMI 2.0: linux64, win64; FMI 3.0: x86_64-linux, aarch64-linux,
x86_64-windows), each binary is built for its platform, exports the FMI functions the Linux
x86_64 one exports and imports system libraries only; fmusim and fmuCheck accept the
multi-platform archives; and the 40 s closed loop run by fmu-cosim built for Windows (under wine)
and for Linux aarch64 (under qemu-user), from the packed archives, writes the same CSV as on
Linux x86_64, byte for byte (tools/platforms.py).

A platform whose toolchain or runner is missing here is skipped with one line saying why, and
fails under CI=true (tools/toolchains.sh test installs them)."""

import os
import re
import struct
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

import engines
from fmusim import DIST, REPO

sys.path.insert(0, str(REPO / "tools"))
import platforms as plat  # noqa: E402

CI = os.environ.get("CI") == "true"
ARCHIVES = [("FlexibleJointPlant.fmu", 2), ("FlexibleJointController.fmu", 2),
            ("bench/PassThrough.fmu", 2), ("fmi3/FlexibleJointPlant.fmu", 3),
            ("fmi3/FlexibleJointController.fmu", 3)]


def require(platform):
    """Skips (one line) or, under CI=true, fails when the platform cannot be built or run here."""
    why = plat.unavailable(platform)
    if why:
        message = f"{platform.name}: {why} (tools/toolchains.sh test installs it)"
        if CI:
            pytest.fail(message)
        pytest.skip(message)


def members(archive):
    with zipfile.ZipFile(DIST / archive) as z:
        return {n: z.read(n) for n in z.namelist() if n.startswith("binaries/") and not n.endswith("/")}


def platform_of(entry):
    folder = entry.split("/")[1]
    return next(p for p in plat.PLATFORMS if folder in (p.fmi2, p.fmi3))


@pytest.mark.parametrize("archive,version", ARCHIVES)
def test_every_archive_carries_a_binary_for_each_platform_of_its_version(archive, version):
    identifier = Path(archive).stem
    binaries = members(archive)
    for p in plat.PLATFORMS:
        folder = p.folder(version)
        if folder is None:
            assert not any(p.fmi3 in n for n in binaries), binaries.keys()
            continue
        entry = f"binaries/{folder}/{identifier}.{'dll' if p.windows else 'so'}"
        if entry not in binaries:
            require(p)  # built here, so fmu-pack must have packed it
            pytest.fail(f"{archive} has no {entry}: {sorted(binaries)}")
    assert len(binaries) <= 3


def machine(binary):
    """The machine a binary is for: ELF e_machine or PE's Machine field."""
    if binary[:4] == b"\x7fELF":
        return {62: "x86_64", 183: "aarch64"}[struct.unpack_from("<H", binary, 18)[0]]
    assert binary[:2] == b"MZ"
    pe = struct.unpack_from("<I", binary, 0x3C)[0]
    assert binary[pe:pe + 4] == b"PE\0\0"
    return {0x8664: "x86_64"}[struct.unpack_from("<H", binary, pe + 4)[0]]


def exported(binary, windows):
    """The fmi2*/fmi3* functions a binary exports."""
    out = plat.objdump(binary, windows, "-p" if windows else "-T")
    if windows:
        table = out.split("[Ordinal/Name Pointer] Table", 1)[1]
        names = re.findall(r"^\s*\[\s*\d+\]\s+(\w+)", table, re.M)
    else:
        names = [line.split()[-1] for line in out.splitlines() if " .text" in line]
    return {n for n in names if re.fullmatch(r"fmi[23]\w+", n)}


@pytest.mark.parametrize("archive,version", ARCHIVES)
def test_each_binary_is_for_its_platform_and_exports_the_same_functions(archive, version):
    binaries = members(archive)
    reference = next(b for n, b in binaries.items() if platform_of(n) == plat.NATIVE)
    want = exported(reference, windows=False)
    # FMI 3.0: all 75 functions; FMI 2.0: the 34 common and Co-Simulation ones, and the plant's 10
    # Model Exchange ones (test_c_abi.py pins each library's set).
    assert len(want) == (75 if version == 3 else 44 if "Plant" in archive else 34), sorted(want)
    for entry, binary in binaries.items():
        p = platform_of(entry)
        assert machine(binary) == p.target.split("-")[0], entry
        assert exported(binary, p.windows) == want, entry


@pytest.mark.parametrize("archive,version", ARCHIVES)
def test_each_binary_imports_system_libraries_only(archive, version):
    for entry, binary in members(archive).items():
        windows = entry.endswith(".dll")
        names = plat.imports(binary, windows)
        assert names, entry
        if windows:
            assert not [n for n in names if "libgcc" in n.lower() or "winpthread" in n.lower()]
            assert {n.lower() for n in names} <= plat.WINDOWS_SYSTEM_DLLS, (entry, names)
        else:
            assert set(names) <= plat.LINUX_SYSTEM_LIBRARIES, (entry, names)


@pytest.mark.parametrize("archive,version", ARCHIVES)
def test_fmusim_validates_the_multi_platform_archive(archive, version):
    r = subprocess.run([str(engines.require("FMUSIM")), "validate", str(DIST / archive)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "error" not in (r.stdout + r.stderr).lower(), r.stdout + r.stderr


@pytest.mark.parametrize("archive", [a for a, v in ARCHIVES if v == 2])
def test_fmucheck_finds_no_error_in_the_multi_platform_archive(archive, tmp_path):
    log = tmp_path / "check.log"
    r = subprocess.run([str(engines.require("FMUCHECK")), "-k", "cs", "-s", "1", "-h", "0.001",
                        "-o", str(tmp_path / "out.csv"), "-e", str(log), str(DIST / archive)],
                       capture_output=True, text=True, timeout=300)
    text = log.read_text(errors="replace")
    counts = re.findall(r"(\d+) Error\(s\)", text)
    # Its exit status can be 0 with errors in the XML: the count in its log is the verdict.
    assert counts == ["0"], text[-3000:] + r.stdout[-1000:]
    assert "FATAL" not in text


@pytest.fixture(scope="module")
def loops(tmp_path_factory):
    """Every closed loop of tools/platforms.py, once per session, with the platforms it ran on."""
    available = [p for p in plat.PLATFORMS if not plat.unavailable(p)]
    for p in available:
        assert p.cosim().is_file(), f"{p.cosim()}: built by tools/test.sh (tools/platforms.py builds it)"
    return plat.runs(tmp_path_factory.mktemp("platforms"), available)


@pytest.mark.parametrize("target", [p.target for p in plat.PLATFORMS if not p.native])
def test_the_closed_loop_writes_the_same_csv_on_every_platform(target, loops):
    platform = next(p for p in plat.PLATFORMS if p.target == target)
    require(platform)
    mine = [r for r in loops if r.platform == platform]
    assert len(mine) == (2 if platform.fmi2 else 1) * len(plat.SCENARIOS)
    for run in mine:
        rows = run.csv.decode().splitlines()
        assert len(rows) == 40_002 and rows[0].startswith("time,"), rows[:2]
        assert rows[-1].startswith("4.00000000000000000e1,"), rows[-1]
        assert plat.identical(run, loops), (run.version, run.scenario)
    # The scenarios are different loops: the comparison would catch a platform that got one wrong.
    native = [r for r in loops if r.platform == plat.NATIVE and r.version == 3]
    assert native[0].csv != native[1].csv
