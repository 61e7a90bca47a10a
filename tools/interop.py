"""The interop matrix: every engine that imports the FMUs, in each FMI version it reads, runs every
variant that dist/FlexibleJointLoop.ssp ships (headline, printed disturbance, paper-literal,
paper-literal with g^1 = g^3 = I, PD baseline), and each FMU alone under the engine's defaults.

A cell is the engine's own run, judged from what the engine handed back: reached the stop time,
with the figures of the yardstick (python-tests/yardstick.py: the link angles against the user's
reference; "within" the bars or twice them), or stopped, with the cause the FMU logged. Each cell
runs in a process of its own with a time limit, so a crash or a hang shows as such.

    .venv/bin/python tools/interop.py [--stop 40] [--jobs 2] [--write] [--json out/interop.json]
    .venv/bin/python tools/interop.py --cell ENGINE VARIANT [--stop 40]     (one cell, as JSON)

--write puts the two tables into README.md (blocks `interop` and `interop-alone`). The engines are
found by python-tests/engines.py (../shared/tools/ or the environment variables it names).
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import zipfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(REPO / "python-tests"))
sys.path.append(str(HERE))  # after python-tests: tools/closed_loop.py is the Fig. 3 script

import engines  # noqa: E402
import yardstick  # noqa: E402
from closed_loop import Run, metrics, simulate, ssp_variants  # noqa: E402

DIST = REPO / "dist"
SSP = DIST / "FlexibleJointLoop.ssp"
COSIM = REPO / "target" / "release" / "fmu-cosim"
CELL_TIMEOUT = 600  # s: a cell that takes longer hangs
SIGNALS = ["theta1", "theta2", "theta_d1", "theta_d2", "u1", "u2"]

# The loop rows: (engine key, what the README calls it, FMI version).
LOOP_ROWS = [
    ("fmpy-2-gauss-seidel", "fmpy FMU2Slave loop, Gauss-Seidel", "2.0"),
    ("fmpy-2-jacobi", "fmpy FMU2Slave loop, Jacobi", "2.0"),
    ("fmpy-3-gauss-seidel", "fmpy FMU3Slave loop, Gauss-Seidel", "3.0"),
    ("fmpy-3-jacobi", "fmpy FMU3Slave loop, Jacobi", "3.0"),
    ("fmu-cosim:x86_64-unknown-linux-gnu:2", "fmu-cosim (this project's native master), linux64", "2.0"),
    ("fmu-cosim:x86_64-unknown-linux-gnu:3", "fmu-cosim, x86_64-linux", "3.0"),
    ("fmu-cosim:x86_64-pc-windows-gnu:2", "fmu-cosim for Windows under wine, win64", "2.0"),
    ("fmu-cosim:x86_64-pc-windows-gnu:3", "fmu-cosim for Windows under wine, x86_64-windows", "3.0"),
    ("fmu-cosim:aarch64-unknown-linux-gnu:3", "fmu-cosim for Linux aarch64 under qemu-user, aarch64-linux", "3.0"),
    ("fmpy-ssp", "fmpy's SSP runner (`simulate_ssp`)", "2.0"),
    ("libcosim-ssp", "libcosim's SSP import (libcosimpy)", "2.0"),
    ("omsimulator-ssp", "OMSimulator's SSP API (Python)", "2.0"),
    ("container-fmpy", "the container FMU under fmpy `simulate_fmu`", "2.0"),
    ("container-omsimulator", "the container FMU under OMSimulator's CLI", "2.0"),
    ("container-fmusim", "the container FMU under fmusim", "2.0"),
    ("fmpy-me-2", "fmpy: the plant as Model Exchange under CVode, the controller FMU2Slave", "2.0"),
    ("fmpy-me-3", "fmpy: the plant as Model Exchange under CVode, the controller FMU3Slave", "3.0"),
    ("omsimulator-me-ssp", "OMSimulator: an SSP of the plant as Model Exchange (CVode) and the controller", "2.0"),
]
# The rows of each FMU alone: (engine key, what the README calls it), in both versions.
ALONE_ENGINES = [("fmpy", "fmpy `simulate_fmu`"), ("omsimulator", "OMSimulator's CLI"),
                 ("fmusim", "fmusim"), ("fmucheck", "fmuCheck")]
# The columns of the FMU-alone table: Co-Simulation at a step each FMU serves and at one the
# controller does not, and Model Exchange (the plant) under the engine's own solver.
ALONE_RUNS = [("cs", 0.001), ("cs", 0.005), ("me", 0.001)]
# What these engines cannot run, whatever the FMU (the matrix says so; test_model_exchange.py pins
# the two Model Exchange ones): fmuCheck reads FMI 1.0 and 2.0 only; fmusim 0.8.0 fails to
# instantiate any FMI 3.0 Model Exchange FMU; OMSimulator v3.0.0 has no FMI 3.0 Model Exchange.
ENGINE_LIMITS = {("fmucheck", "3.0", "cs"): "fmuCheck reads FMI 1.0 and 2.0 only",
                 ("fmucheck", "3.0", "me"): "fmuCheck reads FMI 1.0 and 2.0 only",
                 ("fmusim", "3.0", "me"): "fmusim 0.8.0 cannot instantiate an FMI 3.0 Model Exchange FMU",
                 ("omsimulator", "3.0", "me"): "OMSimulator v3.0.0 has no FMI 3.0 Model Exchange"}
# The variants expected to stop, and the cause the FMU names (docs/paper-notes.md).
EXPECTED_STOPS = {"paper-literal": "g^1 is singular", "paper-literal-g-identity": "is NaN"}


def variants():
    return {name: (plant, controller) for name, _, plant, controller in ssp_variants(SSP)}


def cell(reached, stop, status, cause="", figures=None, note=""):
    return {"reached": reached, "stop": stop, "status": status, "cause": cause, "figures": figures,
            "note": note}


def from_run(run: Run, stop, note=""):
    """A cell of a loop run: its figures, or where and why it stopped."""
    reached = float(run["time"][-1]) if len(run.data) else 0.0
    if run.status == "finished" and reached >= stop * (1 - 1e-9):
        return cell(reached, stop, "finished", figures=metrics(run), note=note)
    return cell(reached, stop, "stopped", cause=stop_cause(run.status), note=note)


def discard_cause(text):
    """The cause of the first Discard the FMU logged, from an engine's log text."""
    m = re.search(r"the control law failed at t = [0-9.]+: ([^;(]+)", text)
    return m.group(1).strip() if m else ""


