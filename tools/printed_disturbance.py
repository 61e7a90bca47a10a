"""Where the disturbance as printed (the arctan term ×1) puts the tracking error: the Fig. 3 loop
(fmpy, 1 ms, 40 s, the default configuration) judged by the yardstick over each plateau of the
square wave, and when link 1's largest error after 2 s falls. The README's paragraph on the
disturbance as printed quotes these lines.

    .venv/bin/python tools/printed_disturbance.py
"""

import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "python-tests"))

from closed_loop import simulate  # noqa: E402


def main():
    r = simulate(stop=40.0, plant_params={"disturbance.atan_gain": 1.0}).with_reference()
    t = r["time"]
    e = [r[f"theta{j}"] - r[f"theta_ref{j}"] for j in (1, 2)]
    for lo, hi in [(2, 10), (10, 20), (20, 30), (30, 40)]:
        k = (t >= lo) & (t < hi)
        print(f"{lo:>2}-{hi} s, reference of link 1 near {np.median(r['theta_ref1'][k]):+.2f} rad: "
              f"RMS {np.sqrt(np.mean(e[0][k] ** 2)):.4f} / {np.sqrt(np.mean(e[1][k] ** 2)):.4f} rad, "
              f"max {np.abs(e[0][k]).max():.3f} / {np.abs(e[1][k]).max():.3f} rad, "
              f"mean error of link 2 {e[1][k].mean():+.4f} rad")
    late = t >= 2.0
    i = int(np.argmax(np.abs(e[0]) * late))
    big = t[late][np.abs(e[0][late]) > 0.04]
    print(f"link 1's largest error after 2 s: {e[0][i]:+.3f} rad at t = {t[i]:.3f} s; above 0.04 rad "
          f"from {big.min():.2f} to {big.max():.2f} s" if len(big) else "")


if __name__ == "__main__":
    main()
