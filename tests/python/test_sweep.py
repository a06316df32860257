"""Parameter sweeps on Dask (scripts/sweep.py): a LocalCluster with two workers gives the same
rows, bit for bit, as a serial run; a rerun computes nothing; a worker killed mid-sweep is
replaced and nothing is lost; a bad spec is refused with its line."""

import importlib
import pathlib
import subprocess
import sys

import dask
import pyarrow.parquet as pq
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

import sweep  # noqa: E402


def tasks():
    """scripts/sweep_tasks.py as loaded now: Dask's upload_file reloads it in this process."""
    return importlib.import_module("sweep_tasks")


def load_spec(path, fmu_path):
    return tasks().load_spec(path, fmu_path)

SMALL = """\
[sweep]
name = "small"

[axes]
road = ["dry", "snow-to-dry"]
V0 = [9.0, 12.0]
"controller.slip_max" = [0.25, 0.4]

[references]
modes = ["locked", "ideal"]

[plots]
heatmap = ["controller.slip_max", "V0"]
"""
TIMING = ["seconds", "fmu_seconds"]


@pytest.fixture(scope="module")
def spec(tmp_path_factory, fmu_path):
    path = tmp_path_factory.mktemp("spec") / "small.toml"
    path.write_text(SMALL)
    return load_spec(path, fmu_path)


@pytest.fixture(scope="module")
def serial(spec, fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("serial")
    table, computed = sweep.run(spec, out, fmu_path, serial=True, progress=False)
    assert computed == len(spec.stops()) == 2 * 2 * 2 + 2 * 2 * 2
    return table.drop(TIMING)


def test_two_workers_give_the_serial_rows_bit_for_bit(spec, serial, fmu_path, tmp_path):
    table, computed = sweep.run(spec, tmp_path, fmu_path, workers=2, progress=False)
    assert computed == len(spec.stops())
    assert table.drop(TIMING).equals(serial)
    rows = serial.to_pylist()
    assert all(r["status"] == "ok" for r in rows), [r["message"] for r in rows if r["status"] != "ok"]
    # Every row carries its axis values, and the stops make sense: ABS and ideal stop shorter
    # than the locked wheel from 12 m/s on a dry road.
    by = {(r["mode"], r["road"], r["V0"], r["controller.slip_max"]): r["distance_m"] for r in rows}
    assert by[("ideal", "dry", 12.0, None)] < by[("locked", "dry", 12.0, None)]
    # Plots and tables are written next to the data.
    best, written = sweep.plots(table, spec, tmp_path)
    for name in written + ["results.parquet", "results.csv"]:
        assert (tmp_path / name).stat().st_size > 0, name
    assert {b["road"] for b in best} == {"dry", "snow-to-dry"}


def test_a_rerun_computes_nothing_new(spec, serial, fmu_path, tmp_path):
    sweep.run(spec, tmp_path, fmu_path, serial=True, progress=False)
    table, computed = sweep.run(spec, tmp_path, fmu_path, workers=2, progress=False)
    assert computed == 0
    assert table.drop(TIMING).equals(serial)


@pytest.mark.parametrize("replica_check", [None, "5ms"])
def test_a_worker_killed_mid_sweep_loses_nothing(spec, serial, fmu_path, tmp_path, replica_check):
    # With the Active Memory Manager dropping replicas every 5 ms, the worker that dies holds the
    # only copy of what it had: a scattered FMU was lost then, and every batch with it.
    marker = tmp_path / "killed"
    interval = {"distributed.scheduler.active-memory-manager.interval": replica_check} if replica_check else {}
    with dask.config.set(interval):
        table, computed = sweep.run(spec, tmp_path / "out", fmu_path, workers=2, kill_marker=str(marker),
                                    progress=False)
    assert marker.exists(), "a worker did die"
    assert computed == len(spec.stops())
    assert table.drop(TIMING).equals(serial)


def test_a_failing_stop_is_recorded_and_the_sweep_goes_on(fmu_path, tmp_path):
    # tread.n is fixed to [4, 2000]: a car of 1e9 kg makes no unit fail, but a negative brake
    # gain gives a torque the unit refuses (Tb >= 0).
    path = tmp_path / "bad_brake.toml"
    path.write_text('[axes]\nroad = ["dry"]\nV0 = [6.0]\n"brake.gain_nm_per_bar" = [-20.0, 20.0]\n')
    table, _ = sweep.run(load_spec(path, fmu_path), tmp_path / "out", fmu_path, serial=True, progress=False)
    rows = {r["brake.gain_nm_per_bar"]: r for r in table.to_pylist()}
    assert rows[20.0]["status"] == "ok"
    assert rows[-20.0]["status"] == "error" and "Tb" in rows[-20.0]["message"], rows[-20.0]["message"]


@pytest.mark.parametrize("text, line, words", [
    ('[axes]\nroad = ["dry"]\nspeed = [1.0]\n', 3, "unknown axis 'speed'"),
    ('[axes]\nroad = ["dry", "ice"]\n', 2, "unknown road(s) ['ice']"),
    ('[axes]\nroad = ["dry"]\n"controller.slip_maxx" = [0.3]\n', 3, "has no parameter 'slip_maxx'"),
    ('[axes]\nroad = ["dry"]\nV0 = []\n', 3, "non-empty list"),
    ('[sweep]\nname = "x"\n\n[axes]\nroad = ["dry"]\n[outputs]\nper_stop = ["distance_m", "fun"]\n', 7, "unknown output 'fun'"),
    ('[axes]\nroad = ["dry" "wet"]\nV0 = [1.0]\n', 2, "not valid TOML"),
    ('[axes]\nroad = ["dry"\n', 2, "not valid TOML"),
])
def test_a_bad_spec_is_refused_with_its_line(tmp_path, fmu_path, text, line, words):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(tasks().SpecError) as e:
        load_spec(path, fmu_path)
    assert f"bad.toml:{line}:" in str(e.value), str(e.value)
    assert words in str(e.value), str(e.value)
    done = subprocess.run([sys.executable, str(ROOT / "scripts" / "sweep.py"), str(path), "--fmu", fmu_path],
                          capture_output=True, text=True)
    assert done.returncode == 2 and words in done.stderr