def stop_cause(text):
    """'Discard at t = T: cause' where the FMU logged a failed step, else the text itself."""
    t = re.search(r"the control law failed at t = ([0-9.]+)", text)
    return f"Discard at t = {t.group(1)}: {discard_cause(text)}" if t else text


# ----------------------------------------------------------------------------------- the loops
def fmpy_loop(version, order, variant, stop, **me):
    plant, controller = variants()[variant]
    return from_run(simulate(stop=stop, plant_params=plant, controller_params=controller, order=order,
                             version=version, **me), stop)


def omsimulator_me_ssp(variant, stop):
    import omsimulator_me

    lib = engines.find("OMSIMULATOR_PYTHON")
    if lib is None:
        return cell(math.nan, stop, "absent", cause=engines.missing_line("OMSIMULATOR_PYTHON"))
    plant, controller = variants()[variant]
    script = omsimulator_me.ssp_script(DIST / "FlexibleJointPlant.fmu", DIST / "FlexibleJointController.fmu",
                                       stop, plant, controller)
    with tempfile.TemporaryDirectory() as tmp:
        r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=tmp,
                           env=dict(os.environ, PYTHONPATH=str(lib)), timeout=CELL_TIMEOUT)
        log = r.stdout + r.stderr
        result = Path(tmp) / "loop_me.csv"
        if not result.is_file():
            return cell(math.nan, stop, "crashed", cause=log[-500:])
        data = read_result(result, ["plant.theta1", "plant.theta2", "controller.theta_d1", "controller.theta_d2",
                                    "controller.u1", "controller.u2"])
    return loop_result(data, controller, stop, log, "OMSimulator")


