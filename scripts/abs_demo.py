"""The BrakeContact demonstration: tire characteristics, the paper's Fig. 7, ABS stops from
100 km/h on four roads, and why the wheel spin is integrated inside the unit.

    python scripts/abs_demo.py --fmu target/fmu/BrakeContact.fmu --out out [--quick]

Everything runs through the packaged FMU with fmpy; results go to --out as PNG, CSV and a
printed summary (also written to summary.txt).
"""

from __future__ import annotations

import argparse
import csv
import pathlib
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from braking import START_SPEED_M_S, peak_slip, roads, simulate_stop, steady_friction  # noqa: E402
from tire_fmu import TireFMU, selector  # noqa: E402


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def tire_characteristics(fmu, out, quick):
    """|Fx|/Fz over practical slip, each point from the FMU run to steady state."""
    linear = selector(fmu, "friction.law", "linear")
    exponential = selector(fmu, "friction.law", "exponential")
    slips = np.linspace(0.0, 1.0, 21 if quick else 51)
    tire = TireFMU(fmu, name="characteristics")
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), sharey=True)
    rows = []
    for ax, (law_name, law) in zip(axes, [("linear (Eq. 15)", linear), ("exponential", exponential)]):
        for speed, style in [(10.0, ":"), (20.0, "--"), (40.0, "-")]:
            for scale, color in [(1.0, "C0"), (0.6, "C1"), (0.2, "C2")]:
                mu = steady_friction(tire, {"friction.law": law, "friction.scale": scale}, speed, slips)
                ax.plot(slips, mu, style, color=color, label=f"V={speed:.0f} m/s, scale {scale}")
                rows += [(law_name, speed, scale, s, m) for s, m in zip(slips, mu)]
        ax.set_title(f"Steady braking friction, {law_name} law")
        ax.set_xlabel("slip (V − ω·re)/V")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("|Fx|/Fz")
    axes[1].legend(fontsize=7, ncol=3)
    fig.tight_layout()
    fig.savefig(out / "tire_characteristics.png", dpi=110)
    plt.close(fig)
    write_csv(out / "tire_characteristics.csv", ["law", "V [m/s]", "scale", "slip", "mu"], rows)
    tire.close()


