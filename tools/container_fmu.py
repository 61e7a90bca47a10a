"""Builds dist/FlexibleJointLoopContainer.fmu: the closed loop (plant + controller, headline
reading) as one container FMU with fmu-manipulation-toolbox's `fmucontainer`, communication
step 1 ms. Its interface: inputs r1, r2 (the controller's external command), outputs theta1,
theta2, theta_d1, theta_d2, u1, u2. `--variant NAME` builds the container of another variant of
dist/FlexibleJointLoop.ssp (its parameter sets as the container's start values) into `--out`.

    .venv/bin/python tools/container_fmu.py [--variant headline] [--out dist]
"""

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "python-tests"))
from closed_loop import ssp_variants  # noqa: E402

DIST = REPO / "dist"
NAME = "FlexibleJointLoopContainer"
PLANT, CTRL = "FlexibleJointPlant.fmu", "FlexibleJointController.fmu"

WIRING = f"""rule;from_fmu;from_port;to_fmu;to_port
FMU;{PLANT};;;
FMU;{CTRL};;;
LINK;{PLANT};theta1;{CTRL};y1
LINK;{PLANT};theta2;{CTRL};y2
LINK;{CTRL};u1;{PLANT};u1
LINK;{CTRL};u2;{PLANT};u2
INPUT;;r1;{CTRL};r1
INPUT;;r2;{CTRL};r2
OUTPUT;{PLANT};theta1;;theta1
OUTPUT;{PLANT};theta2;;theta2
OUTPUT;{CTRL};theta_d1;;theta_d1
OUTPUT;{CTRL};theta_d2;;theta_d2
OUTPUT;{CTRL};u1;;u1
OUTPUT;{CTRL};u2;;u2
"""


def text(value):
    return ("true" if value else "false") if isinstance(value, bool) else repr(value)


def build(variant="headline", out=DIST, name=NAME):
    """Builds `out/name.fmu`, the container of the SSP's `variant`; returns its path."""
    variants = {v[0]: v for v in ssp_variants(DIST / "FlexibleJointLoop.ssp")}
    if variant not in variants:
        raise SystemExit(f"no variant {variant!r} in dist/FlexibleJointLoop.ssp: {', '.join(variants)}")
    _, _, plant, controller = variants[variant]
    starts = [f"START;{PLANT};{k};{text(v)};" for k, v in plant.items()]
    starts += [f"START;{CTRL};{k};{text(v)};" for k, v in controller.items()]
    fmucontainer = Path(sys.executable).with_name("fmucontainer")
    with tempfile.TemporaryDirectory() as d:
        for f in (PLANT, CTRL):
            shutil.copy(DIST / f, Path(d) / f)
        (Path(d) / f"{name}.csv").write_text(WIRING + "".join(s + "\n" for s in starts))
        r = subprocess.run([str(fmucontainer), "-container", f"{name}.csv:0.001", "-fmu-directory", d,
                            "-no-auto-input", "-no-auto-output"], capture_output=True, text=True)
        built = Path(d) / f"{name}.fmu"
        if r.returncode != 0 or not built.is_file():
            raise SystemExit(f"fmucontainer failed:\n{r.stdout}\n{r.stderr}")
        Path(out).mkdir(parents=True, exist_ok=True)
        target = Path(out) / f"{name}.fmu"
        shutil.move(built, target)
    return target


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--variant", default="headline", help="a variant of dist/FlexibleJointLoop.ssp")
    ap.add_argument("--out", type=Path, default=DIST)
    args = ap.parse_args()
    print(f"wrote {build(args.variant, args.out)}")


if __name__ == "__main__":
    main()
