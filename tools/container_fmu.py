"""Builds dist/FlexibleJointLoopContainer.fmu: the closed loop (plant + controller, headline
reading) as one container FMU with fmu-manipulation-toolbox's `fmucontainer`, communication
step 1 ms. Its interface: inputs r1, r2 (the controller's external command), outputs theta1,
theta2, theta_d1, theta_d2, u1, u2.

    .venv/bin/python tools/container_fmu.py
"""

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
DIST = REPO / "dist"
NAME = "FlexibleJointLoopContainer"
PLANT, CTRL = "FlexibleJointPlant.fmu", "FlexibleJointController.fmu"

DESCRIPTION = f"""rule;from_fmu;from_port;to_fmu;to_port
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
START;{PLANT};disturbance.atan_gain;0.01;
"""


def main():
    fmucontainer = Path(sys.executable).with_name("fmucontainer")
    with tempfile.TemporaryDirectory() as d:
        for f in (PLANT, CTRL):
            shutil.copy(DIST / f, Path(d) / f)
        (Path(d) / f"{NAME}.csv").write_text(DESCRIPTION)
        r = subprocess.run([str(fmucontainer), "-container", f"{NAME}.csv:0.001", "-fmu-directory", d,
                            "-no-auto-input", "-no-auto-output"], capture_output=True, text=True)
        built = Path(d) / f"{NAME}.fmu"
        if r.returncode != 0 or not built.is_file():
            sys.exit(f"fmucontainer failed:\n{r.stdout}\n{r.stderr}")
        shutil.move(built, DIST / f"{NAME}.fmu")
    print(f"wrote {DIST / (NAME + '.fmu')}")


if __name__ == "__main__":
    main()
