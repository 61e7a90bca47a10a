"""What any controller could do through a payload edge of a run of the robustness study: a lower
bound on the largest tracking error, and a certificate of what a controller can reach.

For each payload edge of a run (after 2 s) where the default controller's error exceeds 0.04 rad
(twice the max bar), the plant of the run (its constants, noise, payload, disturbances) is
linearised along the default controller's own run over [edge - pre, edge + post] on a 1 ms grid
(crates/closed-loop/src/bound.rs, written by the example edge_windows), in two scenarios: the run,
and the same run with the payload kept at its value before the edge. A linear programme (scipy's
HiGHS) minimises the largest error |theta - theta_ref| of both links over the window against the
user's reference, linearised again about its optimum replayed in eq. (1) and solved once more:

- the lower bound: any torque |T| <= u_max, any start state, the torques shared by the two
  scenarios up to the edge (a controller that cannot see the future measures the same in both);
- the certificate: from the controller's own state, |u| <= u_max - 0.1, a bounded variation of
  T, the scenarios told apart DELAY_MS after the edge (`certificate_options`), its torques
  turned into commands through the plant's deadzone (2) and backlash (3) and replayed with them.

The deadzone and the backlash are left out of the programme (they only take torque away); the
error is judged on the grid; every optimum is replayed in eq. (1) itself.

    .venv/bin/python tools/torque_bound.py [--csv docs/figures/robustness.csv] [--runs 3,17]
                                           [--failing] [--pre 0.2] [--post 0.4] [--write]

--failing takes the runs of the CSV outside twice the bars; --write writes the table into
docs/paper-notes.md (block `torque-bound`) and the CSV of every window to
docs/figures/torque-bound.csv.
"""

import argparse
import csv
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import scipy.sparse as sp
from scipy.optimize import linprog

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(HERE))
from blocks import write_block  # noqa: E402
from cost import machine  # noqa: E402

TWICE_MAX = 0.04  # twice the max bar (rad)


class Reader:
    """Consecutive row-major blocks of a flat array."""

    def __init__(self, data):
        self.data, self.at = data, 0

    def take(self, rows, cols):
        block = self.data[self.at:self.at + rows * cols].reshape(rows, cols)
        self.at += rows * cols
        return block


def read_window(stem):
    meta = json.loads(Path(f"{stem}.json").read_text())
    n = meta["steps"]
    data = Reader(np.fromfile(f"{stem}.f64", dtype="<f8"))
    scenarios = []
    for _ in range(2):
        s = {"reference": data.take(n + 1, 2), "state": data.take(n + 1, 8),
             "torque": data.take(n, 2), "a": data.take(n, 64).reshape(n, 8, 8),
             "b": data.take(n, 16).reshape(n, 8, 2)}
        scenarios.append(s)
    assert data.at == data.data.size, f"{stem}: {data.data.size - data.at} values left over"
    return meta, scenarios


