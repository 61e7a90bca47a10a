"""The closed loop's sensitivity to last-bit changes comes from the plant's backlash (the loop
hunts across its gap, docs/performance.md, "Last bits"): with the backlash a perturbation of
1e-12 rad in the initial angle grows by about six orders of magnitude in 8 s (to some 1e-6 rad;
5e-5 rad with the earlier default, `edge.read` = false), without it it stays at rounding size. The tool tools/rounding_spread.py measures the spread of the figures of merit."""

import sys

import numpy as np

from fmusim import REPO

sys.path.insert(0, str(REPO / "tools"))
import rounding_spread  # noqa: E402


def largest_difference(extra, stop=8.0):
    base = rounding_spread.run(extra, stop)
    nudged = rounding_spread.run(extra + ["plant.initial.theta1=1e-12"], stop)
    return float(np.abs(base[:, 1:3] - nudged[:, 1:3]).max())


def test_a_last_bit_change_grows_through_the_backlash_and_not_without_it():
    assert rounding_spread.COSIM.is_file(), "built by tools/test.sh (cargo build --release -p fmu-cosim)"
    with_backlash = largest_difference([])
    without = largest_difference(rounding_spread.BACKLASH_OFF)
    print(f"1e-12 rad at t = 0 -> {with_backlash:.1e} rad with the backlash, {without:.1e} without")
    assert with_backlash > 1e-7 and with_backlash > 1e3 * without
    assert without < 1e-8
