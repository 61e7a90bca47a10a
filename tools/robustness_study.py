"""A Monte-Carlo robustness study of the closed loop (plant FMU + controller FMU, the controller's
default configuration, nothing re-tuned) on Dask: a local cluster by default, an existing Dask
scheduler with --scheduler ADDRESS.

Each run draws the payload factor and windows, the disturbance gains, the noise seed, the
reference amplitude and period, the plant's physical constants (link inertias, springs, rotor
inertias, friction, damping: each within +-30 % of Section IV), the master order (Jacobi for
half of the runs) and the communication step (fixed 0.25, 0.5, 1, 2 or 4 ms, or drawn anew every
step from [0.5, 2] ms). `--master native` runs each case with the native master (`fmu-cosim`)
instead of fmpy. Writes a CSV of every run and a PNG of the distributions of tracking RMS and
peak error; the runs outside twice the bars (python-tests/yardstick.py: the README's bars, the
errors against the user's reference, a run whose controller moved its reference outside) are
named, with the supervisor's actions and the share of points at which the governor acted.

What a run needs travels through Dask, not through files: the client sends the FMUs' bytes, the
loop code (python-tests/closed_loop.py, fmusim.py) and, for the native master, the fmu-cosim
binary; a worker keeps them in its own temporary directory. So workers on other machines, which
see nothing of this checkout, run the study as well.

    .venv/bin/python tools/robustness_study.py [--runs 500] [--stop 40] [--workers 2]
                                               [--master fmpy|native] [--scheduler tcp://host:8786]
                                               [--set controller.NAME=VALUE ...] [--seed 2026]
                                               [--out out/robustness] [--write] [--write-large]
                                               [--replot out/robustness/robustness.csv]

--write copies the CSV and the PNG to docs/figures/ and writes the summary into README.md (block
`robustness`); --write-large (a study of 10 000 runs) keeps its CSV compressed as
docs/figures/robustness-<runs>.csv.gz, writes its summary into README.md (block
`robustness-large`) and lists the runs outside twice the bars in docs/robustness-<runs>.md
(--summarize-large CSV does so from the CSV of an earlier large study). --set changes a start
value of every run (for measuring a mechanism reverted); --seed draws other cases (for tuning on
draws other than those judged).
"""

import argparse
import csv
import hashlib
import math
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "python-tests"))
from blocks import write_block  # noqa: E402
from cost import machine  # noqa: E402  (the machine's name, as every timing gives it)
from yardstick import BARS, bars_text  # noqa: E402
REPO = HERE.parent
# The communication steps a run draws from (s); "0.0005:0.002" is a step drawn anew every step.
STEPS = ["0.00025", "0.0005", "0.001", "0.002", "0.004", "0.0005:0.002"]
# The plant's physical constants, varied by one factor each within +-30 %. A tuple is varied
# together: the cos(theta2) terms of M with V (the coupling l1 m2 a2 of both, which keeps
# x1'(M'/2 - V)x1 = 0), M12's constant part with M22 (both the inertia of link 2), and each
# joint's spring and damping on both sides (K2 = K1/r, B2 = B1/r: the same spring through the
# gear ratio r).
PHYSICAL = [
    ("M.m11_const",), ("M.m11_cos", "M.m12_cos", "V.coefficient"), ("M.m12_const", "M.m22"),
    ("K1[1]", "K2[1]"), ("K1[2]", "K2[2]"), ("J[1]",), ("J[2]",),
    ("F1[1]",), ("F1[2]",), ("F2[1]",), ("F2[2]",), ("B1[1]", "B2[1]"), ("B1[2]", "B2[2]"),
]
SPREAD = 0.3
FILES = {"FlexibleJointPlant.fmu": REPO / "dist" / "FlexibleJointPlant.fmu",
         "FlexibleJointController.fmu": REPO / "dist" / "FlexibleJointController.fmu"}
MODULES = [REPO / "python-tests" / "fmusim.py", REPO / "python-tests" / "closed_loop.py",
           REPO / "python-tests" / "yardstick.py"]
COSIM = REPO / "target" / "release" / "fmu-cosim"