def native(variant, stop, target="x86_64-unknown-linux-gnu", version=2):
    """fmu-cosim built for `target` (tools/platforms.py: natively, under wine or qemu-user) on the
    packed FMUs of FMI `version`, with the variant's parameter sets."""
    import platforms

    platform = next(p for p in platforms.PLATFORMS if p.target == target)
    why = platforms.unavailable(platform)
    if why or not platform.cosim().is_file():
        return cell(math.nan, stop, "absent", cause=why or f"{platform.cosim().name} for {target} is not built "
                                                          "(bash tools/cross.sh test builds it)")
    dist = DIST if version == 2 else DIST / "fmi3"
    name = [f for n, f, _, _ in ssp_variants(SSP) if n == variant][0]
    with tempfile.TemporaryDirectory() as tmp:
        words = []
        with zipfile.ZipFile(SSP) as z:
            text = z.read(name).decode()
            for source in re.findall(r'ParameterBinding source="([^"]+)"', text):
                component = source.split("/")[1]
                path = Path(tmp) / component / Path(source).name
                path.parent.mkdir(exist_ok=True)
                path.write_bytes(z.read(source))
                words += ["--parameters", str(path)]
        csv_path = Path(tmp) / "run.csv"
        r = subprocess.run(platform.command() + ["--dist", str(dist), "--stop", str(stop), "--metrics", "--csv",
                                                 str(csv_path), *words], capture_output=True, text=True, cwd=REPO)
        m = json.loads([line for line in r.stdout.splitlines() if line.startswith("{")][-1])
        if m["status"] == "finished":
            return cell(m["end_time"], stop, "finished", figures=m)
        return cell(m["end_time"], stop, "stopped", cause=stop_cause(m["status"]))


def variant_archive(variant, where):
    """A copy of the SSP whose SystemStructure.ssd is the variant's (for the engines that read only
    SystemStructure.ssd: fmpy, libcosim)."""
    name = [f for n, f, _, _ in ssp_variants(SSP) if n == variant][0]
    target = Path(where) / f"{variant}.ssp"
    with zipfile.ZipFile(SSP) as zin, zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = zin.read(name) if item.filename == "SystemStructure.ssd" else zin.read(item.filename)
            zout.writestr(item, data)
    return target


def fmpy_ssp(variant, stop):
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet

    plant, controller = variants()[variant]
    with tempfile.TemporaryDirectory() as tmp:
        archive = variant_archive(variant, tmp)
        # fmpy applies no binding of the SSD itself (the caller passes a parameter set), and sets
        # an SSV Boolean literal as true whatever it says ("false" != 0.0): the values go typed.
        ps = ParameterSet(name=variant)
        for component, values in (("plant", plant), ("controller", controller)):
            for k, v in values.items():
                ps.parameters.append(Parameter(name=f"{component}.{k}", type=type(v).__name__, value=v))
        import contextlib
        import io

        printed = io.StringIO()  # fmpy's SSP runner prints the FMUs' messages
        try:
            with contextlib.redirect_stdout(printed):
                r = simulate_ssp(str(archive), stop_time=stop, step_size=0.001, parameter_set=ps)
        except Exception as e:  # a failed step: fmpy raises
            log = printed.getvalue()
            t = re.search(r"the control law failed at t = ([0-9.]+)", log)
            if t:
                return cell(float(t.group(1)) - 0.001, stop, "stopped",
                            cause=f"Discard at t = {t.group(1)}: {discard_cause(log)}")
            return cell(math.nan, stop, "stopped", cause=f"{type(e).__name__}: {e}")
    # simulate_ssp records each row after the step from `time`; the start is the plant at rest.
    data = np.column_stack([r["time"] + 0.001] + [r[f"plant.theta{j}"] for j in (1, 2)]
                           + [r[f"controller.theta_d{j}"] for j in (1, 2)]
                           + [r[f"controller.u{j}"] for j in (1, 2)])
    data = np.vstack([np.zeros(data.shape[1]), data])
    spec = yardstick.reference_spec(DIST / "FlexibleJointController.fmu", controller)
    return from_run(Run(["time", "theta1", "theta2", "theta_d1", "theta_d2", "u1", "u2"], data, spec=spec), stop)


