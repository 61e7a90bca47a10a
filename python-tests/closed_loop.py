"""The closed loop of FlexibleJointPlant.fmu and FlexibleJointController.fmu, co-simulated with
fmpy FMU2Slave, and its figures of merit.

Master order at each communication point t_k, `order="gauss-seidel"` (the default): read y_k
from the plant, set it on the controller, read u_k, set it on the plant, then step both from t_k
to t_k + h. `order="jacobi"`: read y_k and u_k, then set both, then step both (what a parallel
master such as libcosim does). The steps are fixed (`step`) or drawn anew for each step
(`steps=(low, high, seed)`, the same draw as `fmu-cosim --step LOW:HIGH --step-seed SEED`).

The figures of merit are the yardstick's (yardstick.py): the errors of the plant's link angles
against the reference the user asked for, computed here from what the controller was given, with
how far the controller's own theta_d strayed from it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

import yardstick
from fmusim import Slave, Slave3, fmu_path

PLANT_OUT = ["theta1", "theta2", "tau1", "tau2", "T1", "T2", "f21", "f22", "payload_scale"]
CTRL_OUT = ["u1", "u2", "theta_d1", "theta_d2"]
OPTIONAL_CTRL_OUT = ["f21_hat", "f22_hat"]


@dataclass
class Run:
    """A run's signals at the communication points. `spec`: what the controller was given about
    its reference (yardstick.reference_spec); `theta_ref1`, `theta_ref2` are added from it, the
    run's y(0) and its command columns `r1`, `r2` (if any) when the run is judged."""
    columns: list[str]
    data: np.ndarray
    messages: list = field(default_factory=list)
    status: str = "finished"
    spec: dict | None = None
    supervisor_actions: int | None = None

    def __getitem__(self, name):
        return self.data[:, self.columns.index(name)]

    def with_reference(self):
        """The run with the user's reference `theta_ref1`, `theta_ref2` (computed, not read)."""
        if "theta_ref1" in self.columns or len(self.data) == 0:
            return self
        spec = self.spec or yardstick.reference_spec(fmu_path("FlexibleJointController"))
        command = (np.column_stack([self["r1"], self["r2"]]) if "r1" in self.columns
                   else np.zeros((len(self.data), 2)))
        ref = yardstick.user_reference(self["time"], [self["theta1"][0], self["theta2"][0]], spec, command)
        return Run(self.columns + ["theta_ref1", "theta_ref2"], np.column_stack([self.data, ref]),
                   self.messages, self.status, spec, self.supervisor_actions)


MASK64 = (1 << 64) - 1


def _splitmix64(z):
    z = (z + 0x9E3779B97F4A7C15) & MASK64
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK64
    return z ^ (z >> 31)


def schedule(stop, step=0.001, steps=None):
    """The communication points and steps: [(t_0, h_0), ..., (t_(n-1), h_(n-1)), (t_n, None)],
    t_n = stop. Fixed: t_k = k h, and when h does not divide `stop` one shorter last step that
    ends at it (the schedule of `fmu-cosim --step`). Random (`steps=(low, high, seed)`): each step uniform in
    [low, high] from SplitMix64 (the project's generator, crates/common/src/rng.rs), the last one
    cut to end at `stop`, t_(k+1) = t_k + h_k: the points of `fmu-cosim --step LOW:HIGH`."""
    if steps is None:
        n = round(stop / step)
        if abs(n * step - stop) <= 1e-9 * max(stop, step):
            return [(k * step, step) for k in range(n)] + [(n * step, None)]
        n = math.floor(stop / step)
        return [(k * step, step) for k in range(n)] + [(n * step, stop - n * step), (stop, None)]
    low, high, seed = steps
    state, t, out = seed, 0.0, []
    while stop - t > 1e-12 * max(stop, 1.0):
        bits = _splitmix64(state)
        state = (state + 0x9E3779B97F4A7C15) & MASK64
        h = min(low + (high - low) * (((bits >> 11) + 1) / 9007199254740992.0), stop - t)
        out.append((t, h))
        t = t + h
    return out + [(t, None)]


