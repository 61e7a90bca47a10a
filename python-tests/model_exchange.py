"""A Model Exchange master for the plant FMU (both FMI versions) with fmpy's own solvers: the
calls fmpy's simulate_fmu makes for a Model Exchange FMU (fmpy/simulation.py, simulateME), with
the master's inputs held over each communication step and changed at an event, so that the plant
can sit in a loop with a Co-Simulation controller.

`Plant(path)` instantiates `dist/FlexibleJointPlant.fmu` (or `dist/fmi3/...`) for Model
Exchange; `initialize` leaves Initialization Mode, runs the initial event iteration and enters
Continuous-Time Mode; `set_inputs` changes inputs at an event; `advance(t)` integrates to `t`
with fmpy's CVode (BDF, rtol and atol = rtol x nominal, as simulate_fmu sets them) or with
forward Euler at a fixed step, entering Event Mode at every time event (the noise samples, the
payload edges), state event (the event indicators) and step event.
"""

from __future__ import annotations

import math
import shutil
from ctypes import c_double, cast, POINTER
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model
from fmpy.fmi3 import FMU3Model

import fmusim


def isclose(a, b):
    return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12)


class _NoInput:
    """fmpy's solvers call `input.apply(t)`: the inputs here are set by the master."""

    def apply(self, *args, **kwargs):
        pass


class _ContinuousInput:
    """A continuous input u(t) = `function(t)` (a pair), set on the FMU (fmiSetReal in
    Continuous-Time Mode, as the standard allows for continuous inputs) at every time the solver
    evaluates."""

    def __init__(self, plant, function):
        self.plant, self.function = plant, function

    def apply(self, t, *args, **kwargs):
        self.plant._set(dict(zip(("u1", "u2"), self.function(t))))


class _Euler:
    """Forward Euler at a fixed step `h` with fmpy's ForwardEuler (one of its steps per `h`)."""

    def __init__(self, solver, h):
        self.solver, self.h = solver, h

    def step(self, t, t_next):
        while not isclose(t, t_next):
            t_end = min(t + self.h, t_next)
            if isclose(t_end, t_next):
                t_end = t_next
            event, roots, t = self.solver.step(t, t_end)
            if event:
                return event, roots, t
        return False, None, t_next

    def reset(self, time):
        self.solver.reset(time)


def _with_input(solver_class):
    """fmpy's CVodeSolver evaluating the derivatives with the input of their time (fmpy's own
    applies the input in the root function only)."""

    class WithInput(solver_class):
        def f(self, t, y, ydot, user_data):
            self.set_time(t)
            self.input.apply(t)
            return super().f(t, y, ydot, user_data)

    return WithInput