def libcosim_ssp(variant, stop):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    _, controller = variants()[variant]
    with tempfile.TemporaryDirectory() as tmp:
        ex = CosimExecution.from_ssp_file(str(variant_archive(variant, tmp)), step_size=int(1e6))
        names = {s.name.decode(): s.index for s in ex.slave_infos()}
        plant, ctrl = names["plant"], names["controller"]
        pv = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=plant)}
        cv = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=ctrl)}
        obs = CosimObserver.create_last_value()
        ex.add_observer(observer=obs)
        rows, status = [[0.0] * 7], "finished"
        for k in range(int(round(stop / 0.001))):
            if not ex.step(step_count=1):
                status = f"stopped at t = {k * 0.001:.3f}: libcosim's step failed"
                break
            th = obs.last_real_values(slave_index=plant, variable_references=[pv["theta1"], pv["theta2"]])
            c = obs.last_real_values(slave_index=ctrl, variable_references=[cv["theta_d1"], cv["theta_d2"],
                                                                            cv["u1"], cv["u2"]])
            rows.append([(k + 1) * 0.001, *th, *c])
    spec = yardstick.reference_spec(DIST / "FlexibleJointController.fmu", controller)
    run = Run(["time", "theta1", "theta2", "theta_d1", "theta_d2", "u1", "u2"], np.array(rows), status=status,
              spec=spec)
    return from_run(run, stop)


OMS_SCRIPT = r"""
import sys
from OMSimulator import SSP, Settings
Settings.suppressPath = True
ssp, variant, stop, result = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
model = SSP(ssp)
model.activeVariantName = variant
inst = model.instantiate()
inst.setResultFile(result)
inst.removeSignalsFromResults(".*")
for s in ("plant.theta1", "plant.theta2", "controller.theta_d1", "controller.theta_d2",
          "controller.u1", "controller.u2"):
    inst.addSignalsToResults("FlexibleJointLoop." + s.replace(".", "\\."))
inst.setStopTime(stop)
inst.setFixedStepSize(1e-3)
inst.initialize(); inst.simulate(); inst.terminate(); inst.delete()
print("OMSIMULATOR DONE")
"""


def read_result(path, names):
    """Columns of a result CSV by the end of their names (OMSimulator: system.component.variable)."""
    with open(path) as f:
        rows = list(csv.reader(f))
    header = [h.strip().strip('"') for h in rows[0]]
    data = np.array([[float(x) for x in r] for r in rows[1:] if r], float)
    cols = [0] + [next(i for i, h in enumerate(header) if h.endswith(n) and i > 0) for n in names]
    data = data[:, cols]
    # OMSimulator writes a point twice where it handles an event at it: keep the last.
    last = np.append(np.diff(data[:, 0]) > 0, True)
    return data[last]


def omsimulator_ssp(variant, stop):
    lib = engines.find("OMSIMULATOR_PYTHON")
    if lib is None:
        return cell(math.nan, stop, "absent", cause=engines.missing_line("OMSIMULATOR_PYTHON"))
    _, controller = variants()[variant]
    with tempfile.TemporaryDirectory() as tmp:
        result = Path(tmp) / "result.csv"
        r = subprocess.run([sys.executable, "-c", OMS_SCRIPT, str(SSP), variant, str(stop), str(result)],
                           capture_output=True, text=True, cwd=tmp, env=dict(os.environ, PYTHONPATH=str(lib)),
                           timeout=CELL_TIMEOUT)
        log = r.stdout + r.stderr
        if "OMSIMULATOR DONE" not in log or not result.is_file():
            return cell(math.nan, stop, "crashed", cause=log[-500:])
        data = read_result(result, ["plant.theta1", "plant.theta2", "controller.theta_d1", "controller.theta_d2",
                                    "controller.u1", "controller.u2"])
    return loop_result(data, controller, stop, log, "OMSimulator")


