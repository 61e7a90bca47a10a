"""Where the time goes, in instructions (callgrind; repeatable where timings are not): the native
master runs the Fig. 3 headline loop for 0.3 s with collection on only inside the FMI calls, and
the inclusive instruction counts of the model's parts are divided by the number of closed-loop
steps. Prints a Markdown table and, with --write, puts it into docs/performance.md between the
markers `<!-- callgrind: begin -->` and `<!-- callgrind: end -->`.

    .venv/bin/python tools/callgrind.py [--before REV] [--write]     (needs valgrind; 10 s, with
    --before REV also that revision's FMUs, built in a temporary worktree)
"""

import argparse
import re
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.append(str(HERE))

from blocks import write_block  # noqa: E402
from revision import before_builds, build_revision, short_commit  # noqa: E402

STOP, STEP = 0.3, 0.001
# (label, the function's name as callgrind_annotate prints it, up to the first '[')
PARTS = [
    ("**one closed-loop step, both FMUs (all FMI calls)**", "PROGRAM TOTALS"),
    ("controller `fmi2DoStep`: one control period (`SampledController::advance`)",
     "flexible_joint_controller::sampled::SampledController::advance"),
    ("· prediction to the sample instant: observer and identifier ξ, Heun's steps of the model (5) with the u held (D29, D30; `HodnnController::predict`)",
     "flexible_joint_controller::hodnn::HodnnController::predict"),
    ("· observer correction (7) with the Jacobian of Ĥ (renewed every second sample, D31) and the supervisor's bounds (`correct`)",
     "flexible_joint_controller::supervisor::<impl flexible_joint_controller::hodnn::HodnnController>::correct"),
    ("· · the Jacobian ∂Ĥ/∂x̂, analytic", "output_derivative_jacobian_at"),
    ("· backstepping (8) on Taylor jets and the adaptation (9) (`HodnnController::control`)",
     "flexible_joint_controller::hodnn::HodnnController::control"),
    ("· · the chain of (8): at the u held, and every tenth sample at the two perturbed u of the "
     "Newton step's Jacobian (`derivative_mode` = 1, `newton_period` = 10) (`virtual_controls`)",
     "flexible_joint_controller::backstepping::<impl flexible_joint_controller::hodnn::HodnnController>"
     "::virtual_controls"),
    ("· · · the model trajectory's jets and the terms f̂, ĝ on them (`Identifier::trajectory_and_terms`)",
     "flexible_joint_controller::identifier::Identifier::trajectory_and_terms"),
    ("· the read of a payload edge (D28), at the samples it keeps (one per 2 ms): the model's run from the anchor, "
     "a Heun step between kept samples (`EdgeRead::step`)", "flexible_joint_controller::edge_read::EdgeRead::step"),
    ("· · ∂ÿ/∂f with the flow kept as the next step's first stage (`EdgeRead::sensitivity`)",
     "flexible_joint_controller::edge_read::EdgeRead::sensitivity"),
    ("· · the run again from a new anchor, about every 16 ms (`EdgeRead::rerun`, with its steps)",
     "flexible_joint_controller::edge_read::EdgeRead::rerun"),
    ("· · the test of every onset in the window (`EdgeRead::test`)",
     "flexible_joint_controller::edge_read::EdgeRead::test"),
    ("· the logistic regressors' inputs with their `exp` (inlined), at every stage of the Heun steps "
     "(`Identifier::logistic_inputs`)",
     "flexible_joint_controller::identifier::Identifier::logistic_inputs"),
    ("plant `fmi2DoStep`: RK4, deadzone, backlash, noise (`Plant::step`)",
     "flexible_joint_plant::dynamics::Plant::step"),
]


def profile(dist: Path) -> dict:
    """The inclusive instruction counts of every function inside the FMI calls, for the FMUs in
    `dist`, by callgrind_annotate's name (the library's path cut off)."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "callgrind.out"
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", "--collect-atstart=no",
                        "--toggle-collect=fmi2DoStep", "--toggle-collect=fmi2GetReal",
                        "--toggle-collect=fmi2SetReal", str(REPO / "target/release/fmu-cosim"),
                        "--dist", str(dist), "--stop", str(STOP),
                        "--set", "plant.disturbance.atan_gain=0.01"],
                       check=True, capture_output=True)
        annotated = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", str(out)],
                                   check=True, capture_output=True, text=True).stdout
    counts = {}
    for line in annotated.splitlines():
        m = re.match(r"\s*([\d,]+) \(\s*[\d.]+%\)\s+(.+?)(?: \[.*\])?$", line)
        if m:
            name = m[2].split(":", 1)[1] if m[2].startswith("???:") else m[2]
            counts.setdefault(name, int(m[1].replace(",", "")))
    return counts


def per_step(counts: dict, function: str) -> float:
    """Instructions per closed-loop step inside `function` (inclusive)."""
    found = [v for k, v in counts.items() if k == function or k.endswith(function)]
    if not found:
        raise SystemExit(f"callgrind_annotate has no function '{function}'")
    return max(found) / round(STOP / STEP)



def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--write", action="store_true", help="write the table into docs/performance.md")
    ap.add_argument("--before", metavar="REV",
                    help="also count the controller's step of the FMUs of this git revision")
    args = ap.parse_args()
    subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-pack"], cwd=REPO, check=True)
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "fmu-cosim"], cwd=REPO, check=True)
    counts = profile(REPO / "dist")
    lines = ["| part | instructions per closed-loop step |", "|---|---|"]
    for label, function in PARTS:
        value = f"{per_step(counts, function) / 1000:.1f} k"
        lines.append(f"| {label} | {'**' + value + '**' if label.startswith('**') else value} |")
    if args.before:
        commit = short_commit(args.before)
        for label, override in before_builds(commit):
            with tempfile.TemporaryDirectory() as tmp:
                before = profile(build_revision(commit, Path(tmp), override))
            this, that = (per_step(c, PARTS[1][1]) for c in (counts, before))
            lines.append(f"| controller `fmi2DoStep` of {label} (`--before {commit}`): this build's / its | "
                         f"{this / 1000:.1f} k / {that / 1000:.1f} k: ratio {this / that:.3f} |")
    text = "\n".join(lines)
    print(text)
    if args.write:
        write_block(REPO / "docs" / "performance.md", "callgrind", text)


if __name__ == "__main__":
    main()
