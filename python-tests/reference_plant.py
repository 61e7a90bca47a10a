"""An independent implementation of the plant, eq. (1) of the paper with the Section IV numbers,
integrated by scipy (DOP853, tight tolerances). Written from the paper, not from the Rust code;
it shares with the FMU only the conventions the FMU documents (docs/paper-notes.md): the input is
held over each communication step, the backlash is the play operator applied when the input
changes, the white noise is drawn once per 1 ms from the counter-based generator below, and the
payload factor is taken at the start of each step.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp

MASK = (1 << 64) - 1

PAPER = dict(
    M11_const=0.201, M11_cos=0.06, M12_const=0.0266, M12_cos=0.03, M22=0.0266, V_coeff=0.03,
    K1=(0.4, 0.4), K2=(0.075, 0.075), J=(0.017, 0.014), B1=(0.016, 0.016), B2=(0.003, 0.003),
    F1=(0.02, 0.02), F2=(0.056, 0.056),
    deadzone=(-0.1, 0.1, 1.0, 1.0), backlash=(-0.1, 0.1, 1.0),
    sin_gain=0.01, atan_gain=1.0, noise_std=0.001, noise_period=0.001, seed=1,
    payload=(3.0, 5.0, 4.0, 10.0, 4),
)


def splitmix64(z: int) -> int:
    z = (z + 0x9E3779B97F4A7C15) & MASK
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
    return z ^ (z >> 31)


def noise_sample(seed: int, k: int) -> list[float]:
    """Four standard normals for sample k: SplitMix64 of (seed, counter), then Box-Muller."""
    key = splitmix64(seed & MASK)
    out = []
    for pair in range(2):
        base = (4 * k + 2 * pair) & MASK
        u = [(((splitmix64(key ^ splitmix64(base + j)) >> 11) + 1.0) / 9007199254740992.0) for j in (0, 1)]
        r = math.sqrt(-2.0 * math.log(u[0]))
        a = 2.0 * math.pi * u[1]
        out += [r * math.cos(a), r * math.sin(a)]
    return out


def deadzone(u, d_minus, d_plus, m_minus, m_plus):
    if u <= d_minus:
        return m_minus * (u - d_minus)
    if u >= d_plus:
        return m_plus * (u - d_plus)
    return 0.0


def payload_scale(t, factor, first_on, duration, period, count):
    for j in range(count):
        start = first_on + j * period
        if start - 1e-9 <= t < start + duration - 1e-9:
            return factor
    return 1.0


def rhs(x, p, scale, T, d2, d3, disturbance):
    th1, th2, w1, w2, th5, th6, w5, w6 = x
    c, s = math.cos(th2), math.sin(th2)
    m11 = scale * (p["M11_const"] + p["M11_cos"] * c)
    m12 = scale * (p["M12_const"] + p["M12_cos"] * c)
    m22 = scale * p["M22"]
    v = scale * p["V_coeff"] * s
    coriolis = (-v * (2 * w1 + w2) * w2, v * w1 * w1)
    if disturbance:
        d14 = (p["sin_gain"] * math.sin(th1 * w1), p["atan_gain"] * math.atan(th1 * w2))
    else:
        d14 = (0.0, 0.0)
    K1, K2, J, B1, B2, F1, F2 = (p[k] for k in ("K1", "K2", "J", "B1", "B2", "F1", "F2"))
    x1, x2, x3, x4 = (th1, th2), (w1, w2), (th5, th6), (w5, w6)
    force = [
        -(coriolis[i] + F1[i] * x2[i] + B1[i] * (x2[i] - x4[i]) + K1[i] * x1[i]) + K1[i] * (x3[i] + d2[i])
        for i in range(2)
    ]
    det = m11 * m22 - m12 * m12
    a1 = (m22 * force[0] - m12 * force[1]) / det
    a2 = (m11 * force[1] - m12 * force[0]) / det
    motor = [
        (-F2[i] * x4[i] + B2[i] * (x2[i] - x4[i]) + K2[i] * (x1[i] - x3[i]) + T[i] + d14[i]) / J[i]
        for i in range(2)
    ]
    return [w1 + d14[0], w2 + d14[1], a1, a2, w5 + d3[0], w6 + d3[1], motor[0], motor[1]]


def simulate(inputs, h, p=PAPER, deadzone_on=True, backlash_on=True, disturbance=True,
             payload_on=True, x0=None, rtol=1e-11, atol=1e-12):
    """Integrates eq. (1) over len(inputs) steps of length h with input inputs[k] held over step k.

    Returns (times, states) with the state after each step (states[0] = x0)."""
    x = np.zeros(8) if x0 is None else np.array(x0, dtype=float)
    T = [0.0, 0.0]
    times, states = [0.0], [x.copy()]
    for k, u in enumerate(inputs):
        t0 = k * h
        tau = [deadzone(ui, *p["deadzone"]) if deadzone_on else ui for ui in u]
        if backlash_on:
            d_minus, d_plus, m = p["backlash"]
            T = [min(max(T[i], m * (tau[i] - d_plus)), m * (tau[i] - d_minus)) for i in range(2)]
        else:
            T = tau
        scale = payload_scale(t0, *p["payload"]) if payload_on else 1.0
        if disturbance and p["noise_std"] > 0:
            n = noise_sample(p["seed"], int(math.floor(t0 / p["noise_period"] + 1e-6)))
            d2 = [p["noise_std"] * n[0], p["noise_std"] * n[1]]
            d3 = [p["noise_std"] * n[2], p["noise_std"] * n[3]]
        else:
            d2 = d3 = [0.0, 0.0]
        sol = solve_ivp(lambda _t, y: rhs(y, p, scale, T, d2, d3, disturbance), (t0, t0 + h), x,
                        method="DOP853", rtol=rtol, atol=atol)
        x = sol.y[:, -1]
        times.append(t0 + h)
        states.append(x.copy())
    return np.array(times), np.array(states)


def simulate_continuous(knots, values, stop, p=PAPER, disturbance=True, payload_on=True,
                        rtol=1e-11, atol=1e-12):
    """Integrates eq. (1) under a continuous input: u(t) linear between the `knots` (times) with
    the `values` (pairs) there, the deadzone and the backlash applied to u(t) at every instant.
    Between two knots u is monotone, so the backlash output is exactly the play operator of the
    memory at the interval's start, T(t) = clamp(T_a, m(tau(t) - d+), m(tau(t) - d-)); every
    point where T or tau has a kink (u crossing a corner of the deadzone, tau meeting an edge of
    the gap) is found by bisection and the integration is split there, as at every knot, noise
    sample instant (1 ms) and payload edge. Returns the states at the millisecond points 0,
    0.001, ... up to `stop`."""
    d_minus, d_plus, m = p["backlash"]
    dz = p["deadzone"]
    knots = np.asarray(knots, float)
    values = np.asarray(values, float)

    def u_at(t):
        return [float(np.interp(t, knots, values[:, i])) for i in range(2)]

    def tau_at(t):
        return [deadzone(ui, *dz) for ui in u_at(t)]

    period = p["noise_period"]
    grid = [k * period for k in range(int(round(stop / period)) + 1)]
    edges = sorted(set(grid) | {float(t) for t in knots if 0 < t < stop}
                   | {e for j in range(p["payload"][4]) for e in (p["payload"][1] + j * p["payload"][3],
                                                                  p["payload"][1] + j * p["payload"][3] + p["payload"][2])
                      if 0 < e < stop})
    x = np.zeros(8)
    # T(0) = 0 taken through tau(0): the memory the play operator starts from.
    T = [min(max(0.0, m * (tau - d_plus)), m * (tau - d_minus)) for tau in tau_at(0.0)]
    out = {0.0: x.copy()}
    for a, b in zip(edges[:-1], edges[1:]):
        scale = payload_scale(a, *p["payload"]) if payload_on else 1.0
        if disturbance and p["noise_std"] > 0:
            n = noise_sample(p["seed"], int(math.floor(a / period + 1e-6)))
            d2 = [p["noise_std"] * n[0], p["noise_std"] * n[1]]
            d3 = [p["noise_std"] * n[2], p["noise_std"] * n[3]]
        else:
            d2 = d3 = [0.0, 0.0]
        memory = list(T)

        def torque(t):
            tau = tau_at(t)
            return [min(max(memory[i], m * (tau[i] - d_plus)), m * (tau[i] - d_minus)) for i in range(2)]

        # The kinks inside (a, b): sign changes of u - d+-, and of the clamp's two sides.
        def switches(t):
            uu, tau = u_at(t), tau_at(t)
            return [uu[i] - c for i in range(2) for c in (dz[0], dz[1])] + \
                   [memory[i] - m * (tau[i] - d_plus) for i in range(2)] + \
                   [m * (tau[i] - d_minus) - memory[i] for i in range(2)]
        cuts = [a]
        sa, sb = switches(a), switches(b)
        for k in range(len(sa)):
            if (sa[k] > 0) != (sb[k] > 0):
                lo, hi = a, b
                for _ in range(60):
                    mid = 0.5 * (lo + hi)
                    if (switches(mid)[k] > 0) == (sa[k] > 0):
                        lo = mid
                    else:
                        hi = mid
                cuts.append(0.5 * (lo + hi))
        cuts = sorted(cuts) + [b]
        for t0, t1 in zip(cuts[:-1], cuts[1:]):
            if t1 - t0 <= 0:
                continue
            sol = solve_ivp(lambda t, y: rhs(y, p, scale, torque(t), d2, d3, disturbance), (t0, t1), x,
                            method="DOP853", rtol=rtol, atol=atol)
            x = sol.y[:, -1]
        T = torque(b)
        if any(abs(b - g) < 1e-12 for g in grid[-1:] + [round(b / period) * period]):
            out[round(b / period) * period] = x.copy()
    return np.array([out[k] for k in sorted(out)])
