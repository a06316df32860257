"""The tire presets in the FMU's resources/ load through fmpy and reproduce the paper's own
measurements they were fitted to (Table 2, 145 R 13; Table 3, 155 R 13, in data/): the
deflection within the fit's largest residual and the contact length within the scatter the
paper reports for its length formula."""

import csv

import pytest

from conftest import ROOT
from tire_fmu import TireFMU, preset

with open(ROOT / "data" / "presets.csv") as f:
    PRESETS = list(csv.DictReader(f))

# Largest deflection residual [m] and relative length error accepted per table: a little above
# what Eq. 2-5 with the fitted constants leave (0.45 mm and 9 mm of 150-207 mm for Table 3;
# 0.55 mm and 4.3 mm for Table 2), well under the 3.2 mm the paper's printed 145 R 13
# constants miss Table 2 by.
TOLERANCE = {"table3_155R13.csv": (0.5e-3, 0.065), "table2_145R13.csv": (0.6e-3, 0.03)}


def measurements(name):
    with open(ROOT / "data" / name) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


@pytest.mark.parametrize("entry", PRESETS, ids=[p["preset"] for p in PRESETS])
def test_preset_reproduces_the_paper_table(fmu_path, entry):
    values = preset(fmu_path, entry["preset"])
    assert values["tire.R0"] == pytest.approx(float(entry["free radius [m]"]))
    max_dr, max_lc = TOLERANCE[entry["measurements"]]
    rows = measurements(entry["measurements"])
    assert len(rows) >= 6
    worst = [0.0, 0.0]
    with TireFMU(fmu_path, values, name=entry["preset"]) as tire:
        for row in rows:
            tire.restart({**values, "pa": row["pressure [bar]"] * 1e5, "Fz": row["load [N]"]})
            dr, lc = tire.get("dR", "lc")
            worst[0] = max(worst[0], abs(dr - 1e-3 * row["deflection [mm]"]))
            worst[1] = max(worst[1], abs(lc / (1e-3 * row["length [mm]"]) - 1.0))
    assert worst[0] <= max_dr, f"deflection off by {1e3 * worst[0]:.3f} mm"
    assert worst[1] <= max_lc, f"length off by {100 * worst[1]:.2f} %"
    # And the preset is not the default tire: it changes what the FMU computes.
    with TireFMU(fmu_path, name="default") as plain:
        assert plain.get("tire.C1") != values["tire.C1"]