def solve(meta, scenarios, delay=0, free_start=True, limit=None, variation=None):
    """The least largest error over the window (rad) and, per scenario, the optimal start
    deviation and torque deviations about the scenario's nominal. With two scenarios the torques
    are the same up to `delay` grid steps after the edge (the time a controller takes to tell
    them apart) and the start states are the same. `free_start` False starts from the nominal's
    state; `limit` bounds |T| (u_max by default); `variation` bounds each joint's sum of
    |T_(k+1) - T_k| over the window (N·m)."""
    n = meta["steps"]
    limit = meta["u_max"] if limit is None else limit
    shared = min(meta["shared"] + delay, n)
    nz, nv, nw = 8 * (n + 1), 2 * n, (2 * (n - 1) if variation is not None else 0)
    width = nz + nv + nw
    count = 1 + width * len(scenarios)  # e, then per scenario z (row-major), v, w
    eq, ub = ([], [], [], []), ([], [], [], [])

    def put(rows, row, cols, vals, rhs):
        for c, v in zip(cols, vals):
            rows[0].append(row), rows[1].append(c), rows[2].append(v)
        rows[3].append(rhs)

    bounds = [(0, None)]
    for s_index, s in enumerate(scenarios):
        base = 1 + s_index * width
        z = lambda k, i: base + 8 * k + i  # noqa: E731
        v = lambda k, j: base + nz + 2 * k + j  # noqa: E731
        w = lambda k, j: base + nz + nv + 2 * k + j  # noqa: E731
        start = [(None, None)] * 8 if free_start else [(0.0, 0.0)] * 8
        bounds += start + [(None, None)] * (nz - 8)
        bounds += [(-limit - s["torque"][k, j], limit - s["torque"][k, j])
                   for k in range(n) for j in range(2)]
        bounds += [(0, None)] * nw
        for k in range(n):  # z_(k+1) - A_k z_k - B_k v_k = 0
            a, b = s["a"][k], s["b"][k]
            for i in range(8):
                cols = [z(k + 1, i)] + [z(k, j) for j in range(8)] + [v(k, j) for j in range(2)]
                vals = [1.0] + list(-a[i]) + list(-b[i])
                put(eq, len(eq[3]), cols, vals, 0.0)
        gap = s["reference"] - s["state"][:, :2]
        for k in range(n + 1):  # |x̄ + z - r| <= e on both links at every grid point
            for i in range(2):
                for sign in (1.0, -1.0):
                    put(ub, len(ub[3]), [z(k, i), 0], [sign, -1.0], sign * gap[k, i])
        if variation is not None:  # w_k >= |T_(k+1) - T_k|, sum w <= variation
            for k in range(n - 1):
                for j in range(2):
                    step = s["torque"][k + 1, j] - s["torque"][k, j]
                    for sign in (1.0, -1.0):
                        put(ub, len(ub[3]), [v(k + 1, j), v(k, j), w(k, j)],
                            [sign, -sign, -1.0], -sign * step)
            for j in range(2):
                put(ub, len(ub[3]), [w(k, j) for k in range(n - 1)], [1.0] * (n - 1), variation)
        if s_index > 0:  # the same start and the same torques up to the edge as scenario A
            for i in range(8):
                put(eq, len(eq[3]), [z(0, i), 1 + i], [1.0, -1.0],
                    scenarios[0]["state"][0, i] - s["state"][0, i])
            for k in range(shared):
                for j in range(2):
                    put(eq, len(eq[3]), [v(k, j), 1 + nz + 2 * k + j], [1.0, -1.0],
                        scenarios[0]["torque"][k, j] - s["torque"][k, j])
    a_eq = sp.csr_matrix((eq[2], (eq[0], eq[1])), shape=(len(eq[3]), count))
    a_ub = sp.csr_matrix((ub[2], (ub[0], ub[1])), shape=(len(ub[3]), count))
    cost = np.zeros(count)
    cost[0] = 1.0
    # HiGHS's choice first; its interior-point and dual simplex solvers where it gives up.
    for method in ("highs", "highs-ipm", "highs-ds"):
        res = linprog(cost, A_ub=a_ub, b_ub=ub[3], A_eq=a_eq, b_eq=eq[3], bounds=bounds,
                      method=method)
        if res.status == 0:
            break
    else:
        raise RuntimeError(f"run {meta['run']}, edge {meta['edge']:.3f}: {res.message}")
    x = res.x
    out = []
    for s_index in range(len(scenarios)):
        base = 1 + s_index * width
        out.append((x[base:base + 8], x[base + nz:base + nz + nv].reshape(n, 2)))
    return float(x[0]), out


def nominal_error(s):
    return float(np.max(np.abs(s["reference"] - s["state"][:, :2])))


def example(*args):
    """Runs the example edge_windows (crates/closed-loop) with `args`."""
    subprocess.run(["cargo", "run", "--release", "-q", "-p", "flexible-joint-loop", "--example",
                    "edge_windows", "--", *map(str, args)], cwd=REPO, check=True)


