"""A thin, strict wrapper around fmpy's FMU2Slave and FMU3Slave for the tests and the tools/
scripts: the same interface over both versions of the standard.

It loads an FMU with a logger that keeps every message, maps variable names to value
references, and raises fmpy's FMICallException on any status above Warning.
"""

from __future__ import annotations

import os
import shutil
from ctypes import byref
from pathlib import Path

from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.fmi3 import FMU3Slave, fmi3LogMessageCallback
from fmpy.logging import addLoggerProxy

REPO = Path(__file__).resolve().parent.parent
DIST = Path(os.environ.get("FMU_DIST", REPO / "dist"))


# fmpy's native logger proxy (fmpy/logging: addLoggerProxy) keeps ONE global pointer to the
# Python logger registered last, and every FMU that logs through the proxy reaches that one
# logger. So all Slaves share one module-level logger, which lives as long as the process and
# dispatches each message by the componentEnvironment the FMU passes back (a Slave's id). A
# logger that dies while fmpy still points at it crashes the process in fmpy's logMessage.
_MESSAGES: dict[int, list] = {}
_NEXT_ID = [1]


def _dispatch(env, _name, status, category, message):
    box = _MESSAGES.get(env or 0)
    if box is not None:
        box.append((status, category.decode(), message.decode()))


_DISPATCH_LOGGER = fmi2CallbackLoggerTYPE(_dispatch)


def _callbacks(env_id):
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = _DISPATCH_LOGGER
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    callbacks.componentEnvironment = env_id
    addLoggerProxy(byref(callbacks))
    return callbacks


def reset_logger_proxy():
    """Points fmpy's global logger proxy back at the module's logger, which is never freed
    (after a call such as simulate_fmu(logger=...) registered a short-lived one)."""
    _callbacks(0)


def fmu_path(model: str, version: int = 2) -> Path:
    """dist/<model>.fmu (FMI 2.0) or dist/fmi3/<model>.fmu (FMI 3.0)."""
    path = (DIST if version == 2 else DIST / "fmi3") / f"{model}.fmu"
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing: run `cargo run --release -p fmu-pack` first")
    return path


