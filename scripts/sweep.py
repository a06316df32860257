"""ABS studies at scale: a parameter sweep of braking stops on Dask.

    python scripts/sweep.py SPEC [--out DIR] [--scheduler ADDRESS] [--workers N] [--serial]
                                 [--fmu target/fmu/BrakeContact.fmu]

SPEC is a TOML file (sweeps/abs_tuning.toml is the example; docs/sweeps.md documents the
format). Without --scheduler the sweep starts a LocalCluster with one single-threaded
worker per core; with it, the same sweep goes to an existing cluster (`dask scheduler` and
`dask worker ADDRESS` on the machines). Each worker gets the FMU once and reuses one instance.
Stops go out in batches; results land in DIR/results.parquet and DIR/results.csv, one row per
stop with every axis value, and the plots next to them. A rerun with the same spec and DIR
computes only the stops that are missing.
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import pathlib
import sys
import time

import pyarrow as pa
import pyarrow.parquet as pq

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import sweep_tasks  # noqa: E402
from sweep_tasks import OUTPUTS, SpecError, load_spec, run_batch  # noqa: E402

MODULES = ["tire_fmu.py", "quarter_car.py", "abs_controller.py", "braking.py", "sweep_tasks.py"]
TIMING = ["seconds", "fmu_seconds"]


def read_rows(out):
    """Rows already computed: the consolidated table and every batch part written since."""
    rows = {}
    for f in sorted(out.glob("results.parquet")) + sorted((out / "parts").glob("*.parquet")):
        for r in pq.read_table(f).to_pylist():
            rows[r["stop_id"]] = r
    return rows


def write_table(out, rows, spec):
    axes = list(spec.axes)
    columns = ["stop_id", "mode", *axes, *spec.outputs, "status", "message", *TIMING]
    ordered = sorted(rows, key=lambda r: r["stop_id"])
    table = pa.table({c: [r.get(c) for r in ordered] for c in columns})
    pq.write_table(table, out / "results.parquet")
    with open(out / "results.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in ordered:
            w.writerow([r.get(c) for c in columns])
    return table


def batches(stops, workers):
    """Batches of stops: about eight per worker, so that scheduling stays a small share and the
    load still balances; stops of one road stay together (their reference peak is cached)."""
    size = max(1, min(40, math.ceil(len(stops) / (8 * workers))))
    stops = sorted(stops, key=lambda s: (str(s.get("road")), s["stop_id"]))
    return [stops[i:i + size] for i in range(0, len(stops), size)]


def run(spec, out, fmu_path, scheduler=None, workers=None, serial=False, kill_marker=None, progress=True):
    """Runs the missing stops of `spec` into `out`; returns (table, number computed now)."""
    out.mkdir(parents=True, exist_ok=True)
    (out / "parts").mkdir(exist_ok=True)
    done = read_rows(out)
    todo = [s for s in spec.stops() if s["stop_id"] not in done]
    fmu_bytes = pathlib.Path(fmu_path).read_bytes()
    new_rows = []

    def keep(batch_rows):
        if batch_rows:
            name = f"{batch_rows[0]['stop_id']}-{len(batch_rows)}-{time.time_ns()}.parquet"
            pq.write_table(pa.Table.from_pylist(batch_rows), out / "parts" / name)
            new_rows.extend(batch_rows)

    if todo and serial:
        bar = _progress(len(todo), progress)
        for stop in todo:
            keep(run_batch(fmu_bytes, [stop]))
            bar.update(1)
        bar.close()
    elif todo:
        from dask.distributed import Client, LocalCluster, as_completed

        cluster = None
        if scheduler:
            client = Client(scheduler)
        else:
            cluster = LocalCluster(n_workers=workers or os.cpu_count(), threads_per_worker=1, processes=True,
                                   dashboard_address=None)
            client = Client(cluster)
        try:
            for m in MODULES:
                client.upload_file(str(HERE / m))
            # The FMU as a task, which the scheduler computes again where a dead worker held its
            # only copy. Scattered, it was forgotten there (the Active Memory Manager keeps one
            # replica of scattered data) and every batch was cancelled.
            data = client.submit(bytes, fmu_bytes, pure=False)
            work = batches(todo, len(client.scheduler_info()["workers"]) or 1)
            futures = [client.submit(run_batch, data, b, kill_marker, pure=False, retries=3) for b in work]
            bar = _progress(len(todo), progress)
            for future in as_completed(futures):
                rows = future.result()
                keep(rows)
                bar.update(len(rows))
            bar.close()
        finally:
            client.close()
            if cluster:
                cluster.close()
    every = {**done, **{r["stop_id"]: r for r in new_rows}}
    table = write_table(out, every.values(), spec)
    for part in (out / "parts").glob("*.parquet"):
        part.unlink()
    return table, len(new_rows)


def _progress(total, enabled):
    from tqdm import tqdm

    return tqdm(total=total, unit="stop", disable=not enabled, file=sys.stderr)


def plots(table, spec, out):
    """The heatmap of stop distance per road over the spec's two axes, and the best parameter
    set per road against the locked wheel and the ideal reference."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    rows = [r for r in table.to_pylist() if r["status"] == "ok"]
    abs_rows = [r for r in rows if r["mode"] == "abs"]
    road_list = sorted({r.get("road", sweep_tasks.DEFAULTS["road"]) for r in abs_rows})
    written = []
    if spec.heatmap:
        ax_x, ax_y = spec.heatmap
        xs, ys = sorted({r[ax_x] for r in abs_rows}), sorted({r[ax_y] for r in abs_rows})
        fig, axes = plt.subplots(1, len(road_list), figsize=(4.2 * len(road_list), 3.8), squeeze=False)
        for ax, road in zip(axes[0], road_list):
            grid = np.full((len(ys), len(xs)), np.nan)
            for i, y in enumerate(ys):
                for j, x in enumerate(xs):
                    d = [r["distance_m"] for r in abs_rows if r.get("road", "dry") == road and r[ax_x] == x and r[ax_y] == y]
                    grid[i, j] = np.mean(d) if d else np.nan
            im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis_r")
            ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs], fontsize=7)
            ax.set_yticks(range(len(ys)), [f"{y:g}" for y in ys], fontsize=7)
            ax.set_xlabel(ax_x, fontsize=8)
            ax.set_ylabel(ax_y, fontsize=8)
            ax.set_title(f"{road}: mean stop distance [m]", fontsize=9)
            fig.colorbar(im, ax=ax)
        fig.tight_layout()
        fig.savefig(out / "heatmap_distance.png", dpi=100)
        plt.close(fig)
        written.append("heatmap_distance.png")
    # Best controller/brake parameter set per road (mean over the road-side axes).
    tuning = [a for a in spec.axes if a.startswith(("controller.", "brake.")) or a in ("wheel", "step")]
    best = []
    for road in road_list:
        on_road = [r for r in abs_rows if r.get("road", "dry") == road]
        sets = {}
        for r in on_road:
            sets.setdefault(tuple(r[a] for a in tuning), []).append(r["distance_m"])
        key, distances = min(sets.items(), key=lambda kv: (np.mean(kv[1]), kv[0]))
        ref = {m: [r["distance_m"] for r in rows if r["mode"] == m and r.get("road", "dry") == road] for m in spec.references}
        best.append({"road": road, **dict(zip(tuning, key)), "abs_m": float(np.mean(distances)),
                     **{f"{m}_m": float(np.mean(v)) for m, v in ref.items() if v}})
    with open(out / "best.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(best[0]) if best else ["road"])
        w.writeheader()
        w.writerows(best)
    written.append("best.csv")
    fig, ax = plt.subplots(figsize=(1.8 + 1.6 * len(best), 3.8))
    labels = ["abs"] + [m for m in ("locked", "ideal") if m in spec.references]
    width = 0.8 / len(labels)
    for k, label in enumerate(labels):
        ax.bar([i + k * width for i in range(len(best))], [b.get(f"{label}_m", np.nan) for b in best], width,
               label="best ABS set" if label == "abs" else label)
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(best))], [b["road"] for b in best])
    ax.set_ylabel("stop distance [m]")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    fig.savefig(out / "best_per_road.png", dpi=100)
    plt.close(fig)
    written.append("best_per_road.png")
    return best, written


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("spec")
    parser.add_argument("--out", help="output folder (default out/sweeps/<spec name>)")
    parser.add_argument("--fmu", default=str(HERE.parent / "target" / "fmu" / "BrakeContact.fmu"))
    parser.add_argument("--scheduler", help="address of an existing Dask scheduler, e.g. tcp://10.0.0.5:8786")
    parser.add_argument("--workers", type=int, help="LocalCluster workers (default: one per core)")
    parser.add_argument("--serial", action="store_true", help="run in this process, without Dask")
    parser.add_argument("--kill-marker", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    try:
        spec = load_spec(args.spec, args.fmu)
    except SpecError as e:
        print(f"sweep: {e}", file=sys.stderr)
        return 2
    out = pathlib.Path(args.out or HERE.parent / "out" / "sweeps" / spec.name)
    t0 = time.perf_counter()
    table, computed = run(spec, out, args.fmu, args.scheduler, args.workers, args.serial, args.kill_marker)
    wall = time.perf_counter() - t0
    best, written = plots(table, spec, out)
    rows = table.to_pylist()
    failed = sum(r["status"] != "ok" for r in rows)
    compute = sum(r["seconds"] for r in rows if r["seconds"] is not None)
    fmu = sum(r["fmu_seconds"] for r in rows if r["fmu_seconds"] is not None)
    print(f"{len(rows)} stops ({computed} computed now, {failed} failed) in {out}")
    if computed:
        print(f"wall {wall:.1f} s; {computed / wall:.2f} stops/s; in the FMU {100 * fmu / max(compute, 1e-9):.0f} % of the "
              f"stop time, Python (fmpy calls' overhead, quarter car, controller) the rest")
    for b in best:
        print("best on " + ", ".join(f"{k} = {v:.4g}" if isinstance(v, float) else f"{k} = {v}" for k, v in b.items()))
    print("written: results.parquet, results.csv, " + ", ".join(written))
    return 0


if __name__ == "__main__":
    sys.exit(main())