def replay(csv_path, meta, s_index, x0, inputs, work, drive="torque", linearised=True):
    """Scenario `s_index` of the window replayed in eq. (1) from `x0` under `inputs` (torques, or
    commands with drive "command:M1,M2"): its states, torques and linearisation."""
    n = len(inputs)
    kept = meta["scale_before"] if s_index == 1 else "-"
    src, dst = Path(work) / "in.f64", Path(work) / "out.f64"
    np.concatenate([x0, np.asarray(inputs).ravel()]).astype("<f8").tofile(src)
    example("replay", csv_path, meta["run"], int(round(meta["start"] / meta["h"])), meta["h"],
            kept, drive, "lin" if linearised else "nolin", src, dst)
    data = Reader(np.fromfile(dst, dtype="<f8"))
    out = {"state": data.take(n + 1, 8), "torque": data.take(n, 2)}
    if linearised:
        out["a"] = data.take(n, 64).reshape(n, 8, 8)
        out["b"] = data.take(n, 16).reshape(n, 8, 2)
    return out


def largest_error(scenario, reference):
    return float(np.max(np.abs(scenario["state"][:, :2] - reference)))


def optimise(csv_path, meta, scenarios, work, iterations, **options):
    """The programme solved about the nominal, then again about its optimum replayed in eq. (1),
    `iterations` times in all: every programme's value (the first about the nominal), the
    largest error of the last optimum replayed, and the replayed scenarios."""
    current, values = scenarios, []
    for _ in range(iterations):
        value, optimum = solve(meta, current, **options)
        values.append(value)
        moved = []
        for s_index, (s, (z0, v)) in enumerate(zip(current, optimum)):
            r = replay(csv_path, meta, s_index, s["state"][0] + z0, s["torque"] + v, work)
            r["reference"] = s["reference"]
            moved.append(r)
        current = moved
        replayed = max(largest_error(s, s["reference"]) for s in current)
    return values, replayed, current


SECTION_IV_ACTUATOR = {
    "deadzone": {"enabled": True, "d_minus": -0.1, "d_plus": 0.1, "m_minus": 1.0, "m_plus": 1.0},
    "backlash": {"enabled": True, "d_minus": -0.1, "d_plus": 0.1, "m": 1.0},
}


def commands(torques, memory, actuator=SECTION_IV_ACTUATOR):
    """The commands u that put out `torques` through the backlash (3) from `memory` and the
    deadzone (2) with the plant's numbers (`actuator`, as the window's meta gives them): where T
    rises, tau on the line T = m(tau - d+); where it falls, on T = m(tau - d-); where it holds, in
    the middle of the gap; then u = tau/m+ + d+ for tau > 0, tau/m- + d- for tau < 0, 0 for tau = 0."""
    dz, bl = actuator["deadzone"], actuator["backlash"]
    out, last = [], np.asarray(memory, dtype=float)
    for t in torques:
        if bl["enabled"]:
            mid = 0.5 * (bl["d_plus"] + bl["d_minus"])
            tau = np.where(t > last, t / bl["m"] + bl["d_plus"],
                           np.where(t < last, t / bl["m"] + bl["d_minus"], t / bl["m"] + mid))
        else:
            tau = np.asarray(t, dtype=float)
        if dz["enabled"]:
            u = np.where(tau > 0, tau / dz["m_plus"] + dz["d_plus"],
                         np.where(tau < 0, tau / dz["m_minus"] + dz["d_minus"], 0.0))
        else:
            u = tau
        out.append(u)
        last = t
    return np.array(out)


DELAY_MS = 20  # the certificate's controller tells the scenarios apart this long after the edge
# N·m per ms: the certificate's sum of abs(dT) per joint over the window, the bar's mean abs(du)
# (half of twice the bar, leaving room for the commands' 0.4 N·m jumps where T turns back).
VARIATION_PER_MS = 0.02
MARGIN = 0.3  # N·m: the certificate's |T| <= u_max - 0.3, so |u| <= u_max - 0.1 with Section IV's gaps


