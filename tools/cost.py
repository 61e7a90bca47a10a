"""The per-step costs of both FMUs in both FMI versions, the per-call tail of the controller, and
the native closed loop's real-time factor, on this machine (named from /proc/cpuinfo and lscpu).
Prints a Markdown table and, with --write, puts it into README.md and docs/performance.md between
the markers `<!-- cost: begin -->` and `<!-- cost: end -->`, and the tables of
`observer.jacobian_period` and `backstepping.newton_period` (speed and figures of the native loop)
into docs/performance.md (`<!-- jacobian-period: ... -->`, `<!-- newton-period: ... -->`). With
--before REV (a git revision: a commit, a tag) it builds that revision's FMUs in a temporary
worktree (its build cached in target/before/) and times its controller against this one's in
three runs of alternating batches (`fmu-cosim --compare-cost`): the median and the range of their
ratios.

    .venv/bin/python tools/cost.py [--before REV] [--write]

Timings move with the host's load: the load average at the start is printed with the figures, and
a before/after comparison is only made inside one run of alternating batches.
"""

import argparse
import json
import os
import re
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.append(str(HERE))

from blocks import write_block  # noqa: E402

COSIM = REPO / "target" / "release" / "fmu-cosim"
STAT = re.compile(r"^(?P<name>.+?)\s+median\s+(?P<median>[\d.]+) us\s+IQR\s+(?P<lo>[\d.]+) \.\.\s+(?P<hi>[\d.]+)")
TAIL = re.compile(r"p50\s+(?P<p50>[\d.]+) us\s+p99\s+(?P<p99>[\d.]+)\s+p99\.9\s+(?P<p999>[\d.]+)\s+max\s+(?P<max>[\d.]+)")


def machine() -> str:
    cpuinfo = Path("/proc/cpuinfo").read_text()
    model = re.search(r"^model name\s*:\s*(.+)$", cpuinfo, re.M).group(1).strip()
    mhz = re.search(r"^cpu MHz\s*:\s*([\d.]+)", cpuinfo, re.M)
    family = re.search(r"^cpu family\s*:\s*(\d+)", cpuinfo, re.M).group(1)
    number = re.search(r"^model\s*:\s*(\d+)", cpuinfo, re.M).group(1)
    lscpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    hypervisor = re.search(r"Hypervisor vendor:\s*(.+)", lscpu)
    clock = f", {float(mhz.group(1)) / 1000:.2f} GHz" if mhz else ""
    virtual = f", virtual ({hypervisor.group(1).strip()})" if hypervisor else ""
    return (f"{model} (family {family}, model {number}{clock}), {os.cpu_count()} cores{virtual}; "
            f"load average {os.getloadavg()[0]:.2f} at the start")


def bench(name: str) -> list[str]:
    out = subprocess.run(["cargo", "bench", "-q", "--bench", name], cwd=REPO, check=True,
                         capture_output=True, text=True).stdout
    print(out, end="")
    return out.splitlines()


def stat(lines: list[str], prefix: str) -> str:
    for line in lines:
        m = STAT.match(line)
        if m and m["name"].startswith(prefix):
            return f"{float(m['median']):.2f} µs (IQR {float(m['lo']):.2f}–{float(m['hi']):.2f})"
    raise SystemExit(f"no line '{prefix}' in the benchmark's output")


def period_sweep(name: str, periods, default: int) -> str:
    """What the controller parameter `name` (a period in samples) buys: the native loop's speed
    (the fastest of three rounds that take the periods in turn, so that a slow spell of the host
    falls on all of them) and figures for each of `periods`."""
    short = name.split(".")[-1]
    lines = [f"| `{short}` | real-time factor (fastest of 3 rounds of 3) | RMS (rad) j1 / j2 | "
             "max after 2 s (rad) | mean abs(du) (N·m) |", "|---|---|---|---|---|"]

    def base(period):
        return [str(COSIM), "--set", "plant.disturbance.atan_gain=0.01", "--set", f"controller.{name}={period}"]

    factor = {p: 0 for p in periods}
    for _ in range(3):
        for period in periods:
            speed = subprocess.run(base(period) + ["--repeat", "3"], cwd=REPO, check=True, capture_output=True,
                                   text=True).stdout.strip().splitlines()[-1]
            factor[period] = max(factor[period], int(re.search(r"factor (\d+)", speed)[1]))
    for period in periods:
        out = subprocess.run(base(period) + ["--metrics"], cwd=REPO, check=True, capture_output=True,
                             text=True).stdout.strip().splitlines()[-1]
        f = json.loads(out)
        label = f"{period} (default)" if period == default else str(period)
        lines.append(f"| {label} | {factor[period]} | {f['rms1']:.4f} / {f['rms2']:.4f} | "
                     f"{f['max_after_settle1']:.4f} / {f['max_after_settle2']:.4f} | "
                     f"{f['mean_du1']:.4f} / {f['mean_du2']:.4f} |")
    return "\n".join(lines)


