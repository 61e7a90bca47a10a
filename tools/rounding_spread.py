"""How much the Fig. 3 figures of merit move under last-bit perturbations, and why.

The closed loop hunts across the plant's backlash gap (u oscillating just outside the band where
deadzone and backlash pass no torque); that oscillation amplifies any difference in the last bits
(about 5 /s on average, 11-15 /s in the seconds after a reference edge) until it saturates at the
size of the oscillation, a few mrad, by t = 5 s. Which swing becomes the largest error after 2 s is
then a matter of the last bits. This script runs the native master (both FMUs from dist/) on the
headline scenario with perturbations that change nothing but rounding: the observer Jacobian by
central differences instead of analytically (relative difference ~1e-10), and initial plant states
of 1e-12 instead of 0. It prints each run's figures, their min / median / max, and the largest
difference between any run and the default, with the backlash on (Section IV) and off.

    cargo run --release -p fmu-pack && cargo build --release -p fmu-cosim
    .venv/bin/python tools/rounding_spread.py [--stop 40] [--write]

With --write, the summary table goes into docs/performance.md between the markers
`<!-- spread: begin -->` and `<!-- spread: end -->`.
"""

import argparse
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "python-tests"))

from closed_loop import Run, metrics  # noqa: E402

sys.path.append(str(REPO / "tools"))
from blocks import write_block  # noqa: E402

COLUMNS = ["time", "theta1", "theta2", "u1", "u2", "theta_d1", "theta_d2", "theta_ref1", "theta_ref2"]  # fmu-cosim --csv
COSIM = REPO / "target" / "release" / "fmu-cosim"
DIST = REPO / "dist"
HEADLINE = ["plant.disturbance.atan_gain=0.01"]
BACKLASH_OFF = ["plant.backlash.enabled=false"]
VARIANTS = [
    ("default (analytic Jacobian)", []),
    ("observer.jacobian_step 5e-7", ["controller.observer.jacobian_step=5e-7"]),
    ("observer.jacobian_step 1e-6", ["controller.observer.jacobian_step=1e-6"]),
    ("observer.jacobian_step 2e-6", ["controller.observer.jacobian_step=2e-6"]),
    ("observer.jacobian_step 1e-5", ["controller.observer.jacobian_step=1e-5"]),
    ("theta1(0) = 1e-12 rad", ["plant.initial.theta1=1e-12"]),
    ("theta2(0) = 1e-12 rad", ["plant.initial.theta2=1e-12"]),
    ("T2(0) = 1e-12 N.m", ["plant.initial.T2=1e-12"]),
]


def run(sets, stop):
    """One native closed-loop run; returns its columns (COLUMNS: fmu-cosim --csv)."""
    with tempfile.TemporaryDirectory() as tmp:
        csv = Path(tmp) / "run.csv"
        cmd = [str(COSIM), "--dist", str(DIST), "--stop", str(stop), "--csv", str(csv)]
        for s in HEADLINE + sets:
            cmd += ["--set", s]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)}: {r.stderr}")
        return np.loadtxt(csv, delimiter=",", skiprows=1)


def figures(d):
    """RMS error per joint and max abs error after 2 s per joint (rad), as tools/compare.py."""
    return metrics(Run(COLUMNS, d))


def study(extra, stop):
    """Runs every variant with `extra` start values; returns [(label, figures, max difference to the default)]."""
    rows, base = [], None
    for label, sets in VARIANTS:
        d = run(extra + sets, stop)
        base = d if base is None else base
        diff = float(np.abs(d[:, 1:3] - base[:, 1:3]).max())
        rows.append((label, figures(d), diff))
    return rows


def report(title, rows):
    print(f"\n{title}\n")
    print("| run | RMS (mrad) j1 / j2 | max after 2 s (mrad) j1 / j2 | max abs(theta - theta of the default) (rad) |")
    print("|---|---|---|---|")
    for label, f, diff in rows:
        print(f"| {label} | {f['rms1'] * 1e3:.2f} / {f['rms2'] * 1e3:.2f} | "
              f"{f['max_after_settle1'] * 1e3:.2f} / {f['max_after_settle2'] * 1e3:.2f} | {diff:.1e} |")
    for key, name in (("rms1", "RMS j1"), ("rms2", "RMS j2"), ("max_after_settle1", "max after 2 s j1"),
                      ("max_after_settle2", "max after 2 s j2")):
        values = [f[key] * 1e3 for _, f, _ in rows]
        print(f"{name:18s} min {min(values):6.2f}  median {statistics.median(values):6.2f}  "
              f"max {max(values):6.2f} mrad")


def summary(on, off):
    """The Markdown table of docs/performance.md: min / median / max over the runs, and the default."""
    lines = ["| figure (mrad) | min | median | max | default |", "|---|---|---|---|---|"]
    for title, pair in (("RMS error, joint 1 / 2", ("rms1", "rms2")),
                        ("max error after 2 s, joint 1 / 2", ("max_after_settle1", "max_after_settle2"))):
        cells = []
        for pick in (min, statistics.median, max, lambda v: v[0]):
            cells.append(" / ".join(f"{pick([f[k] * 1e3 for _, f, _ in on]):.2f}" for k in pair))
        lines.append(f"| {title} | " + " | ".join(cells) + " |")
    spread_off = max(d for _, _, d in off)
    f = off[0][1]
    lines.append(f"| the same with the backlash off: RMS; max after 2 s | {f['rms1'] * 1e3:.2f} / "
                 f"{f['rms2'] * 1e3:.2f}; {f['max_after_settle1'] * 1e3:.2f} / {f['max_after_settle2'] * 1e3:.2f} "
                 f"(default; largest difference between runs {spread_off:.1e} rad) | | | |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stop", type=float, default=40.0)
    ap.add_argument("--write", action="store_true", help="write the summary into docs/performance.md")
    args = ap.parse_args()
    if not COSIM.is_file():
        sys.exit(f"{COSIM} is missing: cargo build --release -p fmu-cosim")
    on = study([], args.stop)
    report(f"Headline scenario (arctan x0.01), {args.stop:g} s, backlash on (Section IV)", on)
    off = study(BACKLASH_OFF, args.stop)
    report(f"The same with the backlash off (T = tau), {args.stop:g} s", off)
    text = summary(on, off)
    print("\n" + text)
    if args.write:
        write_block(REPO / "docs" / "performance.md", "spread", text)


if __name__ == "__main__":
    main()