class Plant:
    """One Model Exchange instance of the plant FMU, `version` 2 or 3 (`messages` collects the
    log as (status, category, text))."""

    def __init__(self, path, instance_name="plant", logging_on=False, solver="CVode",
                 relative_tolerance=1e-10, euler_step=1e-4, input_function=None):
        self.path = Path(path)
        self.md = read_model_description(str(self.path))
        self.version = 3 if self.md.fmiVersion.startswith("3") else 2
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.unzip_dir = extract(str(self.path))
        self.messages: list[tuple[int, str, str]] = []
        self.solver_name, self.rtol, self.euler_step = solver, relative_tolerance, euler_step
        # A continuous input u(t), set at every evaluation; None: inputs held, set by the master.
        self.input_function = input_function
        self.events = {"time": 0, "state": 0, "step": 0, "input": 0}
        identifier = self.md.modelExchange.modelIdentifier
        if self.version == 2:
            self.env_id = fmusim._NEXT_ID[0]
            fmusim._NEXT_ID[0] += 1
            fmusim._MESSAGES[self.env_id] = self.messages
            self.callbacks = fmusim._callbacks(self.env_id)
            self.fmu = FMU2Model(guid=self.md.guid, unzipDirectory=self.unzip_dir,
                                 modelIdentifier=identifier, instanceName=instance_name)
            self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
        else:
            self.env_id = None

            def log(_env, status, category, message):
                self.messages.append((status, (category or b"").decode(), message.decode()))

            self._log = log
            self.fmu = FMU3Model(guid=self.md.guid, unzipDirectory=self.unzip_dir,
                                 modelIdentifier=identifier, instanceName=instance_name)
            self.fmu.instantiate(loggingOn=True, logMessage=log)
        self.time = 0.0
        self.next_event = None

    # -- values -----------------------------------------------------------------------------
    def _set(self, values):
        vrs = [self.vr[n] for n in values]
        reals = [float(v) for v in values.values()]
        (self.fmu.setReal if self.version == 2 else self.fmu.setFloat64)(vrs, reals)

    def set_parameters(self, **values):
        for name, value in values.items():
            var = next(v for v in self.md.modelVariables if v.name == name)
            kind = var.type
            if kind in ("Real", "Float64"):
                self._set({name: value})
            elif kind in ("Integer", "Int32"):
                (self.fmu.setInteger if self.version == 2 else self.fmu.setInt32)([var.valueReference], [int(value)])
            else:
                self.fmu.setBoolean([var.valueReference], [bool(value)])

    def get(self, *names):
        vrs = [self.vr[n] for n in names]
        return (self.fmu.getReal if self.version == 2 else self.fmu.getFloat64)(vrs)

    # -- the run ----------------------------------------------------------------------------
    def initialize(self, start_time=0.0, stop_time=None, inputs=None, **parameters):
        """Initialization Mode with `parameters` and `inputs`, the initial event iteration, and
        Continuous-Time Mode with the solver set up."""
        if self.version == 2:
            self.fmu.setupExperiment(startTime=start_time, stopTime=stop_time)
            self.set_parameters(**parameters)
            self.fmu.enterInitializationMode()
        else:
            self.set_parameters(**parameters)
            self.fmu.enterInitializationMode(startTime=start_time, stopTime=stop_time)
        if inputs:
            self._set(inputs)
        self.fmu.exitInitializationMode()
        self.time = start_time
        self._update()
        self.fmu.enterContinuousTimeMode()
        self._make_solver()

    def _update(self):
        """The event iteration: the discrete states until they need no further update."""
        while True:
            if self.version == 2:
                need, terminate, _, _, defined, t = self.fmu.newDiscreteStates()
            else:
                need, terminate, _, _, defined, t = self.fmu.updateDiscreteStates()
            assert not terminate, "the plant never asks to terminate"
            self.next_event = t if defined else None
            if not need:
                return

    def _make_solver(self):
        from fmpy.simulation import ForwardEuler
        from fmpy.sundials import CVodeSolver

        nx = len(self.md.derivatives)
        nz = self.md.numberOfEventIndicators
        get_dx = self.fmu.getDerivatives if self.version == 2 else self.fmu.getContinuousStateDerivatives
        args = dict(nx=nx, nz=nz, get_x=self.fmu.getContinuousStates, set_x=self.fmu.setContinuousStates,
                    get_dx=get_dx, get_z=self.fmu.getEventIndicators, input=_NoInput())
        if self.input_function is not None:
            args["input"] = _ContinuousInput(self, self.input_function)
        if self.solver_name == "CVode":
            kind = CVodeSolver if self.input_function is None else _with_input(CVodeSolver)
            self.solver = kind(get_nominals=self.fmu.getNominalsOfContinuousStates, set_time=self.fmu.setTime,
                               startTime=self.time, relativeTolerance=self.rtol, maxStep=0.01,
                               maxNumSteps=100000, **args)
        else:
            self.solver = _Euler(ForwardEuler(**args), self.euler_step)

    def event(self, inputs=None, kind="input"):
        """Event Mode at the present time: `inputs` set there, the discrete states updated,
        Continuous-Time Mode again and the solver restarted."""
        self.events[kind] += 1
        self.fmu.enterEventMode()
        if inputs:
            self._set(inputs)
        self._update()
        self.fmu.enterContinuousTimeMode()
        self.solver.reset(self.time)

    def set_inputs(self, **inputs):
        """A change of the inputs at the present time (an event)."""
        self.event(inputs)

    def advance(self, t_end):
        """Integrates from the present time to `t_end`, the inputs held, with every time, state
        and step event on the way."""
        while not isclose(self.time, t_end) and self.time < t_end:
            t_next = t_end
            if self.next_event is not None and self.next_event < t_next and not isclose(self.next_event, t_next):
                t_next = self.next_event
            state_event, _, t = self.solver.step(self.time, t_next)
            self.time = t_next if isclose(t, t_next) else t
            self.fmu.setTime(self.time)
            if self.input_function is not None:
                self._set(dict(zip(("u1", "u2"), self.input_function(self.time))))
            step_event, terminate = self.fmu.completedIntegratorStep()
            assert not terminate
            time_event = self.next_event is not None and (isclose(self.time, self.next_event) or self.time > self.next_event)
            if state_event or time_event or step_event:
                self.event(kind="state" if state_event else "time" if time_event else "step")

    def errors(self):
        return [m for m in self.messages if m[0] >= 3]

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        if self.env_id is not None:
            fmusim._MESSAGES.pop(self.env_id, None)
        shutil.rmtree(self.unzip_dir, ignore_errors=True)


