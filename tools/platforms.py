"""The FMUs on every platform they carry a binary for, each run by fmu-cosim built for that
platform: Linux x86_64 natively, Windows x86_64 under wine, Linux aarch64 under qemu-user
(tools/cross.sh builds and runs them). For each FMI version, platform and scenario (the headline,
`--parameters parameters/plant/headline.ssv`; the printed disturbance, the FMUs' start values)
it runs the 40 s Fig. 3 closed loop from the packed archives (dist/*.fmu for FMI 2.0,
dist/fmi3/*.fmu for FMI 3.0; FMI 2.0 names no platform for aarch64), and prints its figures of
merit (`fmu-cosim --metrics`), its wall time and whether its CSV (`fmu-cosim --csv`) is
byte-identical to Linux x86_64's. It also lists each binary's size and what it imports.

    .venv/bin/python tools/platforms.py [--no-build] [--check] [--write]

--no-build    use the fmu-cosim binaries in target/ as they are (default: build them first)
--check       exit 1 if a CSV differs from Linux x86_64's or a platform could not run
--write       put the binaries' table and the closed loop's (without wall times) into README.md,
              block `platforms`

Needs dist/ (cargo run --release -p fmu-pack) and target/release/fmu-cosim
(cargo build --release -p fmu-cosim); tools/toolchains.sh test installs what the other platforms
need.
"""

import argparse
import json
import subprocess
import sys
import tempfile
import time
import zipfile
from dataclasses import dataclass
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(HERE))
from blocks import write_block  # noqa: E402

CROSS = ["bash", str(REPO / "tools" / "cross.sh")]
SCENARIOS = {
    "headline": ["--parameters", "parameters/plant/headline.ssv"],
    "printed disturbance": [],
}
# The DLLs a Windows binary may import: Windows' own (10 and later). Not libgcc_s,
# libwinpthread or any other runtime that would have to ship beside it.
WINDOWS_SYSTEM_DLLS = {"kernel32.dll", "msvcrt.dll", "ntdll.dll", "userenv.dll", "ws2_32.dll",
                       "api-ms-win-core-synch-l1-2-0.dll", "bcryptprimitives.dll"}
# The shared libraries a Linux binary may need: glibc's and libgcc_s (the unwinder every Rust
# program on Linux uses, part of the base system).
LINUX_SYSTEM_LIBRARIES = {"libc.so.6", "libm.so.6", "libgcc_s.so.1", "libpthread.so.0",
                          "libdl.so.2", "ld-linux-x86-64.so.2", "ld-linux-aarch64.so.1"}


@dataclass(frozen=True)
class Platform:
    target: str
    name: str
    fmi2: str | None
    fmi3: str
    runner: str  # how its programs run here

    @property
    def native(self) -> bool:
        return self.target == "x86_64-unknown-linux-gnu"

    @property
    def windows(self) -> bool:
        return "windows" in self.target

    def folder(self, version: int) -> str | None:
        return self.fmi3 if version == 3 else self.fmi2

    def cosim(self) -> Path:
        if self.native:
            return REPO / "target" / "release" / "fmu-cosim"
        exe = "fmu-cosim.exe" if self.windows else "fmu-cosim"
        return REPO / "target" / self.target / "fmu" / exe

    def command(self) -> list[str]:
        """The command line that runs this platform's fmu-cosim here."""
        if self.native:
            return [str(self.cosim())]
        return CROSS + ["run", self.target, str(self.cosim().relative_to(REPO))]


PLATFORMS = [
    Platform("x86_64-unknown-linux-gnu", "Linux x86_64", "linux64", "x86_64-linux", "natively"),
    Platform("x86_64-pc-windows-gnu", "Windows x86_64", "win64", "x86_64-windows", "wine"),
    Platform("aarch64-unknown-linux-gnu", "Linux aarch64", None, "aarch64-linux", "qemu-user"),
]
NATIVE = PLATFORMS[0]


def unavailable(platform: Platform) -> str | None:
    """Why this platform's programs cannot be built or run here (None when they can)."""
    if platform.native:
        return None
    for what in ("check", "can-run"):
        r = subprocess.run(CROSS + [what, platform.target], capture_output=True, text=True)
        if r.returncode != 0:
            return r.stdout.strip() or r.stderr.strip()
    return None


def build(platform: Platform) -> None:
    """Builds fmu-cosim for the platform (the `fmu` profile, like the FMUs' binaries)."""
    if platform.native:
        cmd = ["cargo", "build", "--release", "-q", "-p", "fmu-cosim"]
    else:
        cmd = CROSS + ["cargo", platform.target, "build", "-q", "--profile", "fmu", "-p", "fmu-cosim"]
    subprocess.run(cmd, cwd=REPO, check=True)


@dataclass
class Run:
    platform: Platform
    version: int
    scenario: str
    metrics: dict
    wall: float
    csv: bytes


def closed_loop(platform: Platform, version: int, scenario: str, out: Path) -> Run:
    """The 40 s closed loop of the packed FMUs of `version` by this platform's fmu-cosim."""
    dist = "dist" if version == 2 else "dist/fmi3"
    csv = out / f"fmi{version}-{platform.target}-{scenario.replace(' ', '-')}.csv"
    cmd = platform.command() + ["--dist", dist, "--stop", "40", "--metrics",
                                "--csv", str(csv), *SCENARIOS[scenario]]
    start = time.monotonic()
    r = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=600)
    wall = time.monotonic() - start
    lines = [line for line in r.stdout.splitlines() if line.startswith("{")]
    if r.returncode != 0 or not lines:
        raise RuntimeError(f"{' '.join(cmd)}: exit {r.returncode}: {r.stderr[-1500:]}")
    return Run(platform, version, scenario, json.loads(lines[-1]), wall, csv.read_bytes())