def loop_result(data, controller, stop, log, engine):
    """A cell from an engine's result (time, theta1, theta2, theta_d1, theta_d2, u1, u2) and its log:
    a Discard the FMU logged ends the run where the engine stopped stepping."""
    spec = yardstick.reference_spec(DIST / "FlexibleJointController.fmu", controller)
    cause = discard_cause(log)
    reached = float(data[-1, 0])
    if cause:
        t = re.search(r"the control law failed at t = ([0-9.]+)", log).group(1)
        note = "" if reached < 0.5 * stop else (f"{engine} went on to {reached:g} s after the Discard; "
                                                "the controller refused every later step")
        return cell(float(t) - 0.001, stop, "stopped", cause=f"Discard at t = {t}: {cause}", note=note)
    run = Run(["time", "theta1", "theta2", "theta_d1", "theta_d2", "u1", "u2"], data, spec=spec)
    return from_run(run, stop)


def container(engine, variant, stop):
    from container_fmu import build

    _, controller = variants()[variant]
    with tempfile.TemporaryDirectory() as tmp:
        fmu = build(variant, tmp)
        if engine == "fmpy":
            from fmpy import simulate_fmu

            messages = []
            try:
                res = simulate_fmu(str(fmu), stop_time=stop, output_interval=0.001, output=SIGNALS,
                                   logger=lambda *a: messages.append(a[4].decode(errors="replace")))
            except Exception as e:
                log = "\n".join(messages) + str(e)
                t = re.search(r"the control law failed at t = ([0-9.]+)", log)
                return cell(float(t.group(1)) - 0.001 if t else math.nan, stop, "stopped",
                            cause=f"Discard at t = {t.group(1)}: {discard_cause(log)}" if t else str(e))
            data = np.column_stack([res["time"]] + [res[s] for s in SIGNALS])
            return loop_result(data, controller, stop, "\n".join(messages), "fmpy")
        out = Path(tmp) / "out.csv"
        cmd, absent = cli(engine, fmu, stop, 0.001, out)
        if cmd is None:
            return cell(math.nan, stop, "absent", cause=absent)
        r = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp, timeout=CELL_TIMEOUT)
        log = r.stdout + r.stderr
        if not out.is_file():
            return cell(math.nan, stop, "crashed" if r.returncode < 0 else "stopped", cause=log[-500:])
        data = read_result(out, SIGNALS)
    return loop_result(data, controller, stop, log, {"omsimulator": "OMSimulator", "fmusim": "fmusim"}[engine])


def cli(engine, fmu, stop, step, out, interface="cs"):
    """The command line that runs `fmu` under an engine's CLI (Co-Simulation at the communication
    step `step`, or Model Exchange under the engine's own solver with output every `step`, results
    into `out`, logging on where the CLI has a switch), or (None, why) when the engine is absent."""
    name = {"omsimulator": "OMSIMULATOR", "fmusim": "FMUSIM", "fmucheck": "FMUCHECK"}[engine]
    tool = engines.find(name)
    if tool is None:
        return None, engines.missing_line(name)
    if engine == "omsimulator":
        return [str(tool), f"--mode={interface}", f"--stopTime={stop}", f"--stepSize={step}",
                f"--resultFile={out}", str(fmu)], ""
    if engine == "fmucheck":
        return [str(tool), "-k", interface, "-s", str(stop), "-h", str(step), "-o", str(out),
                "-e", str(Path(out).with_suffix(".log")), str(fmu)], ""
    return [str(tool), "simulate", str(fmu), "--interface-type", interface, "--stop-time", str(stop),
            "--output-interval", str(step), "--output-file", str(out), "--logging-on"], ""


