"""The master's yardstick of the closed loop: the reference the user asked for and the figures of
merit against it, computed from what the controller was given, never read from the controller.

The user's reference: the Section IV square wave (amplitude A, period P) through 1/(s + p)^3, or
an external command through p^3/(s + p)^3, the command held over each communication step as the
master held it; it starts at rest at y(0) when `reference.init_from_y` is set. The controller's
`reference.*` parameters are its start values (its model description) with what the master set
on top; `reference.limit` is not part of what the user asked for.

Every figure is e = theta - theta_ref of the plant's link angles. A run is within the bars when it
did not diverge (stopped early, or a link more than one turn from the reference), the
controller's own theta_d never strayed more than STRAY_TOLERANCE from the user's reference (a
tracking restart or a clamped command moves it), and every figure of both joints is at or below
its bar. The same definitions, in Rust, are crates/yardstick (fmu-cosim --metrics); a test
checks that both give the same figures for the same run."""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

# The bars of the README: RMS <= 0.005 rad, max abs(e) <= 0.02 rad after 2 s, no sample at
# +-u_max, mean abs(du) <= 0.02 N.m per millisecond. "Twice the bars" doubles all but the
# saturation bar (none).
BARS = {"rms": 0.005, "max_after_settle": 0.02, "saturated": 0.0, "du_per_ms": 0.02}
SETTLE = 2.0  # s: the max error counts from here on
DIVERGED = 2 * math.pi  # rad: a link more than one turn from the reference
# rad: the controller's theta_d further than this from the user's reference at any point but the
# first (its value before its first sample has read y(0)) means it moved the reference.
STRAY_TOLERANCE = 1e-3

REFERENCE_PARAMETERS = ("reference.source", "reference.amplitude", "reference.period",
                        "reference.pole", "reference.init_from_y")


@lru_cache(maxsize=None)
def start_values(fmu):
    """The start values of an FMU's parameters by name, typed, from its model description."""
    from fmpy import read_model_description

    out = {}
    for v in read_model_description(str(fmu)).modelVariables:
        if v.start is None:
            continue
        if v.type == "Boolean":
            out[v.name] = v.start in (True, "true", "1", 1)
        elif v.type in ("Integer", "Int32", "Enumeration"):
            out[v.name] = int(v.start)
        else:
            try:
                out[v.name] = float(v.start)
            except (TypeError, ValueError):
                pass
    return out


def reference_spec(controller_fmu, given=None):
    """What the controller was given about its reference: the start values of its `reference.*`
    parameters with `given` (what the master set) on top."""
    values = dict(start_values(controller_fmu))
    values.update(given or {})
    spec = {name: values[name] for name in REFERENCE_PARAMETERS}
    spec["u_max"] = float(values.get("u_max", 15.0))
    if int(spec["reference.source"]) not in (0, 1):
        raise ValueError(f"reference.source = {spec['reference.source']}: 0 or 1")
    if not spec["reference.pole"] > 0:
        raise ValueError(f"reference.pole = {spec['reference.pole']}: not positive")
    return spec


def _step(x):
    """The unit step response of the triple pole, 1 - e^-x (1 + x + x^2/2), x = p t >= 0."""
    return -np.expm1(-x) - np.exp(-x) * (x + 0.5 * x * x)


def user_reference(time, y0, spec, command=None):
    """theta_ref at the communication points `time` (from time[0]), shape (n, 2). `y0`: the link
    angles at time[0]; `command` (n, 2): the external command the master set at each point, held
    until the next."""
    t = np.asarray(time, float) - float(time[0])
    p = float(spec["reference.pole"])
    rest = np.asarray(y0, float) if bool(spec["reference.init_from_y"]) else np.zeros(2)
    out = np.empty((len(t), 2))
    if int(spec["reference.source"]) == 0:
        # Sum of the square wave's steps: +A/p^3 at 0, then -+2A/p^3 at every half period, on
        # top of the free response from rest at y(0).
        level = float(spec["reference.amplitude"]) / p ** 3
        half = 0.5 * float(spec["reference.period"])
        x = p * t
        free = np.exp(-x) * (1.0 + x + 0.5 * x * x)
        forced = level * _step(x)
        for k in range(1, int(t[-1] / half) + 1):
            after = t >= k * half
            forced[after] += (-2.0 if k % 2 else 2.0) * level * _step(p * (t[after] - k * half))
        for j in range(2):
            out[:, j] = rest[j] * free + forced
        return out
    if command is None:
        raise ValueError("an external reference needs the command the master set")
    command = np.asarray(command, float)
    # The filter as level minus three decaying modes w_m = sum_k d_k e^-x_k x_k^m / m!, advanced
    # exactly from point to point; a change of the command adds to w_0.
    level = rest.copy()
    w = np.zeros((3, 2))
    for k in range(len(t)):
        if k > 0:
            x = p * (t[k] - t[k - 1])
            e = math.exp(-x)
            w = e * np.array([w[0], w[1] + x * w[0], w[2] + x * w[1] + 0.5 * x * x * w[0]])
        out[k] = level - w.sum(axis=0)
        w[0] += command[k] - level
        level = command[k].copy()
    return out


