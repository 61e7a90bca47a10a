"""What the identifier's integrator (docs/paper-notes.md D29) changes: two controller FMUs, one
with `identifier.integrator` = 0 (classical RK4), one with 1 (Heun's step, the default), are
given the same link angles of one plant on the Fig. 3 loop (the plant driven by the first one's
u). Prints the largest difference of their u (0: no u depends on the identifier's open-loop
state xi) and of their outputs zeta, and how often each re-synchronised xi to x^.

    cargo run --release -p fmu-pack
    .venv/bin/python tools/identifier_integrators.py [--stop 40]
"""

import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "python-tests"))

from fmusim import Slave, fmu_path  # noqa: E402


def compare(stop: float, step: float = 1e-3) -> dict:
    """The largest |u_RK4 − u_Heun| (N·m), |zeta_RK4 − zeta_Heun| (rad) and both resync counts."""
    plant = Slave(fmu_path("FlexibleJointPlant"), "plant")
    controllers = [Slave(fmu_path("FlexibleJointController"), f"controller{i}") for i in range(2)]
    try:
        plant.initialize(stop_time=stop)
        for i, c in enumerate(controllers):
            c.initialize(stop_time=stop, **{"identifier.integrator": i})
        du = dz = 0.0
        for _ in range(round(stop / step)):
            y = plant.get("theta1", "theta2")
            for c in controllers:
                c.set(y1=y[0], y2=y[1])
            u = [c.get("u1", "u2") for c in controllers]
            du = max(du, *(abs(a - b) for a, b in zip(*u)))
            plant.set(u1=u[0][0], u2=u[0][1])
            for s in [*controllers, plant]:
                s.step(step)
            zeta = [c.get("zeta1", "zeta2") for c in controllers]
            dz = max(dz, *(abs(a - b) for a, b in zip(*zeta)))
        resyncs = [c.fmu.getInteger([c.vr["identifier_resyncs"]])[0] for c in controllers]
        return {"du": du, "dzeta": dz, "resyncs": resyncs}
    finally:
        for s in [*controllers, plant]:
            s.free()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stop", type=float, default=40.0)
    args = ap.parse_args()
    r = compare(args.stop)
    print(f"Fig. 3 loop, {args.stop:g} s at 1 ms: max |u(RK4) - u(Heun)| = {r['du']:.3g} N·m, "
          f"max |zeta(RK4) - zeta(Heun)| = {r['dzeta']:.2g} rad, "
          f"xi re-synchronised {r['resyncs'][0]} / {r['resyncs'][1]} times")


if __name__ == "__main__":
    main()
