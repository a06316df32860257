"""model.png, the FMU's icon: the contact pressure p(x) and the shear stress tau(x) of the
paper's Table 6 case, as the physics core's steady march gives them (cargo xtask fmu passes
them in as JSON). Small and without text, as importers show it at icon size.

    python scripts/model_icon.py steady.json model.png
"""

import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(source, target):
    data = json.loads(open(source).read())
    x = [1e3 * v for v in data["x"]]
    p = [1e-3 * v for v in data["p"]]
    tau = [1e-3 * v for v in data["tau"]]
    fig, ax = plt.subplots(figsize=(2.56, 2.56), dpi=100)
    ax.fill_between(x, p, color="#9ecae1", lw=0)
    ax.plot(x, p, color="#2171b5", lw=2.5)
    ax.plot(x, tau, color="#cb181d", lw=2.5)
    ax.axhline(0.0, color="#333333", lw=3)
    ax.set_axis_off()
    fig.subplots_adjust(0.04, 0.06, 0.96, 0.96)
    fig.savefig(target, dpi=100, facecolor="white")


if __name__ == "__main__":
    main(*sys.argv[1:3])
