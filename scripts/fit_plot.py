"""NAME_fit.png for `cargo xtask fit-friction`: the source's curves (MF or measured) against
the fitted unit's steady force, one panel per pressure, one colour per load.

usage: fit_plot.py REPORT.json OUT.png   (REPORT.json: the command's --json report)
"""

import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(report_path, png_path):
    with open(report_path) as f:
        report = json.load(f)
    points = report["residuals"]["points"]
    groups = report["residuals"]["groups"]
    pressures = sorted({round(g["pa"]) for g in groups})
    fig, axes = plt.subplots(1, len(pressures), figsize=(5.5 * len(pressures), 4.2), squeeze=False, sharey=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    measured = any(p["line"] is not None for p in points)
    for ax, pa in zip(axes[0], pressures):
        loads = sorted({round(g["Fz"]) for g in groups if round(g["pa"]) == pa})
        for n, fz in enumerate(loads):
            mine = sorted(
                (p for p in points if round(p["pa"]) == pa and abs(p["Fz"] - fz) <= 0.02 * fz),
                key=lambda p: p["kappa"],
            )
            slip = [-p["kappa"] for p in mine]
            colour = colours[n % len(colours)]
            source = [-p["Fx_source"] / p["Fz"] for p in mine]
            unit = [-p["Fx_unit"] / p["Fz"] for p in mine]
            if measured:
                ax.plot(slip, source, "o", ms=3, color=colour, label=f"measured {fz:.0f} N")
            else:
                ax.plot(slip, source, "-", color=colour, label=f"MF {fz:.0f} N")
            ax.plot(slip, unit, "--", color=colour, label=f"unit {fz:.0f} N")
        ax.set_title(f"pa = {pa / 1e5:.2f} bar")
        ax.set_xlabel("brake slip −κ")
        ax.grid(alpha=0.3)
        ax.axhline(0.0, color="k", lw=0.5)
    axes[0][0].set_ylabel("−Fx / Fz")
    axes[0][-1].legend(fontsize=7, ncol=2)
    rms = report["residuals"]["rms_percent"]
    fig.suptitle(f"{report['input']}: {report['source']}; {report['law']} law, rms {rms:.2f} % of the peak force", fontsize=9)
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
