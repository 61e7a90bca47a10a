"""How well the identifier's f^2 (outputs f21_hat, f22_hat) follows the plant's f2 (outputs f21,
f22) on the Fig. 3 headline loop (fmpy, 1 ms, 40 s, the default configuration): ranges, the
correlation and the RMS of the difference beside the RMS of f2. The README's and
docs/paper-notes.md's paragraphs on Fig. 3 (e)-(f) quote these lines.

    .venv/bin/python tools/f2_estimate.py
"""

import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "python-tests"))

from closed_loop import simulate  # noqa: E402


def main():
    r = simulate(stop=40.0, plant_params={"disturbance.atan_gain": 0.01})
    for j in (1, 2):
        f, fh = r[f"f2{j}"], r[f"f2{j}_hat"]
        print(f"f2{j}: plant {f.min():+.2f} .. {f.max():+.2f}, identifier {fh.min():+.2f} .. {fh.max():+.2f} "
              f"rad/s2; correlation {np.corrcoef(f, fh)[0, 1]:.2f}; RMS of the difference "
              f"{np.sqrt(np.mean((f - fh) ** 2)):.2f} beside an RMS of f2 of {np.sqrt(np.mean(f ** 2)):.2f} rad/s2")


if __name__ == "__main__":
    main()