def low_friction_near_free_rolling(fmu, out, quick):
    """μ–slip near zero slip on slippery roads, both kinematics: smooth through zero, driving
    (slip < 0) and braking (slip > 0) alike."""
    slips = np.linspace(-0.01, 0.01, 21 if quick else 41)
    tire = TireFMU(fmu, name="low-friction")
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), sharey=True)
    rows = []
    for ax, kinematics in zip(axes, ["rigidRotation", "constantSpeed"]):
        k = selector(fmu, "contact.kinematics", kinematics)
        for scale, color in [(0.1, "C0"), (0.2, "C1"), (0.3, "C2")]:
            mu = steady_friction(tire, {"contact.kinematics": k, "friction.scale": scale}, 25.0, slips,
                                 signed=True, settle_s=0.01)
            ax.plot(slips, mu, "-o", ms=2.5, color=color, label=f"scale {scale}")
            rows += [(kinematics, scale, s, m) for s, m in zip(slips, mu)]
        ax.axhline(0.0, color="k", lw=0.5)
        ax.axvline(0.0, color="k", lw=0.5)
        ax.set_title(f"Near free rolling, {kinematics}, V = 25 m/s, Fz = 3 kN")
        ax.set_xlabel("brake slip (V − ω·re)/max(V, ω·re)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("Fx/Fz (negative: braking)")
    fig.tight_layout()
    fig.savefig(out / "low_friction_near_free_rolling.png", dpi=110)
    plt.close(fig)
    write_csv(out / "low_friction_near_free_rolling.csv", ["kinematics", "scale", "slip", "Fx/Fz"], rows)
    tire.close()


def fig7(fmu, out):
    """The paper's Fig. 7: distributions along the contact at the Table 6 inputs."""
    kinds = [("rigid rotation (paper)", "rigidRotation"), ("constant speed (classic brush)", "constantSpeed")]
    fig, axes = plt.subplots(2, 2, figsize=(12, 7), sharex="col")
    rows = []
    for col, (title, item) in enumerate(kinds):
        with TireFMU(fmu, {"contact.kinematics": selector(fmu, "contact.kinematics", item)}, name=item) as tire:
            names = ["x", "p", "vSlip", "vSlide", "mu", "tau"]
            data = {n: np.array([tire.get(f"contact.{n}[{i}]") for i in range(1, 42)]) for n in names}
            x_c, fx = tire.get("xC", "Fx")
        x_mm = 1e3 * data["x"]
        top, bottom = axes[0][col], axes[1][col]
        top.plot(x_mm, data["vSlip"], label="slip speed V − V1")
        top.plot(x_mm, data["vSlide"], label="sliding speed Vs")
        top.set_ylabel("speed [m/s]")
        twin = top.twinx()
        twin.plot(x_mm, data["mu"], "C2", label="available μ(Vs)")
        twin.set_ylabel("μ")
        twin.set_ylim(0.9, 1.01)
        top.legend(loc="lower left", fontsize=8)
        twin.legend(loc="lower right", fontsize=8)
        top.set_title(f"{title}: Fx = {fx:.0f} N")
        bottom.plot(x_mm, 1e-3 * data["p"], label="pressure p")
        bottom.plot(x_mm, 1e-3 * data["tau"], label="stress τ")
        bottom.axvline(1e3 * x_c, color="k", ls="--", lw=1)
        bottom.annotate("C", (1e3 * x_c, 0.9 * 1e-3 * data["p"].max()))
        bottom.set_xlabel("x along the contact [mm] (leading edge right)")
        bottom.set_ylabel("[kPa]")
        bottom.legend(fontsize=8)
        rows += [(item, *(data[n][i] for n in names)) for i in range(41)]
    for ax in axes.flat:
        ax.grid(alpha=0.3)
    fig.suptitle("Fig. 7 of the paper: Fz = 3000 N, pa = 2 bar, V = 40 m/s, λ0 = 15 %")
    fig.tight_layout()
    fig.savefig(out / "fig7_contact.png", dpi=110)
    plt.close(fig)
    write_csv(out / "fig7_contact.csv", ["kinematics", "x [m]", "p [Pa]", "vSlip [m/s]", "vSlide [m/s]", "mu", "tau [Pa]"], rows)


def plot_stops(results, path, title):
    fig, axes = plt.subplots(4, 1, figsize=(10, 10), sharex=True)
    for k, r in enumerate(results):
        color = f"C{k}"
        axes[0].plot(r.time, 3.6 * r.speed, color=color, label=f"V, {r.label}")
        if r.label.startswith("ABS"):
            axes[0].plot(r.time, 3.6 * r.wheel_speed, color=color, lw=0.8, ls="--", label=f"ω·re, {r.label}")
        if not r.label.startswith("ideal"):  # the ideal run prescribes ω: no brake torque
            axes[1].plot(r.time, r.brake_torque, color=color, label=r.label)
        axes[2].plot(r.time, r.slip, color=color, lw=0.8, label=r.label)
        axes[3].plot(r.time, r.mu, color=color, lw=0.8, label=r.label)
    axes[0].set_ylabel("[km/h]")
    axes[1].set_ylabel("Tb [N·m]")
    axes[2].set_ylabel("slip")
    axes[2].set_ylim(-0.05, 1.05)
    axes[3].set_ylabel("|Fx|/Fz")
    axes[3].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def save_stop(result, path):
    write_csv(path, ["t [s]", "V [m/s]", "omega*re [m/s]", "Tb [N.m]", "slip", "mu", "Fz [N]"],
              zip(result.time, result.speed, result.wheel_speed, result.brake_torque, result.slip, result.mu, result.load))


def abs_stops(fmu, out):
    summary = []
    for name, values in roads(fmu).items():
        peak = peak_slip(fmu, values)
        runs = [simulate_stop(fmu, values, mode="abs", peak=peak, label="ABS"),
                simulate_stop(fmu, values, mode="locked", label="locked wheel"),
                simulate_stop(fmu, values, mode="ideal", peak=peak, label="ideal (peak slip)")]
        for r in runs:
            save_stop(r, out / f"stop_{name}_{r.label.split()[0].lower()}.csv")
            summary.append((name, r.label, r.distance_m, r.stop_time_s, r.mean_decel_m_s2, r.cycles_per_s, r.peak_slip))
        plot_stops(runs, out / f"stop_{name}.png", f"Stop from 100 km/h, {name} road")
    return summary


EXCHANGE_STEPS_S = (0.001, 0.005, 0.010)
LOW_SPEED_TORQUE_NM = 400.0


def wheel_exchange(fmu, out, quick):
    """The ABS stop, and a steady low-speed brake application, with ω integrated in Python
    and exchanged every step, against the wheel integrated in the unit."""
    dry = roads(fmu)["dry"]
    start = 10.0 if quick else START_SPEED_M_S
    scenarios = [
        ("ABS stop from 100 km/h", dict(mode="abs", start_speed=start)),
        (f"constant brake {LOW_SPEED_TORQUE_NM:.0f} N·m from 6 m/s", dict(mode="constant", constant_torque=LOW_SPEED_TORQUE_NM, start_speed=6.0)),
    ]
    fig, axes = plt.subplots(1, 2, figsize=(14, 5))
    rows = []
    for ax, (title, kwargs) in zip(axes, scenarios):
        runs = [simulate_stop(fmu, dry, step_s=0.01, label="integrated, 10 ms", **kwargs)]
        for step in EXCHANGE_STEPS_S:
            runs.append(simulate_stop(fmu, dry, wheel="exchanged", step_s=step, label=f"exchanged, {step * 1e3:.0f} ms", **kwargs))
        for r in runs:
            low = r.speed < 5.0
            ax.plot(r.time[low], (r.wheel_speed - r.speed)[low], lw=0.8, label=f"{r.label}: chatter {r.chatter():.3f} m/s")
            rows.append((title, r.label, r.distance_m, r.chatter()))
        ax.set_title(f"{title}, dry road, below 5 m/s")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("ω·re − V [m/s]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "wheel_exchange.png", dpi=100)
    plt.close(fig)
    write_csv(out / "wheel_exchange.csv", ["scenario", "run", "distance [m]", "chatter [m/s]"], rows)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fmu", default="target/fmu/BrakeContact.fmu")
    parser.add_argument("--out", default="out")
    parser.add_argument("--quick", action="store_true", help="coarser sweeps and a shorter exchange run")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    tire_characteristics(args.fmu, out, args.quick)
    low_friction_near_free_rolling(args.fmu, out, args.quick)
    fig7(args.fmu, out)
    stops = abs_stops(args.fmu, out)
    exchange = wheel_exchange(args.fmu, out, args.quick)
    write_csv(out / "summary.csv", ["road", "run", "distance [m]", "time [s]", "mean decel [m/s2]", "ABS cycles [1/s]", "peak slip"], stops)
    lines = ["ABS stops from 100 km/h (quarter car 350 kg, brake lag 10 ms, limit 2000 N.m)", "",
             f"{'road':6s} {'run':20s} {'distance':>9s} {'time':>7s} {'decel':>7s} {'cycles':>7s} {'peak slip':>9s}",
             f"{'':6s} {'':20s} {'[m]':>9s} {'[s]':>7s} {'[m/s2]':>7s} {'[1/s]':>7s} {'':>9s}"]
    for road, run, d, t, a, c, s in stops:
        lines.append(f"{road:6s} {run:20s} {d:9.2f} {t:7.2f} {a:7.2f} {c:7.1f} {s:9.3f}")
    lines += ["", "Wheel spin exchanged every step (prescribed mode) vs integrated in the unit, dry road:",
              "chatter = rms step-to-step alternation of ω·re − V between 2 and 5 m/s"]
    for scenario, label, d, chatter in exchange:
        lines.append(f"  {scenario:32s} {label:18s} distance {d:7.2f} m   chatter {chatter:6.3f} m/s")
    lines += ["", f"written to {out.resolve()} in {time.time() - t0:.1f} s"]
    text = "\n".join(lines)
    (out / "summary.txt").write_text(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
