"""A small convenience layer over fmpy's FMU2Slave for BrakeContact.fmu.

Variables are addressed by their model-description names; the FMU runs through its C ABI
exactly as in any other fmpy program. Used by the demo and the tests.
"""

from __future__ import annotations

import ctypes
import functools
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2StepFinishedTYPE,
)

_LOGGER_TYPE = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p)


@functools.lru_cache(maxsize=None)
def _unpacked(fmu_path: str):
    return read_model_description(fmu_path), extract(fmu_path)


class TireFMU:
    """One BrakeContact instance, initialised with the given start values."""

    def __init__(self, fmu_path, start_values=None, name="tire", logging_on=False, start_time=0.0, stop_time=None):
        self.model_description, self.unzip_dir = _unpacked(str(fmu_path))
        self.variables = {v.name: v for v in self.model_description.modelVariables}
        self.messages: list[tuple[int, str, str]] = []

        def log(_env, _instance, status, category, message_format, message):
            # BrakeContact always logs as (…, "%s", message); on x86-64 the first variadic
            # argument arrives like a sixth parameter.
            text = message if message_format == b"%s" else message_format
            self.messages.append((status, category.decode(), text.decode(errors="replace")))

        # Keep the ctypes callbacks alive as long as the instance. fmpy's own logger proxy
        # would route every instance's messages to the last one registered.
        self._logger = _LOGGER_TYPE(log)
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = ctypes.cast(self._logger, fmi2CallbackLoggerTYPE)
        self._callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(0)
        self._callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(0)
        self._callbacks.stepFinished = fmi2StepFinishedTYPE(0)

        self.fmu = FMU2Slave(
            guid=self.model_description.guid,
            unzipDirectory=self.unzip_dir,
            modelIdentifier=self.model_description.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate(callbacks=self._callbacks, loggingOn=logging_on)
        self.fmu.setupExperiment(startTime=start_time, stopTime=stop_time)
        for key, value in (start_values or {}).items():
            self.set(key, value)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.time = start_time
        # Time spent inside the FMU's set/get/step calls [s], for profiling a caller.
        self.fmu_seconds = 0.0

    def restart(self, start_values=None):
        """fmi2Reset, new start values, initialization: a fresh experiment on this instance."""
        self.fmu.reset()
        self.fmu.setupExperiment(startTime=0.0)
        for key, value in (start_values or {}).items():
            self.set(key, value)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.time = 0.0

    def vr(self, name):
        return self.variables[name].valueReference

    def set(self, name, value):
        v = self.variables[name]
        if v.type == "Real":
            self.fmu.setReal([v.valueReference], [float(value)])
        elif v.type == "Integer":
            self.fmu.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            self.fmu.setBoolean([v.valueReference], [bool(value)])
        else:
            raise TypeError(f"{name} is a {v.type}")

    def set_inputs(self, **inputs):
        names = list(inputs)
        refs, values = [self.vr(n) for n in names], [float(inputs[n]) for n in names]
        t0 = time.perf_counter()
        self.fmu.setReal(refs, values)
        self.fmu_seconds += time.perf_counter() - t0

    def get(self, *names):
        refs = [self.vr(n) for n in names]
        t0 = time.perf_counter()
        values = self.fmu.getReal(refs)
        self.fmu_seconds += time.perf_counter() - t0
        return values[0] if len(names) == 1 else values

    def step(self, h):
        """One fmi2DoStep; returns its status (0 ok, 1 warning; fmpy raises on errors)."""
        # The raw call: FMU2Slave.doStep drops the status that fmpy checked.
        t0 = time.perf_counter()
        status = self.fmu.fmi2DoStep(self.fmu.component, self.time, h, 1)
        self.fmu_seconds += time.perf_counter() - t0
        self.time += h
        return status

    def save(self):
        """fmi2GetFMUstate, with the time: a point to come back to (after an fmi2Error, say)."""
        return self.fmu.getFMUstate(), self.time

    def restore(self, saved):
        """fmi2SetFMUstate of what save() returned; the state stays valid for more restores."""
        state, self.time = saved
        self.fmu.setFMUstate(state)

    def forget(self, saved):
        self.fmu.freeFMUstate(saved[0])

    def close(self):
        """fmi2Terminate, then fmi2FreeInstance even when Terminate fails (it is illegal in the
        error state)."""
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        try:
            self.close()
        except Exception:
            if exc[0] is None:
                raise
        return False


def selector_values(fmu_path, variable):
    """The values an Integer selector takes, {name: value}, as its description lists them
    (`…; values: 1 = rigidRotation (…); 2 = constantSpeed (…)`)."""
    md, _ = _unpacked(str(fmu_path))
    v = next(v for v in md.modelVariables if v.name == variable)
    _, listed = v.description.split("; values: ", 1)
    values = {}
    for entry in listed.split("; "):
        number, rest = entry.split(" = ", 1)
        values[rest.split(" (", 1)[0]] = int(number)
    return values


def selector(fmu_path, variable, item):
    """The integer of one selector value: selector(fmu, "wheel.mode", "integrated") == 2."""
    return selector_values(fmu_path, variable)[item]


def read_listing(path):
    """A parameter listing (`name = value` lines, `#` comments), as `cargo xtask fit` and
    `cargo xtask fit-friction` write NAME.txt, as start values."""
    values = {}
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                key, value = (part.strip() for part in line.split("=", 1))
                values[key] = float(value)
    return values


def preset(fmu_path, name):
    """A tire preset shipped in the FMU's resources/ (`name = value` lines) as start values."""
    _, unzip_dir = _unpacked(str(fmu_path))
    return read_listing(f"{unzip_dir}/resources/{name}.txt")
