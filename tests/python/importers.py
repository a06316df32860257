"""The same BrakeContact runs in three importers: fmpy, libcosim (libcosimpy) and ecos (ecospy).

Each runner takes instances with start values (Integer selectors included), applies inputs
before a step, steps all instances by the same communication step and reads outputs by name.
"""

from __future__ import annotations

import numpy as np

from tire_fmu import TireFMU

STEP_NS = 1_000_000  # 1 ms


def libcosim_step(k):
    """The communication step libcosim hands the FMU: the difference of two converted times."""
    return ((k + 1) * STEP_NS) / 1e9 - (k * STEP_NS) / 1e9


def ecos_step(k):
    """ecos hands the FMU its step size as given."""
    return STEP_NS / 1e9


class FmpyRun:
    """fmpy, stepping as the engine it is compared with does (`step_of`)."""

    name = "fmpy"
    step_of = staticmethod(libcosim_step)

    def __init__(self, fmu_path, instances):
        self.tires = {n: TireFMU(fmu_path, start, name=f"fmpy-{n}") for n, start in instances.items()}
        self.k = 0

    def set(self, instance, inputs):
        self.tires[instance].set_inputs(**inputs)

    def step(self):
        for t in self.tires.values():
            t.step(self.step_of(self.k))
        self.k += 1

    def get(self, instance, names):
        tire = self.tires[instance]
        return [tire.fmu.getInteger([tire.vr(n)])[0] if tire.variables[n].type == "Integer" else tire.get(n)
                for n in names]

    def close(self):
        for t in self.tires.values():
            t.close()


class FmpyAsEcosRun(FmpyRun):
    name = "fmpy (ecos steps)"
    step_of = staticmethod(ecos_step)


class LibcosimRun:
    name = "libcosim"
    reference = FmpyRun

    def __init__(self, fmu_path, instances):
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
        from libcosimpy.CosimManipulator import CosimManipulator
        from libcosimpy.CosimObserver import CosimObserver
        from libcosimpy.CosimSlave import CosimLocalSlave

        log_output_level(CosimLogLevel.WARNING)
        probe = TireFMU(fmu_path, name="libcosim-probe")
        self.variables = probe.variables
        probe.close()
        self.execution = CosimExecution.from_step_size(step_size=STEP_NS)
        self.index = {}
        for n, start in instances.items():
            i = self.execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu_path, instance_name=n))
            self.index[n] = i
            for key, value in start.items():
                v = self.variables[key]
                if v.type == "Integer":
                    assert self.execution.integer_initial_value(i, v.valueReference, int(value)), key
                elif v.type == "Boolean":
                    assert self.execution.boolean_initial_value(i, v.valueReference, bool(value)), key
                else:
                    assert self.execution.real_initial_value(i, v.valueReference, float(value)), key
        self.override = CosimManipulator.create_override()
        self.execution.add_manipulator(manipulator=self.override)
        self.observer = CosimObserver.create_last_value()
        self.execution.add_observer(observer=self.observer)

    def set(self, instance, inputs):
        names = list(inputs)
        self.override.slave_real_values(self.index[instance], [self.variables[n].valueReference for n in names],
                                        [float(inputs[n]) for n in names])

    def step(self):
        assert self.execution.step(), "libcosim step failed"

    def get(self, instance, names):
        reals = [n for n in names if self.variables[n].type == "Real"]
        values = dict(zip(reals, self.observer.last_real_values(self.index[instance],
                                                                [self.variables[n].valueReference for n in reals])))
        ints = [n for n in names if self.variables[n].type == "Integer"]
        if ints:
            values.update(zip(ints, self.observer.last_integer_values(self.index[instance],
                                                                      [self.variables[n].valueReference for n in ints])))
        return [values[n] for n in names]

    def close(self):
        self.execution.stop()


class EcosRun:
    name = "ecos"
    reference = FmpyAsEcosRun

    def __init__(self, fmu_path, instances):
        from ecospy import EcosSimulation, EcosSimulationStructure

        probe = TireFMU(fmu_path, name="ecos-probe")
        self.variables = probe.variables
        probe.close()
        structure = EcosSimulationStructure()
        parameters = {}
        for n, start in instances.items():
            structure.add_model(n, fmu_path)
            for key, value in start.items():
                t = self.variables[key].type
                parameters[f"{n}::{key}"] = int(value) if t == "Integer" else bool(value) if t == "Boolean" else float(value)
        if parameters:
            structure.add_parameter_set("start", parameters)
        self.sim = EcosSimulation(structure=structure, step_size=STEP_NS / 1e9)
        self.sim.init(parameter_set="start" if parameters else None)

    def set(self, instance, inputs):
        for n, value in inputs.items():
            assert self.sim.set_real(f"{instance}::{n}", float(value)) is not False, n

    def step(self):
        self.sim.step()

    def get(self, instance, names):
        return [self.sim.get_integer(f"{instance}::{n}") if self.variables[n].type == "Integer"
                else self.sim.get_real(f"{instance}::{n}") for n in names]

    def close(self):
        self.sim.terminate()
        self.sim.free()


ENGINES = [LibcosimRun, EcosRun]


def run(runner, fmu_path, instances, schedule, steps, outputs):
    """Drives `runner` through `schedule(k) -> {instance: inputs}`; returns {instance: array of
    outputs per step}."""
    r = runner(fmu_path, instances)
    record = {n: [] for n in instances}
    try:
        for k in range(steps):
            for n, inputs in schedule(k).items():
                r.set(n, inputs)
            r.step()
            for n in instances:
                record[n].append(r.get(n, outputs))
    finally:
        r.close()
    return {n: np.array(v, dtype=float) for n, v in record.items()}
