"""The plant FMU under an open-loop torque profile, in the Section IV scenario (deadzone,
backlash, disturbances with white noise, payload x3 windows), 40 s at a 1 ms communication step.

Writes out/plant_open_loop.csv and out/plant_open_loop.png.

    .venv/bin/python tools/plant_open_loop.py [--stop 40] [--atan-gain 1] [--out out]
"""

import argparse
import csv
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python-tests"))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from fmusim import REPO, Slave, fmu_path  # noqa: E402

COLUMNS = ["time", "u1", "u2", "tau1", "tau2", "T1", "T2", "theta1", "theta2", "theta5", "theta6",
           "dtheta1", "dtheta2", "f21", "f22", "payload_scale"]


def torque(t):
    """A square wave on joint 1 and a slow sine on joint 2, both crossing the deadzone."""
    u1 = 0.35 if (t % 10.0) < 5.0 else -0.35
    u2 = 0.25 * math.sin(2 * math.pi * t / 8.0)
    return u1, u2


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stop", type=float, default=40.0)
    ap.add_argument("--step", type=float, default=0.001)
    ap.add_argument("--atan-gain", type=float, default=0.01,
                    help="disturbance.atan_gain: 1 as printed, 0.01 for the other reading")
    ap.add_argument("--out", type=Path, default=REPO / "out")
    ap.add_argument("--seed", type=int, default=1, help="noise.seed of the plant")
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)

    plant = Slave(fmu_path("FlexibleJointPlant"), instance_name="plant")
    plant.initialize(stop_time=args.stop, **{"disturbance.atan_gain": args.atan_gain, "noise.seed": args.seed})
    outputs = COLUMNS[1:]
    rows = []
    n = int(round(args.stop / args.step))
    for k in range(n + 1):
        t = k * args.step
        u1, u2 = torque(t)
        plant.set(u1=u1, u2=u2)
        rows.append([t] + plant.get(*outputs))
        if k < n:
            plant.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=args.step)
    plant.fmu.terminate()
    problems = [m for m in plant.messages if m[0] >= 1]
    plant.free()

    csv_path = args.out / "plant_open_loop.csv"
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        w.writerows(rows)

    col = {c: [r[i] for r in rows] for i, c in enumerate(COLUMNS)}
    fig, ax = plt.subplots(3, 2, figsize=(12, 10))
    t = col["time"]
    ax[0, 0].plot(t, col["theta1"], label="θ1 (link)")
    ax[0, 0].plot(t, col["theta5"], "--", label="θ5 (motor)")
    ax[0, 1].plot(t, col["theta2"], label="θ2 (link)")
    ax[0, 1].plot(t, col["theta6"], "--", label="θ6 (motor)")
    for a, j in ((ax[1, 0], 1), (ax[1, 1], 2)):
        a.plot(t, col[f"u{j}"], label=f"u{j}")
        a.plot(t, col[f"tau{j}"], label=f"τ{j} (deadzone)")
        a.plot(t, col[f"T{j}"], label=f"T{j} (backlash)")
    ax[2, 0].plot(t, col["f21"], label="f21")
    ax[2, 0].plot(t, col["f22"], label="f22")
    ax[2, 1].plot(t, col["payload_scale"], label="payload factor on M, V")
    titles = ["joint 1 angles (rad)", "joint 2 angles (rad)", "joint 1 torques (N.m)",
              "joint 2 torques (N.m)", "f2 of eq. (1) (rad/s²)", "payload"]
    for a, title in zip(ax.flat, titles):
        a.set_title(title)
        a.set_xlabel("t (s)")
        a.grid(True, alpha=0.3)
        a.legend(loc="best", fontsize=8)
    fig.suptitle(f"FlexibleJointPlant.fmu, open loop, Section IV scenario "
                 f"(disturbance.atan_gain = {args.atan_gain})")
    fig.tight_layout()
    png_path = args.out / "plant_open_loop.png"
    fig.savefig(png_path, dpi=90)

    print(f"simulated {args.stop} s in {n} steps of {args.step} s")
    print(f"final theta1 = {col['theta1'][-1]:.4f} rad, theta2 = {col['theta2'][-1]:.4f} rad")
    print(f"FMU messages with status >= fmi2Warning: {len(problems)}")
    print(f"wrote {csv_path}")
    print(f"wrote {png_path}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
