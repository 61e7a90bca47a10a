"""The paper's Fig. 3 scenario in closed loop: plant FMU + controller FMU co-simulated with fmpy
at a 1 ms communication step for 40 s (deadzone, backlash, white noise, payload x3 windows).

Writes out/closed_loop.csv and out/closed_loop_fig3.png (the twelve panels of Fig. 3) and prints
the figures of merit (python-tests/yardstick.py: the plant's link angles against the reference the
user asked for, theta_ref, computed by the master from what the controller was given; beside it
how far the controller's own theta_d strayed from it).

    .venv/bin/python tools/closed_loop.py [--atan-gain 0.01|1] [--stop 40] [--seed 1] [--out out]
                                          [--parameters parameters/COMPONENT/FILE.ssv ...]
                                          [--write-figure headline|printed]

The plots of docs/figures: `--write-figure headline` and `--atan-gain 1 --write-figure printed`.
"""

import argparse
import csv
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python-tests"))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from closed_loop import load_parameter_sets, metrics, simulate  # noqa: E402
from fmusim import REPO  # noqa: E402


def fig3(run, path, title):
    t = run["time"]
    fig, ax = plt.subplots(6, 2, figsize=(13, 20))
    for j, col in ((1, 0), (2, 1)):
        a = ax[0, col]
        a.plot(t, run[f"theta{j}"], label=f"θ{j}")
        a.plot(t, run[f"theta_ref{j}"], "--", label=f"θ{j}d, the reference asked for")
        a.plot(t, run[f"theta_d{j}"], ":", label=f"θ{j}d of the controller")
        a.set_title(f"({'ac'[j - 1]}) θ{j} versus θ{j}d (rad)")
        a = ax[1, col]
        a.plot(t, run[f"theta{j}"] - run[f"theta_ref{j}"])
        a.set_title(f"({'bd'[j - 1]}) tracking error θ{j} − θ{j}d (rad)")
        a = ax[2, col]
        a.plot(t, run[f"f2{j}"], label=f"f2{j} (plant)")
        if f"f2{j}_hat" in run.columns:
            a.plot(t, run[f"f2{j}_hat"], "--", label=f"$\\hat f_{{2{j}}}$ (identifier)")
        else:
            a.text(0.5, 0.9, "this control law has no identifier: no $\\hat f_2$", transform=a.transAxes,
                   ha="center")
        a.set_title(f"({'ef'[j - 1]}) $f_{{2{j}}}$ versus $\\hat f_{{2{j}}}$ (rad/s²)")
        a = ax[3, col]
        a.plot(t, run[f"u{j}"])
        a.set_title(f"({'gh'[j - 1]}) actual input u{j} (N·m)")
        a = ax[4, col]
        a.plot(run[f"u{j}"], run[f"tau{j}"], ".", ms=1)
        a.set_title(f"({'ij'[j - 1]}) u{j} versus τ{j} (N·m)")
        a.set_xlabel(f"u{j}")
        a = ax[5, col]
        a.plot(run[f"tau{j}"], run[f"T{j}"], ".", ms=1)
        a.set_title(f"({'kl'[j - 1]}) τ{j} versus T{j} (N·m)")
        a.set_xlabel(f"τ{j}")
    for a in ax.flat:
        a.grid(True, alpha=0.3)
        if a.get_legend_handles_labels()[0]:
            a.legend(fontsize=8)
    for a in ax[:4].flat:
        a.set_xlabel("t (s)")
    fig.suptitle(title)
    fig.tight_layout(rect=(0, 0, 1, 0.98))
    fig.savefig(path, dpi=80)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--atan-gain", type=float, default=0.01,
                    help="plant disturbance.atan_gain: 0.01 (headline reading) or 1 (as printed)")
    ap.add_argument("--stop", type=float, default=40.0)
    ap.add_argument("--step", type=float, default=0.001)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", type=Path, default=REPO / "out")
    ap.add_argument("--parameters", type=Path, action="append", default=[],
                    help="a parameter file (parameters/*/*.ssv), applied after the options above; repeatable")
    ap.add_argument("--write-figure", metavar="NAME",
                    help="also copy the plot to docs/figures/fig3_NAME.png (headline: --atan-gain 0.01, "
                         "printed: --atan-gain 1)")
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)

    plant_params = {"disturbance.atan_gain": args.atan_gain, "noise.seed": args.seed}
    extra_plant, controller_params = load_parameter_sets(args.parameters)
    plant_params.update(extra_plant)
    run = simulate(stop=args.stop, step=args.step, plant_params=plant_params,
                   controller_params=controller_params)
    m = metrics(run)
    csv_path = args.out / "closed_loop.csv"
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(run.columns)
        w.writerows(run.data.tolist())
    png_path = args.out / "closed_loop_fig3.png"
    fig3(run, png_path, f"Fig. 3 scenario, closed loop (disturbance.atan_gain = "
                        f"{plant_params['disturbance.atan_gain']}, noise.seed = {plant_params['noise.seed']}"
                        f"{', ' + ', '.join(p.name for p in args.parameters) if args.parameters else ''}): {run.status}")
    print(json.dumps(m, indent=2))
    warnings = [msg for msg in run.messages if msg[0] >= 1]
    for msg in warnings[:10]:
        print("FMU:", msg)
    print(f"wrote {csv_path}")
    print(f"wrote {png_path}")
    if args.write_figure:
        import shutil

        figure = REPO / "docs" / "figures" / f"fig3_{args.write_figure}.png"
        shutil.copy(png_path, figure)
        print(f"wrote {figure}")


if __name__ == "__main__":
    main()
