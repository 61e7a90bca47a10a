"""Side-by-side figures of merit of controller configurations on both disturbance readings, as a
Markdown table (the README's comparison table is written by this script).

Each configuration is a list of parameter sets (parameters/*.ssv) applied on top of the Fig. 3
scenario; each runs with the arctan term of d_a1, d_a4 as printed (x1) and as x0.01.

    .venv/bin/python tools/compare.py [--stop 40] [--config NAME=parameters/DIR/A.ssv[+DIR/B.ssv] ...]
                                      [--write]

With --write (and the default configurations) the table goes into README.md, block `compare`.
"""

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python-tests"))

from closed_loop import load_parameter_sets, metrics, simulate  # noqa: E402
from fmusim import REPO  # noqa: E402
from yardstick import COLUMNS, cells, verdict  # noqa: E402

DEFAULT_CONFIGS = [
    ("default (FMU start values)", []),
    ("paper-literal", [REPO / "parameters" / "controller" / "paper-literal.ssv"]),
    ("paper-literal with g^1(0) = g^3(0) = I",
     [REPO / "parameters" / "controller" / "paper-literal.ssv", REPO / "parameters" / "controller" / "g-identity.ssv"]),
    ("link-angle PD baseline", [REPO / "parameters" / "controller" / "pd-baseline.ssv"]),
]


def row(name, reading, m):
    if m["status"] != "finished":
        cause = m["status"].split("fmi2DoStep: ", 1)[-1].split(";")[0].split(" (largest")[0]
        return (f"| {name} | {reading} | no: {m['status'].split(':')[0]}: fmi2Discard, {cause} "
                "| — | — | — | — | — | no |")
    finished = "no (error > 2π rad)" if m["diverged"] else "yes"
    return f"| {name} | {reading} | {finished} | {cells(m)} | {verdict(m)} |"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stop", type=float, default=40.0)
    ap.add_argument("--config", action="append", default=[],
                    help="NAME=parameters/DIR/A.ssv[+DIR/B.ssv]; repeatable (default: default, paper-literal, "
                         "paper-literal with g = I, PD baseline)")
    ap.add_argument("--write", action="store_true", help="write the table into README.md (block compare)")
    args = ap.parse_args()
    configs = [(name, paths.split("+")) for name, paths in (c.split("=", 1) for c in args.config)]
    configs = configs or DEFAULT_CONFIGS
    lines = [f"| controller | arctan term | 40 s without divergence | {COLUMNS} | within the bars |",
             "|---|---|---|---|---|---|---|---|---|"]
    print("\n".join(lines))
    for name, paths in configs:
        plant, controller = load_parameter_sets(paths)
        for reading, gain in (("×0.01", 0.01), ("as printed", 1.0)):
            p = dict(plant, **{"disturbance.atan_gain": gain})
            run = simulate(stop=args.stop, plant_params=p, controller_params=controller)
            lines.append(row(name, reading, metrics(run)))
            print(lines[-1], flush=True)
    if args.write:
        sys.path.insert(0, str(REPO / "tools"))
        from blocks import write_block

        write_block(REPO / "README.md", "compare", "\n".join(lines))


if __name__ == "__main__":
    main()