def certificate_options(meta):
    """The certificate's programme for the window of `meta`: from the controller's own state,
    |T| <= u_max - MARGIN, each joint's sum of abs(dT) within VARIATION_PER_MS per ms of window,
    the scenarios told apart DELAY_MS after the edge."""
    n, h = meta["steps"], meta["h"]
    return {"delay": int(round(DELAY_MS * 1e-3 / h)), "free_start": False,
            "limit": meta["u_max"] - MARGIN, "variation": VARIATION_PER_MS * n * h * 1e3}


def bound_window(job):
    """Every figure of one window: the controller's error, the bound, the certificate."""
    csv_path, stem, work = job
    meta, scenarios = read_window(stem)
    started = time.perf_counter()
    row = {"run": meta["run"], "edge": meta["edge"], "scale_before": meta["scale_before"],
           "scale_after": meta["scale_after"], "controller": nominal_error(scenarios[0]),
           "controller_kept": nominal_error(scenarios[1])}
    try:
        row.update(bound_and_certificate(csv_path, meta, scenarios, work), solver="")
    except RuntimeError as e:
        # A window none of HiGHS's methods solves is reported as such, not dropped.
        row.update({k: float("nan") for k in FIGURES}, solver=str(e))
    row["seconds"] = time.perf_counter() - started
    return row


# The figures of a window beside the controller's own.
FIGURES = ("bound", "bound_replayed", "bound_first", "certificate_programme", "certificate",
           "certificate_peak_u", "certificate_du_sum")


