"""The fmpy-driven closed loop against its floor: the same master loop (get 2 outputs, set 2
inputs, get 2 outputs, set 2 inputs, two doSteps per communication step) around the project's
FMUs and around two PassThrough FMUs built from the same FMI layer (dist/bench/). Prints the
time per communication step and the ratio (issue 5 target: within 1.25x of the floor).

    .venv/bin/python tools/bench_fmpy.py [--stop 10] [--repeat 15]
"""

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python-tests"))

from fmusim import DIST, Slave, fmu_path  # noqa: E402


def loop(a, b, a_out, b_in, b_out, a_in, n, h):
    """The master loop; returns seconds per communication step."""
    fa, fb = a.fmu, b.fmu
    ra_out = [a.vr[v] for v in a_out]
    rb_in = [b.vr[v] for v in b_in]
    rb_out = [b.vr[v] for v in b_out]
    ra_in = [a.vr[v] for v in a_in]
    t = 0.0
    start = time.perf_counter()
    for k in range(n):
        y = fa.getReal(ra_out)
        fb.setReal(rb_in, y)
        u = fb.getReal(rb_out)
        fa.setReal(ra_in, u)
        fb.doStep(t, h)
        fa.doStep(t, h)
        t = (k + 1) * h
    return (time.perf_counter() - start) / n


def run(kind, stop, h):
    if kind == "project":
        a = Slave(fmu_path("FlexibleJointPlant"), instance_name="plant")
        b = Slave(fmu_path("FlexibleJointController"), instance_name="controller")
        a.initialize(**{"disturbance.atan_gain": 0.01})
        b.initialize()
        ports = (["theta1", "theta2"], ["y1", "y2"], ["u1", "u2"], ["u1", "u2"])
    else:
        a = Slave(DIST / "bench" / "PassThrough.fmu", instance_name="a")
        b = Slave(DIST / "bench" / "PassThrough.fmu", instance_name="b")
        a.initialize()
        b.initialize()
        ports = (["out1", "out2"], ["in1", "in2"], ["out1", "out2"], ["in1", "in2"])
    try:
        return loop(a, b, *ports, int(round(stop / h)), h)
    finally:
        a.free()
        b.free()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stop", type=float, default=10.0)
    ap.add_argument("--repeat", type=int, default=15)
    args = ap.parse_args()
    # Floor and project runs alternate, so that a slow spell of the machine hits both.
    times = {"floor": [], "project": []}
    for _ in range(args.repeat):
        for kind in times:
            times[kind].append(run(kind, args.stop, 0.001))
    stats = {}
    for kind, ts in times.items():
        stats[kind] = (min(ts), statistics.median(ts))
        print(f"{kind:8s}: best {stats[kind][0] * 1e6:6.2f} us, median {stats[kind][1] * 1e6:6.2f} us "
              f"per communication step ({args.repeat} alternating runs of {args.stop} s at 1 ms)")
    print(f"ratio project / floor: {stats['project'][0] / stats['floor'][0]:.3f} (best), "
          f"{stats['project'][1] / stats['floor'][1]:.3f} (median)")


if __name__ == "__main__":
    main()
