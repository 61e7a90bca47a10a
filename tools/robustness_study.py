"""A Monte-Carlo robustness study of the closed loop (plant FMU + controller FMU, default
configuration, fmpy master at 1 ms) on Dask: a local cluster by default, an existing Dask
scheduler with --scheduler ADDRESS. Each run draws the payload factor and windows, the
disturbance gains, the noise seed and the reference amplitude and period. Writes a CSV of every
run and a PNG of the distributions of tracking RMS and peak error; the failures (divergence, or
outside twice the headline bars of issue 3) are named.

    .venv/bin/python tools/robustness_study.py [--runs 500] [--stop 40] [--workers 2]
                                               [--scheduler tcp://host:8786] [--out out/robustness]
                                               [--replot out/robustness/robustness.csv]
"""

import argparse
import csv
import math
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
BARS = {"rms": 0.02, "max_after_settle": 0.10, "saturated": 0.05, "mean_du": 0.05}


def draw_cases(n, seed):
    """The sampled scenarios: plant and controller start values per run."""
    rng = np.random.default_rng(seed)
    cases = []
    for k in range(n):
        period = rng.uniform(8.0, 12.0)
        cases.append({
            "run": k,
            "plant": {
                "payload.factor": float(rng.uniform(1.0, 4.0)),
                "payload.first_on": float(rng.uniform(2.0, 8.0)),
                "payload.duration": float(rng.uniform(2.0, 0.6 * period)),
                "payload.period": float(period),
                "disturbance.sin_gain": float(rng.uniform(0.0, 0.02)),
                "disturbance.atan_gain": float(10 ** rng.uniform(-3.0, -1.3)),
                "noise.seed": int(rng.integers(1, 2**31 - 1)),
            },
            "controller": {
                "reference.amplitude": float(rng.uniform(4.0, 12.0)),
                "reference.period": float(rng.uniform(10.0, 30.0)),
            },
        })
    return cases


def run_case(case, stop, repo):
    """One closed-loop run (executes on a Dask worker)."""
    sys.path.insert(0, str(Path(repo) / "python-tests"))
    from closed_loop import metrics, simulate

    run = simulate(stop=stop, plant_params=case["plant"], controller_params=case["controller"])
    m = metrics(run)
    row = {"run": case["run"], **case["plant"], **case["controller"]}
    row.update({k: m[k] for k in m if k != "status"})
    row["status"] = m["status"]
    within = not m["diverged"] and all(
        m[f"{key}{j}"] <= 2 * bar for key, bar in BARS.items() for j in (1, 2))
    row["within_2x_bars"] = within
    return row


def plot(rows, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    for a, key, bar, title in ((ax[0], "rms", BARS["rms"], "RMS tracking error (rad)"),
                               (ax[1], "max_after_settle", BARS["max_after_settle"],
                                "max |error| after 2 s (rad)")):
        finite = [r[f"{key}{j}"] for r in rows for j in (1, 2)
                  if not r["diverged"] and math.isfinite(r[f"{key}{j}"]) and r[f"{key}{j}"] > 0]
        bins = np.geomspace(min(finite + [bar / 100]), max(finite + [4 * bar]), 40)
        for j in (1, 2):
            values = [r[f"{key}{j}"] for r in rows if not r["diverged"] and math.isfinite(r[f"{key}{j}"])]
            a.hist(values, bins=bins, alpha=0.6, label=f"joint {j}")
        a.set_xscale("log")
        a.axvline(bar, color="k", ls="--", label="headline bar")
        a.axvline(2 * bar, color="r", ls=":", label="2× bar")
        a.set_title(title)
        a.legend()
    failures = [r for r in rows if not r["within_2x_bars"]]
    fig.suptitle(f"{len(rows)} runs of the closed loop; {len(failures)} outside 2× the headline bars "
                 f"({sum(r['diverged'] for r in rows)} diverged)")
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=500)
    ap.add_argument("--stop", type=float, default=40.0)
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--workers", type=int, default=2, help="workers of the local cluster")
    ap.add_argument("--scheduler", help="address of an existing Dask scheduler (default: a local cluster)")
    ap.add_argument("--out", type=Path, default=REPO / "out" / "robustness")
    ap.add_argument("--replot", type=Path, help="only redraw the PNG from this CSV of an earlier study")
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    if args.replot:
        with open(args.replot) as f:
            rows = [{k: (v == "True" if v in ("True", "False") else float(v) if k != "status" else v)
                     for k, v in r.items()} for r in csv.DictReader(f)]
        plot(rows, args.out / "robustness.png")
        print(f"wrote {args.out / 'robustness.png'}")
        return

    from dask.distributed import Client, LocalCluster, as_completed
    from tqdm import tqdm

    if args.scheduler:
        client = Client(args.scheduler)
        cluster = None
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        cases = draw_cases(args.runs, args.seed)
        futures = client.map(run_case, cases, stop=args.stop, repo=str(REPO), pure=False)
        rows = []
        for future in tqdm(as_completed(futures), total=len(futures), desc="closed-loop runs"):
            rows.append(future.result())
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    rows.sort(key=lambda r: r["run"])
    csv_path = args.out / "robustness.csv"
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    png_path = args.out / "robustness.png"
    plot(rows, png_path)
    failures = [r for r in rows if not r["within_2x_bars"]]
    rms = np.array([[r["rms1"], r["rms2"]] for r in rows if not r["diverged"]])
    print(f"{len(rows)} runs, {len(failures)} outside 2x the headline bars, "
          f"{sum(r['diverged'] for r in rows)} diverged")
    if len(rms):
        print(f"RMS error median {np.median(rms, axis=0)} rad, 95th percentile "
              f"{np.percentile(rms, 95, axis=0)} rad, worst {rms.max(axis=0)} rad")
    for r in failures:
        print(f"  run {r['run']}: {r['status']}; payload x{r['payload.factor']:.2f}, "
              f"atan gain {r['disturbance.atan_gain']:.4f}, amplitude {r['reference.amplitude']:.1f}, "
              f"period {r['reference.period']:.1f} s; RMS {r['rms1']:.4f}/{r['rms2']:.4f}, "
              f"max {r['max_after_settle1']:.3f}/{r['max_after_settle2']:.3f}, "
              f"mean du {r['mean_du1']:.3f}/{r['mean_du2']:.3f}")
    print(f"wrote {csv_path}")
    print(f"wrote {png_path}")


if __name__ == "__main__":
    main()