def runs(out: Path, platforms=PLATFORMS) -> list[Run]:
    """Every (FMI version, platform, scenario) whose platform the version names."""
    return [closed_loop(p, v, s, out) for v in (2, 3) for p in platforms if p.folder(v)
            for s in SCENARIOS]


def identical(run: Run, all_runs: list[Run]) -> bool:
    """Whether the run's CSV is byte-identical to Linux x86_64's of the same version and scenario."""
    native = next(r for r in all_runs if r.platform == NATIVE and r.version == run.version
                  and r.scenario == run.scenario)
    return run.csv == native.csv


def loop_table(all_runs: list[Run], wall: bool) -> str:
    head = "| FMI | platform, run | scenario | RMS j1 / j2 (rad) | max after 2 s j1 / j2 (rad) | supervisor actions |"
    rule = "|---|---|---|---|---|---|"
    if wall:
        head += " wall time |"
        rule += "---|"
    lines = [head + " CSV byte-identical to Linux x86_64's |", rule + "---|"]
    for r in all_runs:
        m = r.metrics
        row = (f"| {r.version}.0 | {r.platform.name}, {r.platform.runner} | {r.scenario} | "
               f"{m['rms1']:.5f} / {m['rms2']:.5f} | {m['max_after_settle1']:.4f} / "
               f"{m['max_after_settle2']:.4f} | {m.get('supervisor_actions', '')} |")
        if wall:
            row += f" {r.wall:.1f} s |"
        same = "(the reference)" if r.platform == NATIVE else ("yes" if identical(r, all_runs) else "**no**")
        lines.append(row + f" {same} |")
    return "\n".join(lines)


def objdump(binary: bytes, windows: bool, option: str) -> str:
    """What `objdump OPTION` says of a binary (objdump reads PE and ELF of any machine)."""
    with tempfile.NamedTemporaryFile(suffix=".dll" if windows else ".so") as f:
        f.write(binary)
        f.flush()
        return subprocess.run(["objdump", option, f.name], capture_output=True, text=True,
                              check=True).stdout


def imports(binary: bytes, windows: bool) -> list[str]:
    """The DLLs (PE) or shared libraries (ELF) a binary imports, from `objdump -p`."""
    out = objdump(binary, windows, "-p")
    key = "DLL Name:" if windows else "NEEDED"
    names = [line.split(key, 1)[1].strip() for line in out.splitlines() if key in line]
    # A DLL named twice (KERNEL32.dll and kernel32.dll) is one DLL.
    seen, unique = set(), []
    for n in names:
        if n.lower() not in seen:
            seen.add(n.lower())
            unique.append(n)
    return unique


def binaries() -> list[tuple[str, str, int, list[str]]]:
    """(archive, entry, size, imports) of every binary in the packed FMUs."""
    rows = []
    for fmu in [REPO / "dist" / "FlexibleJointPlant.fmu", REPO / "dist" / "FlexibleJointController.fmu",
                REPO / "dist" / "fmi3" / "FlexibleJointPlant.fmu",
                REPO / "dist" / "fmi3" / "FlexibleJointController.fmu"]:
        with zipfile.ZipFile(fmu) as z:
            for info in z.infolist():
                if info.filename.startswith("binaries/") and not info.is_dir():
                    data = z.read(info)
                    rows.append((str(fmu.relative_to(REPO)), info.filename, info.file_size,
                                 imports(data, info.filename.endswith(".dll"))))
    return rows


def binaries_table(rows) -> str:
    lines = ["| archive | binary | size | imports |", "|---|---|---|---|"]
    for archive, entry, size, names in rows:
        lines.append(f"| `{archive}` | `{entry}` | {size:,} B".replace(",", " ") +
                     f" | {', '.join(names)} |")
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--no-build", action="store_true", help="do not build fmu-cosim first")
    ap.add_argument("--check", action="store_true", help="exit 1 on a CSV that differs or a platform left out")
    ap.add_argument("--write", action="store_true", help="write the README block `platforms`")
    args = ap.parse_args()
    platforms, missing = [], []
    for p in PLATFORMS:
        why = unavailable(p)
        if why:
            missing.append(f"{p.name} left out: {why}")
        else:
            platforms.append(p)
            if not args.no_build:
                build(p)
    with tempfile.TemporaryDirectory() as tmp:
        all_runs = runs(Path(tmp), platforms)
    print(loop_table(all_runs, wall=True))
    for line in missing:
        print(line)
    rows = binaries()
    print()
    print(binaries_table(rows))
    if args.write:
        text = ("The 40 s Fig. 3 closed loop run by `fmu-cosim` built for each platform, from the "
                "packed archives:\n\n" + loop_table(all_runs, wall=False) +
                "\n\nThe binaries in the archives, with the DLLs or shared libraries each "
                "imports (`objdump -p`):\n\n" + binaries_table(rows))
        write_block(REPO / "README.md", "platforms", text)
    differ = [r for r in all_runs if not identical(r, all_runs)]
    if args.check and (differ or missing):
        for r in differ:
            print(f"CSV differs: FMI {r.version}.0, {r.platform.name}, {r.scenario}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