# ----------------------------------------------------------------------------- each FMU alone
def alone(engine, version, model, interface, step, stop):
    """The FMU alone under the engine's defaults (inputs at their start values): Co-Simulation at
    the step `step`, or Model Exchange under the engine's solver."""
    if (engine, version, interface) in ENGINE_LIMITS:
        return cell(math.nan, stop, "unsupported", cause=ENGINE_LIMITS[(engine, version, interface)])
    fmu = DIST / ("fmi3" if version == "3.0" else "") / f"{model}.fmu"
    with tempfile.TemporaryDirectory() as tmp:
        if engine == "fmpy":
            from fmpy import simulate_fmu

            messages = []
            kind = {"cs": "CoSimulation", "me": "ModelExchange"}[interface]
            try:
                res = simulate_fmu(str(fmu), fmi_type=kind, stop_time=stop, step_size=step, output_interval=step,
                                   debug_logging=True,
                                   logger=lambda *a: messages.append(a[-1].decode(errors="replace")))
                return cell(float(res["time"][-1]), stop, "finished")
            except Exception as e:
                return cell(0.0, stop, "refused", cause=refusal("\n".join(messages) + str(e)))
        out = Path(tmp) / "out.csv"
        cmd, absent = cli(engine, fmu, stop, step, out, interface)
        if cmd is None:
            return cell(math.nan, stop, "absent", cause=absent)
        r = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp, timeout=CELL_TIMEOUT)
        log = r.stdout + r.stderr
        if engine == "fmucheck":  # its exit status can be 0 with errors: its log counts them
            log += out.with_suffix(".log").read_text() if out.with_suffix(".log").is_file() else ""
            errors = re.search(r"(\d+) Error\(s\)", log)
            if errors and errors.group(1) == "0" and f"finished successfully at time {stop:g}" in log:
                return cell(stop, stop, "finished")
            return cell(0.0, stop, "refused", cause=refusal(log))
        failed = r.returncode != 0 or re.search(r"fmi[23]Error|logStatusError|simulate failed|FMI call failed", log)
        if out.is_file() and not failed:
            with open(out) as f:
                rows = [row for row in csv.reader(f) if row]
            reached = float(rows[-1][0]) if len(rows) > 1 else 0.0
            if reached >= stop * (1 - 1e-9):
                return cell(reached, stop, "finished")
        return cell(0.0, stop, "refused", cause=refusal(log))


def refusal(log):
    m = re.search(r"(the largest step this controller serves is [0-9.]+ s)", log)
    return m.group(1) if m else log.strip().splitlines()[-1][:300] if log.strip() else "no message"


# ----------------------------------------------------------------------------------- running
def run_cell(key, variant, stop):
    """One cell by its key (as `--cell` runs it)."""
    loop = re.fullmatch(r"fmpy-([23])-(gauss-seidel|jacobi)", key)
    if loop:
        return fmpy_loop(int(loop.group(1)), loop.group(2), variant, stop)
    me = re.fullmatch(r"fmpy-me-([23])", key)
    if me:
        return fmpy_loop(int(me.group(1)), "gauss-seidel", variant, stop, plant_interface="me",
                         relative_tolerance=1e-8)
    if key == "omsimulator-me-ssp":
        return omsimulator_me_ssp(variant, stop)
    if key.startswith("fmu-cosim:"):
        _, target, version = key.split(":")
        return native(variant, stop, target, int(version))
    if key == "fmpy-ssp":
        return fmpy_ssp(variant, stop)
    if key == "libcosim-ssp":
        return libcosim_ssp(variant, stop)
    if key == "omsimulator-ssp":
        return omsimulator_ssp(variant, stop)
    if key.startswith("container-"):
        return container(key.split("-", 1)[1], variant, stop)
    if key.startswith("alone:"):
        _, engine, version, model, interface, step = key.split(":")
        return alone(engine, version, model, interface, float(step), stop)
    raise SystemExit(f"no cell {key!r}")


def in_process_of_its_own(key, variant, stop):
    """A cell in a Python process of its own, with a time limit: a crash or a hang is a cell."""
    cmd = [sys.executable, str(Path(__file__).resolve()), "--cell", key, variant, "--stop", str(stop)]
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=CELL_TIMEOUT)
    except subprocess.TimeoutExpired:
        return cell(math.nan, stop, "hung", cause=f"no answer within {CELL_TIMEOUT} s")
    lines = [line for line in r.stdout.splitlines() if line.startswith("{")]
    if r.returncode != 0 or not lines:
        return cell(math.nan, stop, "crashed", cause=f"exit {r.returncode}: {(r.stderr or r.stdout)[-400:]}")
    c = json.loads(lines[-1])
    if c["status"] == "stopped" and not c["cause"].startswith("Discard at"):
        # an engine that logs the FMU's messages itself (libcosim)
        log = r.stdout + r.stderr
        c["cause"] = stop_cause(log) if "the control law failed" in log else c["cause"]
    return c


