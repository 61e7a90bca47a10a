"""What the models' transcendental functions from the libm crate (crates/common/src/math.rs, the
same bits on every platform) cost against the C library's (glibc's on Linux), per controller
sample and per plant step: `fmu-cosim --compare-cost` times this build's FMUs and those of a
build before the change in one run, in alternating batches of closed-loop steps (the Fig. 3
loop, 1 ms), so that the host's load falls on both alike. Prints a Markdown table and, with
--write, puts it into docs/performance.md (block `math-cost`).

    .venv/bin/python tools/math_cost.py --before DIST --before-commit COMMIT [--write]

DIST is the dist/ of COMMIT's build, e.g. of a checkout of it:
`git worktree add BEFORE COMMIT && (cd BEFORE && cargo run --release -p fmu-pack)`, DIST =
BEFORE/dist. Needs target/release/fmu-cosim and this build's dist/.
"""

import argparse
import re
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(HERE))
from blocks import write_block  # noqa: E402
from cost import machine  # noqa: E402

COSIM = REPO / "target" / "release" / "fmu-cosim"
LINE = re.compile(r"median ([\d.]+) us\s+IQR ([\d.]+) \.\. ([\d.]+)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--before", required=True, help="the dist/ of the build before")
    ap.add_argument("--before-commit", required=True, help="the commit that build is of")
    ap.add_argument("--write", action="store_true", help="write the block into docs/performance.md")
    args = ap.parse_args()
    where = machine()
    out = subprocess.run([str(COSIM), "--dist", "dist", "--compare-cost", args.before], cwd=REPO,
                         check=True, capture_output=True, text=True).stdout
    print(out, end="")
    stats = LINE.findall(out)
    ratios = re.findall(r"ratio of the medians.*: ([\d.]+)", out)
    if len(stats) != 4 or len(ratios) != 2:
        raise SystemExit("fmu-cosim --compare-cost printed no controller and plant medians")
    fmt = lambda s: f"{float(s[0]):.3f} µs (IQR {float(s[1]):.3f}–{float(s[2]):.3f})"  # noqa: E731
    commit = args.before_commit
    rows = [("controller: set y, get u, `fmi2DoStep` (one 1 ms sample)", stats[0], stats[1], ratios[0]),
            ("plant: set u, `fmi2DoStep` of 1 ms", stats[2], stats[3], ratios[1])]
    lines = [f"Machine: {where}. Written by `.venv/bin/python tools/math_cost.py --write --before "
             f"BEFORE/dist --before-commit {commit}`, BEFORE a checkout of commit {commit} (the models "
             "with std's functions: glibc's here) built by `cargo run --release -p fmu-pack`; "
             "`target/release/fmu-cosim --compare-cost BEFORE/dist`, 40 alternating batches of 500 "
             "closed-loop steps per build.", "",
             f"| per closed-loop step, Fig. 3 loop | this build (libm) | commit {commit} (glibc) | ratio |",
             "|---|---|---|---|"]
    lines += [f"| {what} | {fmt(a)} | {fmt(b)} | {float(r):.3f} |" for what, a, b, r in rows]
    text = "\n".join(lines)
    print(text)
    if args.write:
        write_block(REPO / "docs" / "performance.md", "math-cost", text)


if __name__ == "__main__":
    main()