def nominal_plant():
    """The plant's start values of the varied constants, from its model description."""
    from fmpy import read_model_description

    md = read_model_description(str(FILES["FlexibleJointPlant.fmu"]))
    start = {v.name: v.start for v in md.modelVariables if v.type == "Real"}
    return {name: float(start[name]) for group in PHYSICAL for name in group}


def draw_cases(n, seed, nominal):
    """The sampled scenarios: master, steps, plant and controller start values per run."""
    rng = np.random.default_rng(seed)
    cases = []
    for k in range(n):
        period = rng.uniform(8.0, 12.0)
        plant = {
            "payload.factor": float(rng.uniform(1.0, 4.0)),
            "payload.first_on": float(rng.uniform(2.0, 8.0)),
            "payload.duration": float(rng.uniform(2.0, 0.6 * period)),
            "payload.period": float(period),
            "disturbance.sin_gain": float(rng.uniform(0.0, 0.02)),
            "disturbance.atan_gain": float(10 ** rng.uniform(-3.0, -1.3)),
            "noise.seed": int(rng.integers(1, 2**31 - 1)),
        }
        for group in PHYSICAL:
            factor = float(rng.uniform(1.0 - SPREAD, 1.0 + SPREAD))
            for name in group:
                plant[name] = nominal[name] * factor
        cases.append({
            "run": k,
            "order": "jacobi" if k % 2 else "gauss-seidel",
            "step": STEPS[int(rng.integers(len(STEPS)))],
            "step_seed": int(rng.integers(1, 2**31 - 1)),
            "plant": plant,
            "controller": {
                "reference.amplitude": float(rng.uniform(4.0, 12.0)),
                "reference.period": float(rng.uniform(10.0, 30.0)),
            },
        })
    return cases


def payload(master):
    """What every run needs, as bytes: {"files": {name: bytes}, "modules": {name: source},
    "key": content hash}."""
    files = {name: path.read_bytes() for name, path in FILES.items()}
    if master == "native":
        if not COSIM.is_file():
            raise SystemExit(f"{COSIM} is missing: cargo build --release -p fmu-cosim")
        files["fmu-cosim"] = COSIM.read_bytes()
    modules = {path.name: path.read_text() for path in MODULES}
    digest = hashlib.sha256()
    for name in sorted(files):
        digest.update(name.encode() + files[name])
    for name in sorted(modules):
        digest.update(name.encode() + modules[name].encode())
    return {"files": files, "modules": modules, "key": digest.hexdigest()[:16]}


def unpack(shipped):
    """On a worker: the directory of its own copy of the shipped files (written once per
    content), with the loop code importable from it."""
    import importlib
    import os
    import tempfile

    where = Path(tempfile.gettempdir()) / f"flexible-joint-study-{shipped['key']}"
    if not (where / "complete").is_file():
        where.mkdir(parents=True, exist_ok=True)
        for name, data in list(shipped["files"].items()) + [
                (n, s.encode()) for n, s in shipped["modules"].items()]:
            part = where / f"{name}.{os.getpid()}.part"
            part.write_bytes(data)
            if name == "fmu-cosim":
                part.chmod(0o755)
            part.replace(where / name)
        (where / "complete").write_text("")
    if str(where) not in sys.path:
        sys.path.insert(0, str(where))
    for name in ("fmusim", "closed_loop", "yardstick"):
        module = sys.modules.get(name)
        if module is not None and Path(module.__file__).parent != where:
            del sys.modules[name]  # another version's: import the shipped one
    importlib.invalidate_caches()
    return where


def case_row(case, m):
    """The CSV row of a run: its draws, its figures of merit against the user's reference, the
    supervisor's and the governor's activity, and the verdicts (judged here, by yardstick.py)."""
    from yardstick import within

    row = {"run": case["run"], "order": case["order"], "step": case["step"], "step_seed": case["step_seed"],
           **case["plant"], **case["controller"]}
    row.update({k: m[k] for k in m if k not in ("status", "case", "within_bars", "within_2x_bars")})
    row.setdefault("supervisor_actions", math.nan)
    row.setdefault("governor_share", math.nan)
    row["status"] = m["status"]
    row["within_bars"] = within(m, 1.0)
    row["within_2x_bars"] = within(m, 2.0)
    return row


