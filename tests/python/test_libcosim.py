"""The same FMU in a second importer, libcosim (through libcosimpy)."""

import numpy as np
import pytest

from tire_fmu import TireFMU

cosim = pytest.importorskip("libcosimpy")
from libcosimpy.CosimExecution import CosimExecution  # noqa: E402
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level  # noqa: E402
from libcosimpy.CosimManipulator import CosimManipulator  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402
from libcosimpy.CosimSlave import CosimLocalSlave  # noqa: E402

STEP_S = 1e-3
STEP_NS = 1_000_000
STEPS = 200
OUTPUTS = ["Fx", "mu", "slip", "lambda0", "xC", "adhesionFraction", "frictionPower", "contact.tau[21]"]


def inputs_at(k):
    """An ABS-like input history: load transfer, pressure change and a varying spin."""
    t = k * STEP_S
    return {
        "Fz": 3000.0 + 800.0 * np.sin(9.0 * t),
        "pa": 2e5 + 1e4 * np.sin(3.0 * t),
        "V": 40.0 - 8.0 * t,
        "omega": (40.0 - 8.0 * t) / 0.2596 * (0.9 - 0.08 * np.sin(25.0 * t)),
    }


def test_libcosim_run_equals_fmpy_run(fmu_path):
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=int(STEP_S * 1e9))
    index = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu_path, instance_name="tire"))
    override = CosimManipulator.create_override()
    execution.add_manipulator(manipulator=override)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)

    reference = TireFMU(fmu_path, name="fmpy")
    vr = {name: reference.vr(name) for name in OUTPUTS + list(inputs_at(0))}
    forces = []
    for k in range(STEPS):
        inputs = inputs_at(k)
        names = list(inputs)
        override.slave_real_values(index, [vr[n] for n in names], [float(inputs[n]) for n in names])
        assert execution.step(), f"libcosim step {k} failed"
        reference.set_inputs(**inputs)
        # libcosim keeps time in integer nanoseconds and hands the FMU the difference of
        # two converted times: give fmpy the same double.
        reference.step(((k + 1) * STEP_NS) / 1e9 - (k * STEP_NS) / 1e9)
        cosim_values = observer.last_real_values(index, [vr[n] for n in OUTPUTS])
        fmpy_values = reference.get(*OUTPUTS)
        for name, a, b in zip(OUTPUTS, cosim_values, fmpy_values):
            assert a == pytest.approx(b, rel=1e-12, abs=1e-12), f"step {k} {name}: libcosim {a} fmpy {b}"
        forces.append(cosim_values[0])
    reference.close()
    # The run exercised braking, not just free rolling.
    assert min(forces) < -1500.0 and max(forces) > min(forces) + 500.0