class Slave:
    """[`Plant`] with the interface of fmusim.Slave (set, get, initialize, do_step, free), so that
    closed_loop.simulate runs it in the loop: a set of u is an event at the present time, a
    step from t to t + h is an integration with u held."""

    def __init__(self, path, instance_name="plant", **kw):
        self.plant = Plant(path, instance_name=instance_name, **kw)
        self.md, self.vr, self.messages = self.plant.md, self.plant.vr, self.plant.messages
        self.version = self.plant.version
        self.started = False
        self.pending = {}

    def initialize(self, start_time=0.0, stop_time=None, **parameters):
        self.parameters = (start_time, stop_time, parameters)

    def _start(self):
        if not self.started:
            start_time, stop_time, parameters = self.parameters
            self.plant.initialize(start_time, stop_time, inputs=self.pending, **parameters)
            self.pending, self.started = {}, True

    def set(self, **values):
        if not self.started:
            self.pending.update(values)
            return
        self.plant.set_inputs(**values)

    def get(self, *names):
        self._start()
        return self.plant.get(*names)

    def do_step(self, t, h):
        self._start()
        assert isclose(self.plant.time, t), (self.plant.time, t)
        self.plant.advance(t + h)

    def get_integer(self, vrs):
        return self.plant.fmu.getInteger(vrs) if self.version == 2 else self.plant.fmu.getInt32(vrs)

    def free(self):
        self.plant.free()


def held_input(t):
    """The open-loop input of the agreement tests: u1, u2 changed every millisecond (held in
    between), crossing the deadzone's corners and both edges of the backlash gap, with steps
    and reversals."""
    u1 = 0.9 * math.sin(2.1 * t) + 0.3 * math.sin(17.0 * t) + 0.15 * math.copysign(1.0, math.sin(5.0 * t))
    u2 = -0.6 * math.sin(1.3 * t + 0.4) + 0.25 * math.sin(23.0 * t)
    return u1, u2


def open_loop_me(path, stop, h=0.001, inputs=held_input, outputs=("theta1", "theta2"), **kw):
    """The plant as Model Exchange under `inputs` held over steps of `h`: the outputs at the
    points k h, and the plant (freed)."""
    parameters = kw.pop("parameters", {})
    plant = Plant(path, **kw)
    rows = []
    try:
        n = round(stop / h)
        plant.initialize(stop_time=stop, inputs=dict(zip(("u1", "u2"), inputs(0.0))), **parameters)
        rows.append(plant.get(*outputs))
        for k in range(1, n + 1):
            plant.advance(k * h)
            plant.set_inputs(**dict(zip(("u1", "u2"), inputs(k * h))))
            rows.append(plant.get(*outputs))
    finally:
        plant.free()
    return np.array(rows), plant


def open_loop_cs(path, stop, h=0.001, inputs=held_input, outputs=("theta1", "theta2"), parameters=None):
    """The plant as Co-Simulation (fmpy FMU2Slave or FMU3Slave, steps of `h`) under the same
    held inputs: the outputs at the points k h."""
    version = 3 if "fmi3" in str(path) else 2
    slave = (fmusim.Slave if version == 2 else fmusim.Slave3)(path, instance_name="plant")
    rows = []
    try:
        slave.initialize(stop_time=stop, **(parameters or {}))
        n = round(stop / h)
        for k in range(n + 1):
            slave.set(**dict(zip(("u1", "u2"), inputs(k * h))))
            rows.append(slave.get(*outputs))
            if k < n:
                slave.do_step(k * h, h)
    finally:
        slave.free()
    return np.array(rows)