def case_options(case):
    """The fmu-cosim options of a case."""
    words = ["--order", case["order"], "--step", case["step"], "--step-seed", str(case["step_seed"])]
    for fmu in ("plant", "controller"):
        for name, value in case[fmu].items():
            text = str(value).lower() if isinstance(value, bool) else repr(value)
            words += ["--set", f"{fmu}.{name}={text}"]
    return words


def cases_file(cases):
    """The runs as a --cases file of fmu-cosim: each run's options on a line of its own."""
    return "\n".join(" ".join(case_options(c)) for c in cases) + "\n"


def run_cases(cases, stop, master, shipped):
    """A batch of closed-loop runs (executes on a Dask worker): with the native master, one
    fmu-cosim process for the batch (`--cases`: the FMUs loaded once, reset between runs)."""
    import json
    import os
    import subprocess
    import tempfile

    where = unpack(shipped)
    if master == "native":
        with tempfile.NamedTemporaryFile("w", suffix=".cases", delete=False) as f:
            f.write(cases_file(cases))
        try:
            done = subprocess.run([str(where / "fmu-cosim"), "--dist", str(where), "--stop", str(stop),
                                   "--cases", f.name], capture_output=True, text=True)
        finally:
            os.unlink(f.name)
        results = [json.loads(line) for line in done.stdout.splitlines() if line.startswith("{")]
        if len(results) != len(cases):
            raise RuntimeError(f"fmu-cosim ran {len(results)} of {len(cases)} cases: {done.stderr[-2000:]}")
        return [case_row(c, m) for c, m in zip(cases, results)]
    from closed_loop import metrics, simulate

    rows = []
    for case in cases:
        step = case["step"]
        steps = (*map(float, step.split(":")), case["step_seed"]) if ":" in step else None
        run = simulate(stop=stop, plant_params=case["plant"], controller_params=case["controller"],
                       order=case["order"], step=float(step.split(":")[0]), steps=steps,
                       fmus=(where / "FlexibleJointPlant.fmu", where / "FlexibleJointController.fmu"))
        rows.append(case_row(case, metrics(run)))
    return rows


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
        a.axvline(bar, color="k", ls="--", label="bar")
        a.axvline(2 * bar, color="r", ls=":", label="2× bar")
        a.set_title(title)
        a.legend()
    failures = [r for r in rows if not r["within_2x_bars"]]
    fig.suptitle(f"{len(rows)} runs of the closed loop; {len(failures)} outside 2× the bars "
                 f"({sum(r['diverged'] for r in rows)} diverged)")
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def read_rows(path):
    import gzip

    with (gzip.open(path, "rt") if str(path).endswith(".gz") else open(path)) as f:
        rows = []
        for r in csv.DictReader(f):
            row = {}
            for k, v in r.items():
                if v in ("True", "False"):
                    row[k] = v == "True"
                elif k in ("status", "order", "step"):
                    row[k] = v
                elif v == "":
                    row[k] = v
                else:
                    row[k] = float(v)
            rows.append(row)
    return rows


def activity(rows):
    """The supervisor's and the governor's activity over the runs, in words."""
    acted = [r for r in rows if r.get("supervisor_actions", 0) > 0]
    moved = [r for r in rows if r["reference_moved"]]
    shares = np.array([r["governor_share"] for r in rows if math.isfinite(r.get("governor_share", math.nan))])
    text = (f"the supervisor or the governor acted in {len(acted)} runs ({sum(r.get('supervisor_actions', 0) for r in rows):.0f} "
            f"actions in all), the controller's θd left the user's reference in {len(moved)}")
    if len(shares):
        text += (f"; the governor's factor was above 1.05 on {np.mean(shares):.1%} of all points "
                 f"(in {np.sum(shares > 0)} runs; above half the points in {np.sum(shares > 0.5)})")
    return text


