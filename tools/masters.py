"""The default configuration under every master and communication step (issue 11): the Fig. 3
headline (arctan x0.01) with fmpy in both call orders, the native master, libcosim, fmpy's SSP
runner and the FMI 3.0 FMUs; fixed and random steps; a step beyond the longest served; and
commands and plants far outside the paper's envelope. Prints a Markdown table and, with
--write, puts it into README.md between the markers `<!-- masters: begin -->` and
`<!-- masters: end -->`.

    .venv/bin/python tools/masters.py [--stop 40] [--write]

Judged by the yardstick (python-tests/yardstick.py: the link angles against the user's
reference, computed by the master from what the controller was given; the README's bars);
"within" is 1x the bars for the 1 ms headline rows, 2x for the other steps and for the last 10 s
of the excursions.
"""

import argparse
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(REPO / "python-tests"))
sys.path.append(str(HERE))

from closed_loop import Run, metrics, simulate, sine_then_zero  # noqa: E402
from fmusim import DIST, Slave, fmu_path  # noqa: E402
from yardstick import COLUMNS, cells, verdict  # noqa: E402
COSIM = REPO / "target" / "release" / "fmu-cosim"
HEADLINE = {"disturbance.atan_gain": 0.01}


def native(stop, *args):
    r = subprocess.run([str(COSIM), "--dist", str(DIST), "--stop", str(stop), "--metrics",
                        "--parameters", str(REPO / "parameters" / "plant" / "headline.ssv"), *args],
                       capture_output=True, text=True)
    m = json.loads(r.stdout.strip().splitlines()[-1])
    return m, m.get("supervisor_actions", "–")


def fmpy_run(stop, **kw):
    run = simulate(stop=stop, plant_params=dict(HEADLINE, **kw.pop("plant_params", {})), **kw)
    return run, run.supervisor_actions


def ssp_run(stop):
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import ParameterSet, read_ssd

    ssp = DIST / "FlexibleJointLoop.ssp"
    ps = ParameterSet(name="from the SSD")
    for component in read_ssd(str(ssp)).system.elements:
        for binding in component.parameterBindings:
            for values in binding.parameterValues:
                for p in values.parameters:
                    p.name = f"{component.name}.{p.name}"
                    ps.parameters.append(p)
    r = simulate_ssp(str(ssp), stop_time=stop, step_size=0.001, parameter_set=ps)
    # simulate_ssp records each row after the step from `time`; the first row is the start, the
    # plant at rest at its initial angles (0), u = 0.
    data = np.column_stack([r["time"] + 0.001] + [r[f"plant.theta{j}"] for j in (1, 2)]
                           + [r[f"controller.theta_d{j}"] for j in (1, 2)]
                           + [r[f"controller.u{j}"] for j in (1, 2)])
    data = np.vstack([np.zeros(data.shape[1]), data])
    return Run(["time", "theta1", "theta2", "theta_d1", "theta_d2", "u1", "u2"], data)


def fmi3_run(stop):
    """The loop of the FMI 3.0 FMUs (dist/fmi3/), Jacobi order, through fmpy's FMU3Slave."""
    return simulate(stop=stop, plant_params=HEADLINE, order="jacobi", version=3)


def refused_step():
    c = Slave(fmu_path("FlexibleJointController"))
    try:
        c.initialize()
        try:
            c.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.005)
        except Exception:
            pass
        return [m[2] for m in c.messages if m[0] == 3][-1]
    finally:
        c.free()


def row(name, m, actions, factor, command):
    return f"| {name} | {cells(m)} | {actions} | {verdict(m, factor)} ({factor:g}x) | `{command}` |"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stop", type=float, default=40.0)
    ap.add_argument("--write", action="store_true", help="write the table into README.md")
    args = ap.parse_args()
    stop = args.stop
    lines = [f"| master, step, case | {COLUMNS} | supervisor actions | within the bars | command |",
             "|---|---|---|---|---|---|---|---|---|"]
    py = ".venv/bin/python"
    for order in ("gauss-seidel", "jacobi"):
        run, a = fmpy_run(stop, order=order)
        lines.append(row(f"fmpy FMU2Slave, {order}, 1 ms", metrics(run), a, 1,
                         f"{py} tools/closed_loop.py  # order={order} in python-tests/closed_loop.py"))
    for order in ("gauss-seidel", "jacobi"):
        m, a = native(stop, "--order", order)
        lines.append(row(f"fmu-cosim (native), {order}, 1 ms", m, a, 1,
                         f"cargo run --release -p fmu-cosim -- --order {order} --parameters parameters/plant/headline.ssv"))
    from libcosim_loop import simulate as libcosim

    lines.append(row("libcosim (Open Simulation Platform), 1 ms", metrics(libcosim(stop)), "–", 1,
                     f"{py} tools/libcosim_loop.py"))
    lines.append(row("fmpy simulate_ssp of dist/FlexibleJointLoop.ssp, 1 ms", metrics(ssp_run(stop)), "–", 1,
                     f"{py} -m pytest python-tests/test_ssp.py"))
    lines.append(row("FMI 3.0 FMUs, fmpy FMU3Slave, jacobi, 1 ms", metrics(fmi3_run(stop)), "–", 1,
                     f"{py} tools/masters.py"))
    for step in ("0.00025", "0.0005", "0.002", "0.0005:0.002", "0.004"):
        m, a = native(stop, "--step", step, "--order", "jacobi")
        label = "random steps in [0.5, 2] ms" if ":" in step else f"{float(step) * 1e3:g} ms steps"
        lines.append(row(f"fmu-cosim, jacobi, {label}", m, a, 2,
                         f"cargo run --release -p fmu-cosim -- --order jacobi --step {step} --parameters parameters/plant/headline.ssv"))
    lines.append(f"| 5 ms steps | refused: \"{refused_step()}\" | | | | | | | |")
    excursions = [
        ("command 8 sin(2πt/12), −6 sin(2πt/9) rad for 15 s, then 0 (last 10 s)", 30.0, 20.0,
         dict(controller_params={"reference.source": 1}, command=sine_then_zero)),
        ("step command (3, −3) rad (last 10 s)", 20.0, 10.0,
         dict(controller_params={"reference.source": 1}, command=lambda t: (3.0, -3.0))),
        ("payload ×6", stop, None, dict(plant_params={"payload.factor": 6.0})),
        ("at rest at θ = (1, −1) rad, motors aligned", 20.0, None,
         dict(plant_params={"initial.theta1": 1.0, "initial.theta2": -1.0,
                            "initial.theta5": 1.0, "initial.theta6": -1.0})),
    ]
    for name, t_end, since, kw in excursions:
        run, a = fmpy_run(t_end, order="jacobi", **kw)
        lines.append(row(f"fmpy, jacobi, 1 ms: {name}", metrics(run, since=since), a, 2,
                         f"{py} -m pytest python-tests/test_master_independence.py"))
    m, a = native(stop, "--order", "jacobi", "--set", "plant.disturbance.atan_gain=1")
    lines.append(row("fmu-cosim, jacobi, 1 ms: the disturbance as printed (arctan ×1)", m, a, 2,
                     "cargo run --release -p fmu-cosim -- --order jacobi --set plant.disturbance.atan_gain=1"))
    table = "\n".join(lines) + "\n"
    print(table)
    if args.write:
        from blocks import write_block

        write_block(REPO / "README.md", "masters", table)


if __name__ == "__main__":
    main()