def judge(time, theta, u, theta_d, theta_ref, u_max=15.0, status="finished", since=None):
    """The figures of merit of one run against the user's reference, as a dict with the keys of
    `fmu-cosim --metrics`: status, end_time, diverged, reference_moved, within_bars,
    within_2x_bars, and per joint j: rms, max_after_settle (after SETTLE), saturated (share of
    points with abs(u) >= u_max), mean_du (per point), du_per_ms (per millisecond of simulated
    time), reference_stray (max abs(theta_d - theta_ref), all points but the first); worst_error
    over the whole run. `since`: the figures over the points from that time on (divergence and
    the stray: over the whole run)."""
    t = np.asarray(time, float)
    e = np.asarray(theta, float) - np.asarray(theta_ref, float)
    stray = np.max(np.abs(np.asarray(theta_d, float)[1:] - np.asarray(theta_ref, float)[1:]), axis=0) \
        if len(t) > 1 else np.zeros(2)
    worst = float(np.max(np.abs(e))) if e.size else 0.0
    keep = t >= since if since is not None else np.ones(len(t), bool)
    out = {"status": status, "end_time": float(t[keep][-1]) if keep.any() else math.nan}
    out["diverged"] = status != "finished" or not worst <= DIVERGED
    out["reference_moved"] = bool(np.any(~(stray <= STRAY_TOLERANCE)))
    u = np.asarray(u, float)
    tk = t[keep]
    for j in (1, 2):
        ej, uj = e[keep, j - 1], u[keep, j - 1]
        out[f"rms{j}"] = float(np.sqrt(np.mean(ej ** 2))) if ej.size else math.nan
        late = ej[tk >= SETTLE]
        out[f"max_after_settle{j}"] = float(np.max(np.abs(late))) if late.size else math.nan
        out[f"saturated{j}"] = float(np.mean(np.abs(uj) >= u_max)) if uj.size else math.nan
        du = np.abs(np.diff(uj))
        out[f"mean_du{j}"] = float(np.mean(du)) if du.size else 0.0
        span = float(tk[-1] - tk[0]) if tk.size > 1 else 0.0
        out[f"du_per_ms{j}"] = float(np.sum(du)) / (span / 1e-3) if span > 0 else 0.0
        out[f"reference_stray{j}"] = float(stray[j - 1])
    out["worst_error"] = worst
    out["within_bars"] = within(out, 1.0)
    out["within_2x_bars"] = within(out, 2.0)
    return out


def within(m, factor=1.0):
    """Within `factor` times the bars: not diverged, the reference not moved, every figure of both
    joints at or below its bar (the saturation bar stays at none)."""
    def le(key, bar):
        return all(m[f"{key}{j}"] <= bar for j in (1, 2))  # False for NaN

    return (not m["diverged"] and not m["reference_moved"]
            and le("rms", factor * BARS["rms"])
            and le("max_after_settle", factor * BARS["max_after_settle"])
            and le("saturated", BARS["saturated"])
            and le("du_per_ms", factor * BARS["du_per_ms"]))


def bars_text(factor=1.0):
    """The bars as the README writes them."""
    b = {k: v * (factor if k != "saturated" else 1.0) for k, v in BARS.items()}
    return (f"RMS ≤ {b['rms']:g} rad, max ≤ {b['max_after_settle']:g} rad after {SETTLE:g} s, "
            f"no sample at ±u_max, mean abs(du) ≤ {b['du_per_ms']:g} N·m per ms")


# The columns of the tables that report runs (README, docs), with `cells` and `verdict`.
COLUMNS = ("RMS (rad) j1 / j2 | max after 2 s (rad) | at ±u_max | abs(du) per ms (N·m) "
           "| θd − θref of the controller (rad)")


def cells(m):
    """The cells of COLUMNS for the figures `m` of judge."""
    if m["diverged"] and m["status"] != "finished":
        return f"**stopped**: {m['status']} | | | | "
    pair = lambda k, f: " / ".join(format(m[f"{k}{j}"], f) for j in (1, 2))  # noqa: E731
    head = "**diverges** (error > 2π rad): " if m["diverged"] else ""
    return (f"{head}{pair('rms', '.4f')} | {pair('max_after_settle', '.4f')} | {pair('saturated', '.1%')} | "
            f"{pair('du_per_ms', '.4f')} | {pair('reference_stray', '.1e')}")


def verdict(m, factor=1.0):
    """'yes', or '**no**' with what put the run outside `factor` times the bars."""
    if within(m, factor):
        return "yes"
    if m["diverged"]:
        return "**no**: diverged" if m["status"] == "finished" else "**no**: stopped"
    why = ["θd moved"] if m["reference_moved"] else []
    names = {"rms": "RMS", "max_after_settle": "max", "saturated": "±u_max", "du_per_ms": "du"}
    for key, bar in BARS.items():
        limit = bar if key == "saturated" else factor * bar
        if any(not m[f"{key}{j}"] <= limit for j in (1, 2)):
            why.append(names[key])
    return "**no**: " + ", ".join(why)
