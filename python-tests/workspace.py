"""The cases of the whole workspace, through the FMUs: commands far outside the Section IV
envelope (which holds the arm within ±1.25 rad), each judged over its last 10 s, from 2 s after
the command's last jump, by the yardstick (the link angles against the user's reference through
the controller's prefilter; the README's bars). The same four cases as the Rust loop's
`crates/closed-loop/src/study.rs` (`workspace`), which the tuning and the ablation use.

Each case runs the headline plant (the arctan term ×0.01, deadzone, backlash, noise, payload
windows) with the controller's default configuration; only the reference changes."""

import math

from closed_loop import simulate, metrics, sine_then_zero

HEADLINE = {"disturbance.atan_gain": 0.01}


def two_turns(t):
    """θ1 up a ramp of two turns (4π rad) in 10 s and back in 10 s, θ2 held at 0."""
    top = 4.0 * math.pi
    if t < 10.0:
        return (top * t / 10.0, 0.0)
    if t < 20.0:
        return (top * (20.0 - t) / 10.0, 0.0)
    return (0.0, 0.0)


# name: (controller parameters, command or None, stop, judged from)
CASES = {
    "step command (3, −3) rad": (
        {"reference.source": 1}, lambda t: (3.0, -3.0), 12.0, 2.0),
    "square wave of amplitude 24 (±3 rad)": (
        {"reference.amplitude": 24.0}, None, 40.0, 32.0),
    "θ1 up two turns and back": (
        {"reference.source": 1}, two_turns, 32.0, 22.0),
    "8 sin / −6 sin for 15 s, then 0": (
        {"reference.source": 1}, sine_then_zero, 27.0, 17.0),
}


def run_case(name, step=0.001, order="jacobi", version=2, changes=None):
    """The run and its figures (yardstick.judge from the case's judging time on); `changes`: more
    start values of the controller."""
    params, command, stop, since = CASES[name]
    run = simulate(stop=stop, step=step, plant_params=dict(HEADLINE), controller_params={**params, **(changes or {})},
                   command=command, order=order, version=version)
    return run, metrics(run, since=since)
