"""What a sweep is made of, and what its workers run: the spec (a TOML file), the stops it
expands to, and the batch function each Dask worker executes.

A worker keeps one BrakeContact instance per process and reuses it for every stop it runs
(fmi2Reset and new start values); the FMU is unpacked once per worker process.
"""

from __future__ import annotations

import dataclasses
import hashlib
import itertools
import json
import os
import pathlib
import re
import tempfile
import time
import tomllib

from abs_controller import AbsController
from braking import peak_slip, roads, simulate_stop
from quarter_car import BrakeHydraulics, QuarterCar
from tire_fmu import TireFMU, preset

# What a stop reports, by name (StopResult properties and fields).
OUTPUTS = ["distance_m", "stop_time_s", "mean_decel_m_s2", "cycles_per_s", "peak_slip", "longest_lock_s",
           "abs_time_s", "dumps"]
# Roads whose friction changes on the way: (first road, second road, distance of the change [m]).
JUMPS = {"dry-to-snow": ("dry", "snow", 15.0), "snow-to-dry": ("snow", "dry", 15.0), "dry-to-wet": ("dry", "wet", 15.0)}
SIMPLE_AXES = {"road", "V0", "preset", "wheel", "step"}
GROUPS = {"controller": AbsController, "car": QuarterCar, "brake": BrakeHydraulics}
REFERENCES = {"locked", "ideal"}
STATE_FIELDS = {"controller": {"pressure_bar", "phase", "dumps", "peak_slip_estimate", "held_s"},
                "car": {"speed_m_s", "distance_m", "accel_m_s2", "transfer_n"}, "brake": {"torque_nm"}}
DEFAULTS = {"road": "dry", "V0": 27.78, "preset": "default", "wheel": "integrated", "step": 1e-3}


class SpecError(ValueError):
    """A spec that cannot be run; the message names the file and the line."""


def _line_of(text, needle):
    for number, line in enumerate(text.splitlines(), 1):
        if re.search(rf'(^|[\s"\[{{,]){re.escape(needle)}("|\s*=|\s*,|\s*\]|$)', line):
            return number
    return 1


def settable(group):
    cls = GROUPS[group]
    return {f.name: f.type for f in dataclasses.fields(cls) if f.name not in STATE_FIELDS[group]}


@dataclasses.dataclass
class Spec:
    name: str
    axes: dict
    outputs: list
    references: list
    heatmap: tuple | None
    path: pathlib.Path

    def stops(self):
        """Every stop: the product of the axes, then the reference stops (locked, ideal) once per
        combination of the road-side axes (road, V0, preset, car.*)."""
        names = list(self.axes)
        stops = [dict(zip(names, values), mode="abs") for values in itertools.product(*self.axes.values())]
        road_side = [n for n in names if n in ("road", "V0", "preset") or n.startswith("car.")]
        for mode in self.references:
            for values in itertools.product(*(self.axes[n] for n in road_side)):
                stops.append(dict(zip(road_side, values), mode=mode))
        for s in stops:
            s["stop_id"] = stop_id(s)
        return stops


def stop_id(stop):
    canonical = json.dumps({k: v for k, v in stop.items() if k != "stop_id"}, sort_keys=True)
    return hashlib.sha1(canonical.encode()).hexdigest()[:16]


def load_spec(path, fmu_path=None):
    """Reads and checks a sweep spec; every refusal names the line."""
    path = pathlib.Path(path)
    text = path.read_text()
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        found = re.search(r"at line (\d+)", str(e))
        line = int(found.group(1)) if found else max(1, len(text.splitlines()))
        raise SpecError(f"{path}:{line}: not valid TOML: {e}") from None

    def fail(needle, why):
        raise SpecError(f"{path}:{_line_of(text, needle)}: {why}")

    for table in data:
        if table not in ("sweep", "axes", "outputs", "references", "plots"):
            fail(table, f"unknown table [{table}]; the tables are [sweep], [axes], [outputs], [references], [plots]")
    name = data.get("sweep", {}).get("name", path.stem)
    axes = data.get("axes", {})
    if not axes:
        fail("axes", "[axes] names no axis")
    known_roads = set(roads(fmu_path)) | set(JUMPS) if fmu_path else None
    for axis, values in axes.items():
        if not isinstance(values, list) or not values:
            fail(axis, f"axis {axis!r} needs a non-empty list of values")
        if "." in axis:
            group, field = axis.split(".", 1)
            if group not in GROUPS:
                fail(axis, f"axis {axis!r}: unknown group {group!r}; groups are {sorted(GROUPS)}")
            if field not in settable(group):
                fail(axis, f"axis {axis!r}: {group} has no parameter {field!r}; it has {sorted(settable(group))}")
            if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
                fail(axis, f"axis {axis!r}: values must be numbers, got {values!r}")
        elif axis not in SIMPLE_AXES:
            fail(axis, f"unknown axis {axis!r}; axes are {sorted(SIMPLE_AXES)} and controller.*, car.*, brake.*")
        elif axis == "road" and known_roads and not set(values) <= known_roads:
            fail(axis, f"unknown road(s) {sorted(set(values) - known_roads)}; roads are {sorted(known_roads)}")
        elif axis == "wheel" and not set(values) <= {"integrated", "exchanged"}:
            fail(axis, "wheel takes 'integrated' or 'exchanged'")
        elif axis in ("V0", "step") and not all(isinstance(v, (int, float)) and v > 0 for v in values):
            fail(axis, f"{axis} values must be positive numbers")
    outputs = data.get("outputs", {}).get("per_stop", OUTPUTS)
    for o in outputs:
        if o not in OUTPUTS:
            fail(o, f"unknown output {o!r}; outputs are {OUTPUTS}")
    references = data.get("references", {}).get("modes", [])
    for r in references:
        if r not in REFERENCES:
            fail(r, f"unknown reference {r!r}; references are {sorted(REFERENCES)}")
    heatmap = data.get("plots", {}).get("heatmap")
    if heatmap is not None:
        if not (isinstance(heatmap, list) and len(heatmap) == 2 and all(a in axes for a in heatmap)):
            fail("heatmap", f"heatmap needs two axes of [axes], got {heatmap!r}")
        heatmap = tuple(heatmap)
    return Spec(name, axes, outputs, references, heatmap, path)