def compare_with(commit: str, profile: dict | None = None) -> list[str]:
    """`fmu-cosim --compare-cost` against the FMUs of `commit` (tools/revision.py; `profile`:
    its build profile overridden), three times: a host whose speed changes within one run (a
    virtual machine beside busy neighbours) moves one run's ratio; the table gives the median and
    the range."""
    import tempfile

    from revision import build_revision

    with tempfile.TemporaryDirectory() as tmp:
        dist = build_revision(commit, Path(tmp), profile)
        return [subprocess.run([str(COSIM), "--compare-cost", str(dist)], cwd=REPO, check=True,
                               capture_output=True, text=True).stdout for _ in range(3)]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--before", metavar="REV", help="a git revision whose build is timed against this one")
    ap.add_argument("--write", action="store_true", help="write the block into README.md and docs/performance.md")
    args = ap.parse_args()
    where = machine()
    subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-pack"], cwd=REPO, check=True)
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "fmu-cosim"], cwd=REPO, check=True)
    controller = bench("step_cost")
    plant = bench("plant_step_cost")
    rows = [
        ("controller `fmi2DoStep`, one 1 ms sample, C ABI (median of 40 batches of 500)",
         stat(controller, "fmi2DoStep, controller (one"), "`cargo bench --bench step_cost`"),
        ("controller `fmi3DoStep`, the same, batches alternating with 2.0's",
         stat(controller, "fmi3DoStep, controller (one"), "`cargo bench --bench step_cost`"),
        ("plant `fmi2DoStep` of 1 ms (one RK4 substep), C ABI",
         stat(plant, "fmi2DoStep, plant"), "`cargo bench --bench plant_step_cost`"),
        ("plant `fmi3DoStep` of 1 ms, batches alternating with 2.0's",
         stat(plant, "fmi3DoStep, plant"), "`cargo bench --bench plant_step_cost`"),
        ("controller, one control period over a 1 / 2 / 4 ms step, plain Rust (medians)",
         " / ".join(stat(controller, f"controller advance of {ms} ms").split(" (")[0] for ms in (1, 2, 4)),
         "`cargo bench --bench step_cost`"),
        ("plant, one 1 ms step in 1 / 2 / 4 / 8 RK4 substeps (`solver.max_substep`), plain Rust (medians)",
         " / ".join(stat(controller, f"plant step of 1 ms, {n} RK4").split(" (")[0] for n in (1, 2, 4, 8)),
         "`cargo bench --bench step_cost`"),
    ]
    tail = next(TAIL.search(line) for line in controller if "per call" in line and TAIL.search(line))
    rows.append(("controller `fmi2DoStep` per call, 40 000 calls: p50 / p99 / p99.9 / max",
                 f"{float(tail['p50']):.2f} / {float(tail['p99']):.2f} / {float(tail['p999']):.1f} / "
                 f"{float(tail['max']):.0f} µs", "`cargo bench --bench step_cost`"))
    loop = subprocess.run([str(COSIM), "--repeat", "5", "--set", "plant.disturbance.atan_gain=0.01"],
                          cwd=REPO, check=True, capture_output=True, text=True).stdout.strip().splitlines()[-1]
    print(loop)
    m = re.search(r"in ([\d.]+) s of wall time.*factor (\d+)", loop)
    rows.append(("40 s Fig. 3 closed loop, native master, both FMI 2.0 FMUs `dlopen`ed (fastest of 5)",
                 f"{float(m[1]):.3f} s: {m[2]}× real time",
                 "`cargo run --release -p fmu-cosim -- --repeat 5 --set plant.disturbance.atan_gain=0.01`"))
    commit = None
    if args.before:
        from revision import before_builds, short_commit

        commit = short_commit(args.before)
        for label, override in before_builds(commit):
            runs = []
            for out in compare_with(commit, override):
                print(out, end="")
                medians = re.findall(r"median ([\d.]+) us", out)
                ratio = re.search(r"ratio of the medians.*: ([\d.]+)", out)[1]
                runs.append((float(ratio), float(medians[0]), float(medians[1])))
            runs.sort()
            ratio, this, that = runs[1]
            rows.append((f"controller per step (set y, get u, `fmi2DoStep`): this build / {label}, alternating "
                         "batches, the median of three runs (the range of their ratios)",
                         f"{this:.2f} / {that:.2f} µs: ratio {ratio:.3f} ({runs[0][0]:.3f}–{runs[2][0]:.3f})",
                         f"`.venv/bin/python tools/cost.py --before {commit}`"))
    before = f" --before {commit}" if commit else ""
    table = [f"Machine: {where}. Written by `.venv/bin/python tools/cost.py --write{before}`.", "",
             "| what | measured | command |", "|---|---|---|"]
    table += [f"| {what} | {value} | {command} |" for what, value, command in rows]
    text = "\n".join(table)
    print(text)
    period = period_sweep("observer.jacobian_period", (1, 2, 5, 10), 2)
    print(period)
    newton = period_sweep("backstepping.newton_period", (1, 2, 5, 10, 20), 10)
    print(newton)
    if args.write:
        write_block(REPO / "README.md", "cost", text)
        write_block(REPO / "docs" / "performance.md", "cost", text)
        write_block(REPO / "docs" / "performance.md", "jacobian-period", period)
        write_block(REPO / "docs" / "performance.md", "newton-period", newton)


if __name__ == "__main__":
    main()