def simulate(stop=40.0, step=0.001, plant_params=None, controller_params=None, command=None,
             order="gauss-seidel", steps=None, fmus=None, version=2, plant_interface="cs", **me):
    """Runs the loop; `command(t) -> (r1, r2)` feeds the controller's external command; `fmus`
    = (plant .fmu, controller .fmu) paths instead of dist/; `version` 2 or 3: the FMI 2.0 FMUs
    of dist/ or the FMI 3.0 FMUs of dist/fmi3/; `plant_interface` "me": the plant as Model
    Exchange under fmpy's CVode (`me`: the options of model_exchange.Plant), u held over each
    step and changed at an event."""
    if order not in ("gauss-seidel", "jacobi"):
        raise ValueError(f"order {order!r}: gauss-seidel or jacobi")
    plant_fmu, ctrl_fmu = fmus or (fmu_path("FlexibleJointPlant", version),
                                   fmu_path("FlexibleJointController", version))
    kind = Slave if version == 2 else Slave3
    if plant_interface == "me":
        import model_exchange

        plant = model_exchange.Slave(plant_fmu, instance_name="plant", **me)
    else:
        plant = kind(plant_fmu, instance_name="plant")
    ctrl = kind(ctrl_fmu, instance_name="controller")
    # The controller's reports (its supervisor's actions, status OK) reach run.messages.
    if any(c.name == "logSupervisor" for c in ctrl.md.logCategories):
        ctrl.fmu.setDebugLogging(True, ["logSupervisor"])
    extra = [n for n in OPTIONAL_CTRL_OUT if n in ctrl.vr]
    columns = ["time"] + PLANT_OUT + CTRL_OUT + extra + (["r1", "r2"] if command is not None else [])
    rows = []
    status = "finished"
    actions = None
    points = schedule(stop, step, steps)
    try:
        plant.initialize(stop_time=stop, **(plant_params or {}))
        ctrl.initialize(stop_time=stop, **(controller_params or {}))
        for t, h in points:
            y = plant.get("theta1", "theta2")
            if order == "jacobi":
                c = ctrl.get(*CTRL_OUT, *extra)
            ctrl.set(y1=y[0], y2=y[1])
            r = []
            if command is not None:
                r = list(command(t))
                ctrl.set(r1=r[0], r2=r[1])
            if order == "gauss-seidel":
                c = ctrl.get(*CTRL_OUT, *extra)
            plant.set(u1=c[0], u2=c[1])
            p = plant.get(*PLANT_OUT)
            rows.append([t] + p + c + r)
            if h is None:
                break
            try:
                ctrl.do_step(t, h)
                plant.do_step(t, h)
            except Exception as e:  # a failed step ends the run; the outputs so far are finite
                why = [m[2] for m in plant.messages + ctrl.messages if m[0] >= 2]
                status = f"stopped at t = {t:.3f}: {why[-1] if why else e}"
                break
        if "supervisor_actions" in ctrl.vr:
            actions = int(ctrl.get_integer([ctrl.vr["supervisor_actions"]])[0])
    finally:
        messages = plant.messages + ctrl.messages
        plant.free()
        ctrl.free()
    spec = yardstick.reference_spec(ctrl_fmu, controller_params)
    return Run(columns, np.array(rows), messages, status, spec, actions).with_reference()


def metrics(run: Run, since=None):
    """The figures of merit of yardstick.judge: the errors of the plant's link angles against the
    user's reference, over the run or from `since` on; `reference_stray1/2` how far the
    controller's theta_d strayed from it; `within_bars`, `within_2x_bars` the verdicts."""
    run = run.with_reference()
    u_max = (run.spec or {}).get("u_max", 15.0)
    pair = lambda name: np.column_stack([run[f"{name}1"], run[f"{name}2"]])  # noqa: E731
    return yardstick.judge(run["time"], pair("theta"), pair("u"), pair("theta_d"), pair("theta_ref"),
                           u_max=u_max, status=run.status, since=since)


SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
COMPONENTS = ("plant", "controller")


def read_parameter_set(path):
    """The values of an SSP 1.0 parameter set of one FMU (parameters/<component>/*.ssv):
    (component, {name: value}), the component from the folder (`plant` or `controller`), each
    value typed."""
    import xml.etree.ElementTree as ET
    from pathlib import Path

    path = Path(path)
    component = path.parent.name
    if component not in COMPONENTS:
        raise ValueError(f"{path}: a parameter set lives in parameters/plant/ or parameters/controller/")
    return component, parse_parameter_set(path.read_bytes(), path)


def parse_parameter_set(data, where="the parameter set"):
    """{name: typed value} of the text of an SSP 1.0 ssv:ParameterSet."""
    import xml.etree.ElementTree as ET

    root = ET.fromstring(data)
    if root.tag != f"{SSV}ParameterSet":
        raise ValueError(f"{where}: not an SSP 1.0 ssv:ParameterSet")
    values = {}
    for p in root.iter(f"{SSV}Parameter"):
        (typed,) = list(p)
        kind, text = typed.tag[len(SSV):], typed.get("value")
        values[p.get("name")] = {"Real": float, "Integer": int, "Boolean": lambda t: t == "true"}[kind](text)
    return values


SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"


def ssp_variants(ssp):
    """The variants an SSP archive ships: [(name, .ssd file, plant start values, controller start
    values)], the default (SystemStructure.ssd) first; each component's values are its parameter
    bindings applied in order (later sets win)."""
    import xml.etree.ElementTree as ET
    import zipfile

    out = []
    with zipfile.ZipFile(ssp) as z:
        files = [n for n in z.namelist() if n.endswith(".ssd") and "/" not in n]
        files.remove("SystemStructure.ssd")
        for name in ["SystemStructure.ssd"] + files:
            root = ET.fromstring(z.read(name))
            values = {c: {} for c in COMPONENTS}
            for component in root.iter(f"{SSD}Component"):
                for binding in component.iter(f"{SSD}ParameterBinding"):
                    source = binding.get("source")
                    values[component.get("name")].update(parse_parameter_set(z.read(source), source))
            out.append((root.get("name"), name, values["plant"], values["controller"]))
    return out


def load_parameter_sets(paths):
    """Merges parameter sets (parameters/*/*.ssv) into (plant, controller) start values; later
    files win."""
    sets = {c: {} for c in COMPONENTS}
    for path in paths:
        component, values = read_parameter_set(path)
        sets[component].update(values)
    return sets["plant"], sets["controller"]


def sine_then_zero(t):
    """The excursion command of issue 11: 8 sin(2 pi t / 12), -6 sin(2 pi t / 9) rad for 15 s, then 0."""
    if t < 15.0:
        return 8.0 * math.sin(2 * math.pi * t / 12.0), -6.0 * math.sin(2 * math.pi * t / 9.0)
    return 0.0, 0.0