def all_cells(stop, jobs):
    names = list(variants())
    keys = [(k, v) for k, _, _ in LOOP_ROWS for v in names]
    for engine, _ in ALONE_ENGINES:
        for version in ("2.0", "3.0"):
            for model in ("FlexibleJointPlant", "FlexibleJointController"):
                for interface, step in ALONE_RUNS:
                    if interface == "cs" or model == "FlexibleJointPlant":
                        keys.append((alone_key(engine, version, model, interface, step), "-"))
    with ThreadPoolExecutor(jobs) as pool:
        results = list(pool.map(lambda kv: in_process_of_its_own(kv[0], kv[1], stop), keys))
    return {f"{k}|{v}": r for (k, v), r in zip(keys, results)}


def alone_key(engine, version, model, interface, step):
    return f"alone:{engine}:{version}:{model}:{interface}:{step}"


def text_of(c):
    """A cell as the README writes it."""
    if c["status"] == "finished":
        m = c["figures"]
        rms = f"{m['rms1']:.4f} / {m['rms2']:.4f} rad"
        if yardstick.within(m, 1.0):
            verdict = "within the bars"
        elif yardstick.within(m, 2.0):
            verdict = "within twice the bars"
        else:
            verdict = yardstick.verdict(m, 2.0).replace("**no**: ", "outside twice the bars: ")
        return f"{c['reached']:g} s; RMS {rms}; {verdict}"
    note = f" ({c['note']})" if c["note"] else ""
    if c["status"] == "stopped":
        return f"stopped: {c['cause']}{note}"
    return f"**{c['status']}**: {c['cause']}"


def tables(cells, stop):
    names = list(variants())
    loop = [f"| engine | FMI | {' | '.join(names)} |", "|---|---|" + "---|" * len(names)]
    for key, label, version in LOOP_ROWS:
        loop.append(f"| {label} | {version} | " + " | ".join(text_of(cells[f"{key}|{v}"]) for v in names) + " |")
    alone_lines = ["| engine | FMI | FMU | Co-Simulation, 1 ms steps | Co-Simulation, 5 ms steps "
                   "| Model Exchange, the engine's solver |", "|---|---|---|---|---|---|"]
    for engine, label in ALONE_ENGINES:
        for version in ("2.0", "3.0"):
            for model in ("FlexibleJointPlant", "FlexibleJointController"):
                parts = []
                for interface, step in ALONE_RUNS:
                    key = alone_key(engine, version, model, interface, step) + "|-"
                    if key not in cells:
                        parts.append("— (Co-Simulation only)")
                        continue
                    c = cells[key]
                    parts.append(f"reached {c['reached']:g} s" if c["status"] == "finished"
                                 else f"refused: {c['cause']}" if c["status"] == "refused"
                                 else f"— ({c['cause']})" if c["status"] == "unsupported" else text_of(c))
                alone_lines.append(f"| {label} | {version} | {model} | {' | '.join(parts)} |")
    return "\n".join(loop), "\n".join(alone_lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stop", type=float, default=40.0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--cell", nargs=2, metavar=("KEY", "VARIANT"))
    ap.add_argument("--json", type=Path, default=REPO / "out" / "interop.json")
    ap.add_argument("--write", action="store_true")
    args = ap.parse_args()
    if args.cell:
        print(json.dumps(run_cell(args.cell[0], args.cell[1], args.stop)))
        return
    cells = all_cells(args.stop, args.jobs)
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps({"stop": args.stop, "cells": cells}, indent=1))
    loop, alone_table = tables(cells, args.stop)
    print(loop, alone_table, sep="\n\n")
    if args.write:
        from blocks import write_block

        write_block(REPO / "README.md", "interop", loop)
        write_block(REPO / "README.md", "interop-alone", alone_table)


if __name__ == "__main__":
    main()
