"""One controller configuration, unchanged, on scenarios other than Fig. 3's, judged by the
yardstick (python-tests/yardstick.py: the link angles against the user's reference) with twice
the README's bars. Prints a Markdown table; with --write (and no --parameters) it
goes into README.md, block `scenarios`. The masters and communication steps are tools/masters.py's.

    .venv/bin/python tools/scenarios.py [--parameters parameters/COMPONENT/FILE.ssv] [--stop 40] [--write]
"""

import argparse
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python-tests"))

from closed_loop import load_parameter_sets, metrics, simulate  # noqa: E402
from yardstick import COLUMNS, cells, verdict  # noqa: E402

SCENARIOS = [
    ("Fig. 3, arctan x0.01 (headline)", {}, {}, None, 0.001),
    ("reference amplitude 6, period 16 s", {}, {"reference.amplitude": 6.0, "reference.period": 16.0}, None, 0.001),
    ("payload factor 4", {"payload.factor": 4.0}, {}, None, 0.001),
    ("noise seed 7", {"noise.seed": 7}, {}, None, 0.001),
    ("external command 0.8 sin(0.5 t), -0.6 sin(0.3 t)", {}, {"reference.source": 1},
     lambda t: (0.8 * math.sin(0.5 * t), -0.6 * math.sin(0.3 * t)), 0.001),
    ("communication step 2 ms, sample_period 2 ms", {}, {"sample_period": 0.002}, None, 0.002),
]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--parameters", type=Path, action="append", default=[])
    ap.add_argument("--stop", type=float, default=40.0)
    ap.add_argument("--write", action="store_true", help="write the table into README.md (block scenarios)")
    args = ap.parse_args()
    base_plant, base_controller = load_parameter_sets(args.parameters)
    base_plant = dict({"disturbance.atan_gain": 0.01}, **base_plant)
    lines = [f"| scenario | {COLUMNS} | within twice the bars |", "|---|---|---|---|---|---|---|"]
    print("\n".join(lines))
    for name, plant, controller, command, step in SCENARIOS:
        run = simulate(stop=args.stop, step=step, plant_params=dict(base_plant, **plant),
                       controller_params=dict(base_controller, **controller), command=command)
        m = metrics(run)
        lines.append(f"| {name} | {cells(m)} | {verdict(m, 2.0)} |")
        print(lines[-1], flush=True)
    if args.write:
        sys.path.insert(0, str(Path(__file__).resolve().parent))
        from blocks import write_block

        write_block(Path(__file__).resolve().parent.parent / "README.md", "scenarios", "\n".join(lines))


if __name__ == "__main__":
    main()
