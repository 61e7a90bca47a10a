"""One controller configuration, unchanged, on scenarios other than Fig. 3's, against twice the
headline bars of issue 3 (RMS 0.02 rad, max 0.10 rad after 2 s, 5 % of samples at the limit,
mean |du| 0.05 N.m per sample). Prints a Markdown table; with --write (and no --parameters) it
goes into README.md, block `scenarios`. The masters and communication steps are tools/masters.py's.

    .venv/bin/python tools/scenarios.py [--parameters parameters/COMPONENT/FILE.ssv] [--stop 40] [--write]
"""

import argparse
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python-tests"))

from closed_loop import load_parameter_sets, metrics, simulate  # noqa: E402

BARS = {"rms": 0.02, "max_after_settle": 0.10, "saturated": 0.05, "mean_du": 0.05}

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
    lines = ["| scenario | RMS (rad) j1 / j2 | max after 2 s (rad) | at ±u_max | mean abs(du) (N·m) | within 2× the headline bars |",
             "|---|---|---|---|---|---|"]
    print("\n".join(lines))
    for name, plant, controller, command, step in SCENARIOS:
        run = simulate(stop=args.stop, step=step, plant_params=dict(base_plant, **plant),
                       controller_params=dict(base_controller, **controller), command=command)
        m = metrics(run)
        ok = not m["diverged"] and all(m[f"{k}{j}"] <= 2 * bar for k, bar in BARS.items() for j in (1, 2))
        pair = lambda k, f: " / ".join(format(m[f"{k}{j}"], f) for j in (1, 2))  # noqa: E731
        lines.append(f"| {name} | {pair('rms', '.4f')} | {pair('max_after_settle', '.3f')} | "
                     f"{pair('saturated', '.1%')} | {pair('mean_du', '.4f')} | {'yes' if ok else 'no'} |")
        print(lines[-1], flush=True)
    if args.write:
        sys.path.insert(0, str(Path(__file__).resolve().parent))
        from blocks import write_block

        write_block(Path(__file__).resolve().parent.parent / "README.md", "scenarios", "\n".join(lines))


if __name__ == "__main__":
    main()