def outside_because(rows):
    """What put the runs outside twice the bars, in words: how many fail each bar, and their
    payload factors beside the study's."""
    failures = [r for r in rows if not r["within_2x_bars"] and not r["diverged"]]
    if not failures:
        return ""
    names = {"rms": "the RMS", "max_after_settle": "the max after 2 s", "saturated": "samples at ±u_max",
             "du_per_ms": "abs(du) per ms"}
    counts = []
    for key, bar in BARS.items():
        limit = bar if key == "saturated" else 2 * bar
        n = sum(any(not r[f"{key}{j}"] <= limit for j in (1, 2)) for r in failures)
        if n:
            counts.append(f"{n} by {names[key]}")
    heavy = sum(r["payload.factor"] >= 2.0 for r in failures)
    share = np.mean([r["payload.factor"] >= 2.0 for r in rows])
    return (f" Of the {len(failures)} runs outside (a run may miss more than one bar): {', '.join(counts)}; "
            f"{heavy} of them have a payload factor of 2 or more (the study: {share:.0%} of its runs).")


def summary(rows):
    """The lines the study prints: totals, the spread of the RMS, the failures by case."""
    failures = [r for r in rows if not r["within_2x_bars"]]
    out = [f"{len(rows)} runs, {sum(r['within_bars'] for r in rows)} within the bars, "
           f"{len(rows) - len(failures)} within twice the bars, {len(failures)} outside, "
           f"{sum(r['diverged'] for r in rows)} diverged; {activity(rows)}"]
    rms = np.array([[r["rms1"], r["rms2"]] for r in rows if not r["diverged"]])
    if len(rms):
        out.append(f"RMS error median {np.median(rms, axis=0)} rad, 95th percentile "
                   f"{np.percentile(rms, 95, axis=0)} rad, worst {rms.max(axis=0)} rad")
    for r in failures:
        out.append(f"  run {int(r['run'])}: {r['status']}; {r['order']}, step {r['step']}; "
                   f"payload x{r['payload.factor']:.2f}, atan gain {r['disturbance.atan_gain']:.4f}, "
                   f"amplitude {r['reference.amplitude']:.1f}, period {r['reference.period']:.1f} s; "
                   f"RMS {r['rms1']:.4f}/{r['rms2']:.4f}, max {r['max_after_settle1']:.3f}/"
                   f"{r['max_after_settle2']:.3f}, at ±u_max {r['saturated1']:.2%}/{r['saturated2']:.2%}, "
                   f"abs(du) per ms {r['du_per_ms1']:.3f}/{r['du_per_ms2']:.3f}, "
                   f"theta_d strayed {r['reference_stray1']:.3g}/{r['reference_stray2']:.3g} rad, "
                   f"{r.get('supervisor_actions', 0):.0f} supervisor actions, governor on "
                   f"{r.get('governor_share', math.nan):.1%} of the points")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=500)
    ap.add_argument("--stop", type=float, default=40.0)
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--master", choices=["fmpy", "native"], default="fmpy",
                    help="the master of each run: fmpy's FMU2Slave loop or the native fmu-cosim")
    ap.add_argument("--workers", type=int, default=2, help="workers of the local cluster")
    ap.add_argument("--batch", type=int, default=20,
                    help="runs per task with the native master (one fmu-cosim process each)")
    ap.add_argument("--scheduler", help="address of an existing Dask scheduler (default: a local cluster)")
    ap.add_argument("--out", type=Path, default=REPO / "out" / "robustness")
    ap.add_argument("--replot", type=Path, help="only redraw the PNG from this CSV of an earlier study")
    ap.add_argument("--set", action="append", default=[], metavar="FMU.NAME=VALUE",
                    help="a start value for every run, e.g. controller.supervisor.enabled=false")
    ap.add_argument("--write", action="store_true",
                    help="copy the CSV and PNG to docs/figures/ and write the README summary")
    ap.add_argument("--write-large", action="store_true",
                    help="keep the CSV compressed in docs/figures/ and write the summary and the runs outside "
                         "into README.md (block robustness-large)")
    ap.add_argument("--summarize-large", type=Path, metavar="CSV",
                    help="only keep the CSV of an earlier large study (out/robustness/robustness.csv, or the kept "
                         ".csv.gz) and rewrite the block robustness-large and its listing from it (its --master "
                         "and --set given again)")
    ap.add_argument("--write-timing", action="store_true",
                    help="write the study's wall time and machine into README.md (block robustness-timing)")
    ap.add_argument("--write-cases", type=Path, metavar="FILE",
                    help="only write the draws of --runs and --seed as a --cases file of fmu-cosim (one run per "
                         "line; also read by the tuning harness crates/closed-loop/examples/tune.rs)")
    args = ap.parse_args()
    if args.write_cases:
        cases = draw_cases(args.runs, args.seed, nominal_plant())
        args.write_cases.write_text(cases_file(cases))
        print(f"wrote {len(cases)} runs of seed {args.seed} to {args.write_cases}")
        return
    args.out.mkdir(parents=True, exist_ok=True)
    if args.summarize_large:
        write_large(args.summarize_large, read_rows(args.summarize_large), args)
        return
    if args.replot:
        rows = read_rows(args.replot)
        plot(rows, args.out / "robustness.png")
        print("\n".join(summary(rows)))
        print(f"wrote {args.out / 'robustness.png'}")
        return

    import cloudpickle
    from dask.distributed import Client, LocalCluster, as_completed
    from tqdm import tqdm

    # run_cases and unpack travel by value, so a worker needs nothing of this file either.
    if run_cases.__module__ != "__main__":
        cloudpickle.register_pickle_by_value(sys.modules[run_cases.__module__])
    host = machine()
    began = time.perf_counter()
    if args.scheduler:
        client = Client(args.scheduler)
        cluster = None
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        cases = draw_cases(args.runs, args.seed, nominal_plant())
        for assignment in args.set:
            target, rest = assignment.split(".", 1)
            name, value = rest.split("=", 1)
            value = {"true": True, "false": False}.get(value, value)
            for case in cases:
                case[target][name] = value if isinstance(value, bool) else float(value)
        shipped = client.scatter(payload(args.master), broadcast=True)
        batch = args.batch if args.master == "native" else 1
        batches = [cases[k:k + batch] for k in range(0, len(cases), batch)]
        futures = client.map(run_cases, batches, stop=args.stop, master=args.master, shipped=shipped,
                             pure=False)
        rows = []
        with tqdm(total=len(cases), desc="closed-loop runs") as progress:
            for future in as_completed(futures):
                done = future.result()
                rows.extend(done)
                progress.update(len(done))
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    elapsed = time.perf_counter() - began
    rows.sort(key=lambda r: r["run"])
    csv_path = args.out / "robustness.csv"
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    png_path = args.out / "robustness.png"
    plot(rows, png_path)
    print("\n".join(summary(rows)))
    print(f"wrote {csv_path}")
    print(f"wrote {png_path}")
    where = f"the scheduler {args.scheduler}" if args.scheduler else f"a local cluster of {args.workers} workers"
    timing = (f"{len(rows)} runs of {args.stop:g} s with the {args.master} master took "
              f"{f'{elapsed / 60:.1f} min' if elapsed >= 120 else f'{elapsed:.0f} s'} of wall time on {where} "
              f"(cluster start included; {host}): {summary(rows)[0]}; "
              f"`.venv/bin/python tools/robustness_study.py --master {args.master} --runs {len(rows)} "
              "--write-timing`.")
    print(timing)
    if args.write_timing:
        write_block(REPO / "README.md", "robustness-timing", timing)
    if args.write_large:
        write_large(csv_path, rows, args)
    if args.write:
        import shutil

        figures = REPO / "docs" / "figures"
        shutil.copy(csv_path, figures / "robustness.csv")
        shutil.copy(png_path, figures / "robustness.png")
        write_block(REPO / "README.md", "robustness", readme_summary(rows, args))


