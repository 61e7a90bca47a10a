"""The Fig. 3 closed loop (headline reading, arctan x0.01) under libcosim, the Open Simulation
Platform engine: both FMUs connected, 1 ms steps. libcosim is a Jacobi master (it moves the
outputs of all FMUs between steps), so the controller gets y of the previous communication point
and its u reaches the plant one sample later than under the Gauss-Seidel fmpy master. Prints the
same figures of merit as tools/compare.py.

    .venv/bin/python tools/libcosim_loop.py [--stop 40]
"""

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python-tests"))

from closed_loop import Run, metrics  # noqa: E402
from fmusim import fmu_path  # noqa: E402


def simulate(stop):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    ex = CosimExecution.from_step_size(step_size=int(1e6))  # 1 ms in ns
    plant = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(fmu_path("FlexibleJointPlant")),
                                                           instance_name="plant"))
    ctrl = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(fmu_path("FlexibleJointController")),
                                                          instance_name="controller"))
    pv = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=plant)}
    cv = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=ctrl)}
    ex.real_initial_value(slave_index=plant, variable_reference=pv["disturbance.atan_gain"], value=0.01)
    for j in (1, 2):
        ex.connect_real_variables(plant, pv[f"theta{j}"], ctrl, cv[f"y{j}"])
        ex.connect_real_variables(ctrl, cv[f"u{j}"], plant, pv[f"u{j}"])
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    # The start: the plant at rest at its initial angles (0), u = 0, the controller's theta_d 0.
    rows = [[0.0] * 7]
    for k in range(int(round(stop / 0.001))):
        if not ex.step(step_count=1):
            return Run(["time", "theta1", "theta2", "theta_d1", "theta_d2", "u1", "u2"], np.array(rows),
                       status=f"stopped at t = {k * 0.001:.3f}")
        th = obs.last_real_values(slave_index=plant, variable_references=[pv["theta1"], pv["theta2"]])
        c = obs.last_real_values(slave_index=ctrl, variable_references=[cv["theta_d1"], cv["theta_d2"],
                                                                        cv["u1"], cv["u2"]])
        rows.append([(k + 1) * 0.001, *th, *c])
    return Run(["time", "theta1", "theta2", "theta_d1", "theta_d2", "u1", "u2"], np.array(rows))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stop", type=float, default=40.0)
    args = ap.parse_args()
    m = metrics(simulate(args.stop))
    print(f"libcosim, {args.stop:g} s, arctan x0.01: {m['status']}; "
          f"RMS {m['rms1']:.4f} / {m['rms2']:.4f} rad, max after 2 s {m['max_after_settle1']:.3f} / "
          f"{m['max_after_settle2']:.3f} rad, at +-u_max {100 * m['saturated1']:.1f} % / "
          f"{100 * m['saturated2']:.1f} %, mean abs(du) {m['mean_du1']:.3f} / {m['mean_du2']:.3f} N.m")


if __name__ == "__main__":
    main()