class Slave:
    """One FMI 2.0 instance. `messages` collects (status, category, text) of every log call.
    The methods below `set` are the same for [`Slave3`], so that a test runs on both versions."""

    version = 2
    # The fmpy methods behind the version-neutral accessors below.
    ACCESSORS = {"get_real": "getReal", "set_real": "setReal", "get_integer": "getInteger",
                 "set_integer": "setInteger"}
    NAMES = {"GetReal": "fmi2GetReal", "SetReal": "fmi2SetReal", "GetInteger": "fmi2GetInteger",
             "SetInteger": "fmi2SetInteger", "DoStep": "fmi2DoStep", "SetDebugLogging": "fmi2SetDebugLogging"}

    def __init__(self, path, instance_name="instance", logging_on=False, unzip_dir=None):
        self._open(path, unzip_dir)
        self.env_id = _NEXT_ID[0]
        _NEXT_ID[0] += 1
        _MESSAGES[self.env_id] = self.messages
        self.callbacks = _callbacks(self.env_id)
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzip_dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
        self.time = 0.0

    # -- set-up ---------------------------------------------------------------------------
    def _open(self, path, unzip_dir):
        """The model description, the variables by name, the unzipped FMU, an empty log."""
        self.path = Path(path)
        self.md = read_model_description(str(self.path))
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.own_dir = unzip_dir is None
        self.unzip_dir = unzip_dir or extract(str(self.path))
        self.messages: list[tuple[int, str, str]] = []

    def set(self, **values):
        """Sets variables by name, choosing setReal/setInteger/setBoolean by type."""
        for name, value in values.items():
            var = self.variables[name]
            if var.type == "Real":
                self.fmu.setReal([var.valueReference], [float(value)])
            elif var.type == "Integer":
                self.fmu.setInteger([var.valueReference], [int(value)])
            elif var.type == "Boolean":
                self.fmu.setBoolean([var.valueReference], [bool(value)])
            else:
                raise TypeError(name)

    def initialize(self, start_time=0.0, stop_time=None, **parameters):
        self.fmu.setupExperiment(startTime=start_time, stopTime=stop_time)
        self.set(**parameters)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.time = start_time

    # -- stepping ---------------------------------------------------------------------------
    def get(self, *names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def step(self, h):
        self.do_step(self.time, h)
        self.time += h

    def do_step(self, t, h):
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def errors(self):
        return [m for m in self.messages if m[0] >= 3]

    # -- the same calls in either version -----------------------------------------------------
    def name(self, function):
        """The standard's name of `function` ("GetReal" -> fmi2GetReal or fmi3GetFloat64)."""
        return self.NAMES[function]

    def get_real(self, vrs):
        return getattr(self.fmu, self.ACCESSORS["get_real"])(vrs)

    def set_real(self, vrs, values):
        getattr(self.fmu, self.ACCESSORS["set_real"])(vrs, values)

    def get_integer(self, vrs):
        return getattr(self.fmu, self.ACCESSORS["get_integer"])(vrs)

    def set_integer(self, vrs, values):
        getattr(self.fmu, self.ACCESSORS["set_integer"])(vrs, values)

    def setup(self, start_time=0.0, stop_time=None):
        """The experiment's times and initialization mode."""
        self.fmu.setupExperiment(startTime=start_time, stopTime=stop_time)
        self.fmu.enterInitializationMode()

    def save_state(self):
        """The FMU state, serialized."""
        return self.fmu.serializeFMUstate(self.fmu.getFMUstate())

    def restore_state(self, blob):
        self.fmu.setFMUstate(self.fmu.deSerializeFMUstate(blob))

    def free(self):
        self.fmu.freeInstance()
        _MESSAGES.pop(self.env_id, None)
        if self.own_dir:
            shutil.rmtree(self.unzip_dir, ignore_errors=True)


class Slave3(Slave):
    """One FMI 3.0 instance, with the interface of [`Slave`]. FMI 3.0 calls the logger only
    with logging on (2.3: "If loggingOn == fmi3False ... the logMessage callback function is
    not called"), so the instance is created with `loggingOn=True` unless told otherwise; each
    instance has its own callback (fmpy passes no instance environment in 3.0)."""

    version = 3
    ACCESSORS = {"get_real": "getFloat64", "set_real": "setFloat64", "get_integer": "getInt32",
                 "set_integer": "setInt32"}
    TYPES = {"Float64": "Real", "Int32": "Integer", "Boolean": "Boolean"}
    NAMES = {"GetReal": "fmi3GetFloat64", "SetReal": "fmi3SetFloat64", "GetInteger": "fmi3GetInt32",
             "SetInteger": "fmi3SetInt32", "DoStep": "fmi3DoStep", "SetDebugLogging": "fmi3SetDebugLogging"}

    def __init__(self, path, instance_name="instance", logging_on=True, unzip_dir=None):
        self._open(path, unzip_dir)
        self.env_id = None

        def log(_env, status, category, message):
            self.messages.append((status, (category or b"").decode(), message.decode()))

        self._log = log
        self.fmu = FMU3Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzip_dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.fmu.instantiate(loggingOn=logging_on, logMessage=log)
        self.time = 0.0

    def set(self, **values):
        for name, value in values.items():
            var = self.variables[name]
            kind = self.TYPES.get(var.type)
            if kind == "Real":
                self.fmu.setFloat64([var.valueReference], [float(value)])
            elif kind == "Integer":
                self.fmu.setInt32([var.valueReference], [int(value)])
            elif kind == "Boolean":
                self.fmu.setBoolean([var.valueReference], [bool(value)])
            else:
                raise TypeError(name)

    def initialize(self, start_time=0.0, stop_time=None, **parameters):
        self.set(**parameters)
        self.fmu.enterInitializationMode(startTime=start_time, stopTime=stop_time)
        self.fmu.exitInitializationMode()
        self.time = start_time

    def get(self, *names):
        return self.fmu.getFloat64([self.vr[n] for n in names])

    def do_step(self, t, h):
        return self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def setup(self, start_time=0.0, stop_time=None):
        self.fmu.enterInitializationMode(startTime=start_time, stopTime=stop_time)

    def save_state(self):
        return self.fmu.serializeFMUState(self.fmu.getFMUState())

    def restore_state(self, blob):
        self.fmu.setFMUState(self.fmu.deserializeFMUState(blob))

    def free(self):
        self.fmu.freeInstance()
        if self.own_dir:
            shutil.rmtree(self.unzip_dir, ignore_errors=True)


def slave(model, version=2, **kw):
    """A [`Slave`] (FMI 2.0) or [`Slave3`] (FMI 3.0) of dist's `model`."""
    return (Slave if version == 2 else Slave3)(fmu_path(model, version), **kw)



def expect(status, call, *args):
    """`call(*args)` must raise fmpy's FMICallException with `status`."""
    import pytest
    from fmpy.fmi1 import FMICallException
    with pytest.raises(FMICallException) as e:
        call(*args)
    assert e.value.status == status, e.value


def last_error(s):
    """The text of the last error or warning `s` logged; there must be one."""
    errors = s.errors()
    assert errors, "a refused call must log why"
    return errors[-1][2]