def readme_summary(rows, args):
    """The README paragraph of a study."""
    failures = [r for r in rows if not r["within_2x_bars"]]
    diverged = [r for r in rows if r["diverged"]]
    jacobi = sum(r["order"] == "jacobi" for r in rows)
    changes = f" with {', '.join(args.set)}" if args.set else ""
    return (
        f"{len(rows)} runs of {args.stop:g} s (`.venv/bin/python tools/robustness_study.py --master "
        f"{args.master} --runs {len(rows)} --write`{changes}, on Dask): the payload factor 1–4 with random "
        "windows, the disturbance gains, the noise seed, the reference amplitude 4–12 and period 10–30 s, "
        f"every physical constant of the plant ±{SPREAD:.0%} (link inertias, springs, rotor inertias, "
        f"friction, damping; the controller unchanged), {jacobi} runs under the Jacobi order and each with a "
        "communication step drawn from 0.25, 0.5, 1, 2, 4 ms or random in [0.5, 2] ms. "
        f"Judged against the user's reference with twice the bars ({bars_text(2.0)}; a run whose "
        "controller moved its reference is outside): "
        f"**{sum(r['within_bars'] for r in rows)} runs within the bars, {len(rows) - len(failures)} within twice "
        f"the bars, {len(failures)} outside, {len(diverged)} diverged** (a link more than a turn from the "
        f"reference); {activity(rows)}.{outside_because(rows)} The CSV of every run is "
        "`docs/figures/robustness.csv`.\n")