def bound_and_certificate(csv_path, meta, scenarios, work):
    """The bound and the certificate of one window (RuntimeError where the LP has no solution)."""
    row = {}
    # The bound: any start, any |T| <= u_max, the edge seen the instant it comes.
    values, replayed, _ = optimise(csv_path, meta, scenarios, work, 2)
    row["bound"], row["bound_replayed"], row["bound_first"] = values[-1], replayed, values[0]
    # The certificate (certificate_options).
    values, _, moved = optimise(csv_path, meta, scenarios, work, 2, **certificate_options(meta))
    row["certificate_programme"] = values[-1]
    # Its torques as commands through the deadzone and the backlash of the plant itself.
    worst, peak, du = 0.0, 0.0, 0.0  # du: the window's sum of abs(du), N·m
    for s_index, s in enumerate(moved):
        u = commands(s["torque"], meta["memory"], meta["actuator"])
        r = replay(csv_path, meta, s_index, scenarios[s_index]["state"][0], u, work,
                   drive="command:{},{}".format(*meta["memory"]), linearised=False)
        worst = max(worst, largest_error(r, s["reference"]))
        peak = max(peak, float(np.max(np.abs(u))))
        du = max(du, float(np.max(np.sum(np.abs(np.diff(u, axis=0)), axis=0))))
    row["certificate"], row["certificate_peak_u"], row["certificate_du_sum"] = worst, peak, du
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--csv", default=str(REPO / "docs/figures/robustness.csv"))
    ap.add_argument("--runs", help="comma-separated run numbers")
    ap.add_argument("--failing", action="store_true", help="the runs outside twice the bars")
    ap.add_argument("--pre", type=float, default=0.2)
    ap.add_argument("--post", type=float, default=0.4)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default=str(REPO / "out/torque-bound"))
    ap.add_argument("--write", action="store_true")
    args = ap.parse_args()
    rows = list(csv.DictReader(open(args.csv)))
    if args.runs:
        wanted = {int(r) for r in args.runs.split(",")}
        rows = [r for r in rows if int(r["run"]) in wanted]
    if args.failing:
        rows = [r for r in rows if r["within_2x_bars"] != "True"]
    worst = {int(r["run"]): max(float(r["max_after_settle1"]), float(r["max_after_settle2"]))
             for r in rows}
    started = time.perf_counter()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        example(args.csv, tmp, "--runs", ",".join(map(str, worst)), "--pre", args.pre,
                "--post", args.post)
        # The run's largest error on the windows' grid (the study's own steps differ).
        worst = {r: max(json.loads((Path(tmp) / f"run-{r}.json").read_text())["max_after_2s"])
                 for r in worst}
        jobs = []
        for stem in sorted(Path(tmp).glob("run-*-edge-*.json")):
            meta, scenarios = read_window(stem.with_suffix(""))
            # Where the controller itself stays within twice the max bar it proves the bar
            # reachable; the programme is needed where it does not.
            if nominal_error(scenarios[0]) > TWICE_MAX:
                work = Path(tmp) / stem.stem
                work.mkdir()
                jobs.append((args.csv, str(stem.with_suffix("")), str(work)))
        from multiprocessing import Pool
        with Pool(args.workers) as pool:
            bounds = pool.map(bound_window, jobs)
    bounds.sort(key=lambda r: (r["run"], r["edge"]))
    elapsed = time.perf_counter() - started
    with open(out / "torque-bound.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(bounds[0]))
        w.writeheader()
        w.writerows(bounds)
    summary = summarize(worst, bounds, args, elapsed)
    print(summary)
    if args.write:
        (REPO / "docs/figures/torque-bound.csv").write_text((out / "torque-bound.csv").read_text())
        write_block(REPO / "docs/paper-notes.md", "torque-bound", summary)


def summarize(worst, all_bounds, args, elapsed):
    failed = [b for b in all_bounds if b["solver"]]
    bounds = [b for b in all_bounds if not b["solver"]]
    by_run = {}
    for b in bounds:
        by_run.setdefault(b["run"], []).append(b)
    covered = [r for r, bs in by_run.items()
               if max(b["controller"] for b in bs) >= worst[r] - 1e-9]
    lines = [
        f"{len(worst)} runs; {len(bounds)} payload edges, in {len(by_run)} of them, where the "
        f"default controller's error exceeds {TWICE_MAX} rad (windows from {args.pre} s before to "
        f"{args.post} s after the edge, 1 ms grid); the run's largest error after 2 s falls in "
        f"one of these windows in {len(covered)} of the {len(by_run)}. "
        f"{elapsed / 60:.1f} min on {machine()}."
        + (f" Left out of the table: {len(failed)} window(s) whose programme none of HiGHS's "
           f"methods solved (" + "; ".join(f"run {b['run']}, edge {b['edge']:.3f} s, the controller's "
                                          f"error {b['controller']:.4f} rad" for b in failed) + ")."
           if failed else ""),
        "",
        f"| largest error over the window | median (rad) | largest (rad) | edges above {TWICE_MAX} "
        f"rad | runs above {TWICE_MAX} rad |",
        "|---|---|---|---|---|",
    ]
    for key, name in [
            ("controller", "the default controller (its run on the 1 ms grid)"),
            ("bound", "lower bound: any controller with abs(T) ≤ u_max, any start, the edge seen "
                      "at once"),
            ("certificate", f"reached: from the controller's state, abs(u) ≤ u_max − 0.1, the "
                            f"edge seen after {DELAY_MS} ms, in eq. (1) with (2), (3)")]:
        values = np.array([b[key] for b in bounds])
        runs = sum(max(b[key] for b in bs) > TWICE_MAX for bs in by_run.values())
        lines.append(f"| {name} | {np.median(values):.4f} | {values.max():.4f} | "
                     f"{int((values > TWICE_MAX).sum())} | {runs} |")
    gap = max(abs(b["bound_replayed"] - b["bound"]) for b in bounds)
    lines += [
        "",
        f"The bound's optimum replayed in eq. (1): within {gap * 1e3:.2f} mrad of the programme's "
        f"value (its second linearisation, about the first optimum). The certificates' commands: "
        f"at most {max(b['certificate_peak_u'] for b in bounds):.2f} N·m; their sum of abs(du) over "
        f"a window at most {max(b['certificate_du_sum'] for b in bounds):.0f} N·m, "
        f"{max(b['certificate_du_sum'] for b in bounds) / (0.04 * 40000):.1%} of what twice the "
        f"bar allows a 40 s run (0.04 N·m per ms).",
    ]
    return "\n".join(lines)


if __name__ == "__main__":
    main()
