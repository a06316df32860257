"""The tire presets in the FMU's resources/ load through fmpy and give the deflection and
contact length the fit predicts (`cargo xtask fit --json`, an independent path)."""

import csv
import json
import subprocess

import pytest

from conftest import ROOT
from tire_fmu import TireFMU, preset

with open(ROOT / "data" / "presets.csv") as f:
    PRESETS = list(csv.DictReader(f))


@pytest.mark.parametrize("entry", PRESETS, ids=[p["preset"] for p in PRESETS])
def test_preset_gives_the_fitted_geometry(fmu_path, entry, tmp_path):
    out = subprocess.run(["cargo", "xtask", "fit", f"data/{entry['measurements']}", "--R0", entry["free radius [m]"], "--json", "--out", str(tmp_path)],
                         cwd=ROOT, capture_output=True, text=True, check=True)
    fitted = json.loads(out.stdout.splitlines()[0])
    values = preset(fmu_path, entry["preset"])
    assert values == pytest.approx(fitted["parameters"], rel=1e-15)
    tire = TireFMU(fmu_path, values, name=entry["preset"])
    for row in fitted["predicted"]:
        tire.restart({**values, "pa": row["pa"], "Fz": row["Fz"]})
        assert tire.get("dR") == pytest.approx(row["dR"], rel=1e-12)
        assert tire.get("lc") == pytest.approx(row["lc"], rel=1e-12)
    tire.close()