def large_summary(rows, args):
    """The README paragraph of a large study and the document that lists every run outside twice
    the bars (docs/robustness-<runs>.md): (paragraph, document)."""
    failures = [r for r in rows if not r["within_2x_bars"]]
    changes = f" with {', '.join(args.set)}" if args.set else ""
    command = (f"`.venv/bin/python tools/robustness_study.py --master {args.master} --runs {len(rows)} "
               f"--write-large`{changes}")
    listing = f"docs/robustness-{len(rows)}.md"
    paragraph = (f"{len(rows)} runs drawn as above ({command}; every run in "
                 f"`docs/figures/robustness-{len(rows)}.csv.gz`, every run outside twice the bars in "
                 f"`{listing}`): {summary(rows)[0]}.{outside_because(rows)}\n")
    lines = [f"# The {len(rows)}-run robustness study: the runs outside twice the bars", "",
             f"Written by {command}, with the draws, the bars and the ruler of the README's robustness "
             f"study; every run is in `docs/figures/robustness-{len(rows)}.csv.gz`. {summary(rows)[0]}.",
             ""]
    if failures:
        lines += ["| run | outside because | order, step | payload | RMS j1 / j2 (rad) | max after 2 s (rad) "
                  "| at ±u_max | abs(du) per ms (N·m) | θd strayed (rad) |", "|---|---|---|---|---|---|---|---|---|"]
        for r in failures:
            why = ("diverged" if r["diverged"] else "reference moved" if r["reference_moved"] else
                   ", ".join(k for k, bar in BARS.items()
                             if any(not r[f"{k}{j}"] <= (bar if k == "saturated" else 2 * bar) for j in (1, 2))))
            lines.append(f"| {int(r['run'])} | {why} | {r['order']}, {r['step']} | ×{r['payload.factor']:.2f} | "
                         f"{r['rms1']:.4f} / {r['rms2']:.4f} | {r['max_after_settle1']:.3f} / {r['max_after_settle2']:.3f} | "
                         f"{r['saturated1']:.1%} / {r['saturated2']:.1%} | {r['du_per_ms1']:.3f} / {r['du_per_ms2']:.3f} | "
                         f"{r['reference_stray1']:.3g} / {r['reference_stray2']:.3g} |")
    return paragraph, "\n".join(lines) + "\n"


def write_large(csv_path, rows, args):
    """The CSV kept compressed (docs/figures/robustness-<runs>.csv.gz, the same bytes for the same
    CSV), the README block robustness-large and the listing of the runs outside."""
    import gzip
    import shutil

    kept = REPO / "docs" / "figures" / f"robustness-{len(rows)}.csv.gz"
    if Path(csv_path).resolve() != kept.resolve():
        with open(csv_path, "rb") as f, open(kept, "wb") as raw, \
                gzip.GzipFile(filename="", mode="wb", fileobj=raw, mtime=0) as g:
            shutil.copyfileobj(f, g)
        print(f"wrote {kept}")
    paragraph, listing = large_summary(rows, args)
    write_block(REPO / "README.md", "robustness-large", paragraph)
    path = REPO / "docs" / f"robustness-{len(rows)}.md"
    path.write_text(listing)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
