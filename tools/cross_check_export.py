"""Exports both FMUs in the FMI Cross-Check layout:

    dist/cross-check/fmus/2.0/cs/linux64/flexible-joint-fmu/<version>/<model>/
        <model>.fmu, <model>_ref.csv, <model>_in.csv, <model>_ref.opt, ReadMe.md

The inputs are those of the Fig. 3 closed loop (headline reading, 20 s): the controller's u for
the plant, the plant's link angles for the controller, every 10 ms. The references are each
FMU alone driven by its inputs through fmpy's simulate_fmu at a 1 ms step.

    .venv/bin/python tools/cross_check_export.py [--stop 20]
"""

import argparse
import re
import shutil
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python-tests"))

from fmpy import simulate_fmu  # noqa: E402

from closed_loop import simulate  # noqa: E402
from fmusim import DIST, fmu_path  # noqa: E402

TOOL = "flexible-joint-fmu"
# The tool version of the layout: the crate's version.
REPO = Path(__file__).resolve().parent.parent
VERSION = re.search(r'^version = "([^"]+)"', (REPO / "Cargo.toml").read_text(), re.M).group(1)
STEP = 0.001
OUTPUT_INTERVAL = 0.01

MODELS = {
    "FlexibleJointPlant": {
        "inputs": {"u1": "u1", "u2": "u2"},
        "outputs": ["theta1", "theta2", "T1", "T2"],
        "start": {"disturbance.atan_gain": 0.01},
        "about": "the two-link flexible-joint manipulator of eq. (1) with deadzone, backlash, "
                 "disturbances (white noise, seed 1) and payload changes",
    },
    "FlexibleJointController": {
        "inputs": {"y1": "theta1", "y2": "theta2", "r1": None, "r2": None},
        "outputs": ["u1", "u2", "theta_d1", "theta_d2"],
        "start": {},
        "about": "the output-feedback backstepping HODNN controller of Section III",
    },
}


def write_csv(path, time, columns):
    names = ["time"] + list(columns)
    with open(path, "w") as f:
        f.write(",".join(f'"{n}"' for n in names) + "\n")
        for k, t in enumerate(time):
            f.write(",".join([repr(float(t))] + [repr(float(columns[n][k])) for n in columns]) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stop", type=float, default=20.0)
    ap.add_argument("--out", type=Path, default=DIST / "cross-check")
    ap.add_argument("--model", action="append", choices=list(MODELS), help="only these models")
    args = ap.parse_args()
    loop = simulate(stop=args.stop, plant_params={"disturbance.atan_gain": 0.01})
    every = int(round(OUTPUT_INTERVAL / STEP))
    t_in = loop["time"][::every]
    for model, spec in MODELS.items():
        if args.model and model not in args.model:
            continue
        d = args.out / "fmus" / "2.0" / "cs" / "linux64" / TOOL / VERSION / model
        if d.exists():
            shutil.rmtree(d)
        d.mkdir(parents=True)
        shutil.copy(fmu_path(model), d / f"{model}.fmu")
        columns = {name: loop[source][::every] if source else np.zeros(len(t_in))
                   for name, source in spec["inputs"].items()}
        write_csv(d / f"{model}_in.csv", t_in, columns)
        signal = np.array(list(zip(t_in, *columns.values())),
                          dtype=[("time", np.float64)] + [(n, np.float64) for n in columns])
        res = simulate_fmu(str(d / f"{model}.fmu"), stop_time=args.stop, output_interval=STEP,
                           input=signal, output=spec["outputs"], start_values=spec["start"])
        res = res[::every]
        write_csv(d / f"{model}_ref.csv", res["time"], {n: res[n] for n in spec["outputs"]})
        (d / f"{model}_ref.opt").write_text(
            f"StartTime,0.0\nStopTime,{args.stop}\nStepSize,{STEP}\nRelTol,0.0001\n")
        start = ", ".join(f"{k} = {v}" for k, v in spec["start"].items()) or "none (all start values)"
        (d / "ReadMe.md").write_text(
            f"# {model}\n\n{model}.fmu is {spec['about']} (W. Chatlatanagulchai and P. H. Meckl, "
            f"Backstepping High-Order Differential Neural Network Control of Flexible-Joint "
            f"Manipulator).\n\nExported by {TOOL} {VERSION} (Rust, FMI 2.0 Co-Simulation, "
            f"linux64).\n\nReference: fmpy simulate_fmu, communication step {STEP} s, inputs from "
            f"{model}_in.csv (the Fig. 3 closed loop, sampled every {OUTPUT_INTERVAL} s, linearly "
            f"interpolated), outputs every {OUTPUT_INTERVAL} s. Start values changed: {start}.\n")
        print(f"wrote {d}")


if __name__ == "__main__":
    main()
