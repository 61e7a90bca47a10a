"""Where the time goes, in instructions (callgrind; repeatable where timings are not): the native
master runs the Fig. 3 headline loop for 0.3 s with collection on only inside the FMI calls, and
the inclusive instruction counts of the model's parts are divided by the number of closed-loop
steps. Prints a Markdown table and, with --write, puts it into docs/performance.md between the
markers `<!-- callgrind: begin -->` and `<!-- callgrind: end -->`.

    .venv/bin/python tools/callgrind.py [--write]     (needs valgrind; 10 s)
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

STOP, STEP = 0.3, 0.001
# (label, the function's name as callgrind_annotate prints it, up to the first '[')
PARTS = [
    ("**one closed-loop step, both FMUs (all FMI calls)**", "flexible_joint_fmu::handles::with_instance"),
    ("controller `fmi2DoStep`: one control period (`SampledController::advance`)",
     "flexible_joint_controller::sampled::SampledController::advance"),
    ("· prediction over the step: observer and identifier ξ, RK4 with the model (5) and the u held (`HodnnController::predict`)",
     "flexible_joint_controller::hodnn::HodnnController::predict"),
    ("· observer correction (7) with the Jacobian of Ĥ and the supervisor's bounds (`correct`)",
     "flexible_joint_controller::supervisor::<impl flexible_joint_controller::hodnn::HodnnController>::correct"),
    ("· · the Jacobian ∂Ĥ/∂x̂, analytic", "output_derivative_jacobian_at"),
    ("· backstepping (8) on Taylor jets and the adaptation (9) (`HodnnController::control`)",
     "flexible_joint_controller::hodnn::HodnnController::control"),
    ("· · the chain of (8), three times: at the u held and at the two perturbed u of the Newton step "
     "(`derivative_mode` = 1) (`virtual_controls`)",
     "flexible_joint_controller::backstepping::<impl flexible_joint_controller::hodnn::HodnnController>"
     "::virtual_controls"),
    ("· · · the model trajectory's jets and the terms f̂, ĝ on them (`Identifier::trajectory_and_terms`)",
     "flexible_joint_controller::identifier::Identifier::trajectory_and_terms"),
    ("· the logistic regressors' inputs, at every RK4 stage (`Identifier::logistic_inputs`)",
     "flexible_joint_controller::identifier::Identifier::logistic_inputs"),
    ("· `exp` of the libm crate (the logistic regressors)", "libm::math::exp::exp"),
    ("plant `fmi2DoStep`: RK4, deadzone, backlash, noise (`Plant::step`)",
     "flexible_joint_plant::dynamics::Plant::step"),
]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--write", action="store_true", help="write the table into docs/performance.md")
    args = ap.parse_args()
    subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-pack"], cwd=REPO, check=True)
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "fmu-cosim"], cwd=REPO, check=True)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "callgrind.out"
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", "--collect-atstart=no",
                        "--toggle-collect=fmi2DoStep", "--toggle-collect=fmi2GetReal",
                        "--toggle-collect=fmi2SetReal", str(REPO / "target/release/fmu-cosim"),
                        "--dist", str(REPO / "dist"), "--stop", str(STOP),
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
    steps = round(STOP / STEP)
    lines = ["| part | instructions per closed-loop step |", "|---|---|"]
    for label, function in PARTS:
        found = [v for k, v in counts.items() if k == function or k.endswith(function)]
        if not found:
            raise SystemExit(f"callgrind_annotate has no function '{function}'")
        value = f"{max(found) / steps / 1000:.1f} k"
        lines.append(f"| {label} | {'**' + value + '**' if label.startswith('**') else value} |")
    text = "\n".join(lines)
    print(text)
    if args.write:
        write_block(REPO / "docs" / "performance.md", "callgrind", text)


if __name__ == "__main__":
    main()