# ---- what a worker runs ----

_WORKER = {}


def _fmu_file(fmu_bytes):
    """The FMU on this worker's disk, written once per worker process."""
    digest = hashlib.sha1(fmu_bytes).hexdigest()[:16]
    path = pathlib.Path(tempfile.gettempdir()) / f"brake-contact-{digest}-{os.getpid()}.fmu"
    if not path.exists():
        path.write_bytes(fmu_bytes)
    return str(path)


def _tire(fmu_path):
    """This process's instance, made once and reset for every stop."""
    tire = _WORKER.get(("tire", fmu_path))
    if tire is None:
        tire = _WORKER[("tire", fmu_path)] = TireFMU(fmu_path, name=f"sweep-{os.getpid()}")
    return tire


def _road(fmu_path, stop):
    values = dict(roads(fmu_path)[JUMPS[stop["road"]][0]] if stop["road"] in JUMPS else roads(fmu_path)[stop["road"]])
    scale_at = None
    if stop["road"] in JUMPS:
        first, second, at = JUMPS[stop["road"]]
        a, b = roads(fmu_path)[first]["friction.scale"], roads(fmu_path)[second]["friction.scale"]
        scale_at = lambda distance: a if distance < at else b  # noqa: E731
    if stop.get("preset", "default") != "default":
        values.update(preset(fmu_path, stop["preset"]))
    return values, scale_at


def _peak(fmu_path, road_values):
    key = ("peak", fmu_path, json.dumps(road_values, sort_keys=True))
    if key not in _WORKER:
        _WORKER[key] = peak_slip(fmu_path, road_values)
    return _WORKER[key]


def run_stop(fmu_path, stop):
    """One stop; a failure of the unit is recorded with its message and the sweep goes on."""
    p = {**DEFAULTS, **stop}
    groups = {g: {k.split(".", 1)[1]: v for k, v in p.items() if k.startswith(g + ".")} for g in GROUPS}
    tire = _tire(fmu_path)
    road_values, scale_at = _road(fmu_path, p)
    row = {**stop, "status": "ok", "message": ""}
    t0, fmu0 = time.perf_counter(), tire.fmu_seconds
    try:
        peak = _peak(fmu_path, road_values) if p["mode"] == "ideal" else None
        result = simulate_stop(fmu_path, road_values, mode=p["mode"], step_s=p["step"], wheel=p["wheel"], peak=peak,
                               start_speed=p["V0"], controller=AbsController(**groups["controller"]),
                               car=QuarterCar(**groups["car"]), brake=BrakeHydraulics(**groups["brake"]), tire=tire,
                               road_scale_at=scale_at)
        for o in OUTPUTS:
            value = getattr(result, o)
            row[o] = float(value() if callable(value) else value)
    except Exception as e:  # noqa: BLE001 - a stop's failure is data, the sweep goes on
        errors = [m for s, _, m in tire.messages[-20:] if s >= 2]  # fmi2Discard and worse
        row.update(status="error", message=f"{type(e).__name__}: {e}; {' | '.join(errors)}"[:2000])
        for o in OUTPUTS:
            row[o] = float("nan")
        _WORKER.pop(("tire", fmu_path), None)  # a fresh instance for the next stop
    tire.messages.clear()
    row["seconds"] = time.perf_counter() - t0
    row["fmu_seconds"] = tire.fmu_seconds - fmu0
    return row


def run_batch(fmu_bytes, stops, kill_marker=None):
    """A batch of stops on one worker. `kill_marker` (tests only): the first worker to reach it
    creates the file and dies mid-batch, as a crashed worker would."""
    fmu_path = _fmu_file(fmu_bytes)
    rows = []
    for k, stop in enumerate(stops):
        if kill_marker and k == len(stops) // 2 and not os.path.exists(kill_marker):
            pathlib.Path(kill_marker).write_text(str(os.getpid()))
            os._exit(3)
        rows.append(run_stop(fmu_path, stop))
    return rows
