"""The cases of the whole workspace through the FMUs (python-tests/workspace.py), at 1 ms and
at the longest step served (4 ms), fmpy's FMU2Slave under the Jacobi order. Prints a Markdown
table and, with --write, puts it into README.md between `<!-- workspace: begin -->` and
`<!-- workspace: end -->`.

    .venv/bin/python tools/workspace.py [--write]

Judged by the yardstick (python-tests/yardstick.py) over each case's last 10 s, from 2 s after
the command's last jump; "largest error" is abs(θ − θref) over the whole run, the motion
included."""

import argparse
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(REPO / "python-tests"))
sys.path.append(str(HERE))

from workspace import CASES, run_case  # noqa: E402
from yardstick import COLUMNS, cells, verdict  # noqa: E402


def table():
    rows = [f"| case | step | {COLUMNS} | largest error, whole run (rad) | supervisor actions "
            "| within twice the bars |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for name in CASES:
        for step in (0.001, 0.004):
            run, m = run_case(name, step=step)
            rows.append(f"| {name} | {step * 1e3:g} ms | {cells(m)} | {m['worst_error']:.3f} "
                        f"| {run.supervisor_actions} | {verdict(m, 2.0)} |")
    return "\n".join(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--write", action="store_true", help="put the table into README.md")
    args = ap.parse_args()
    text = table()
    print(text)
    if args.write:
        from blocks import write_block

        write_block(REPO / "README.md", "workspace", text)


if __name__ == "__main__":
    main()
