import json
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))


@pytest.fixture(scope="session")
def fmu_path():
    path = pathlib.Path(os.environ.get("BRAKE_CONTACT_FMU", ROOT / "target" / "fmu" / "BrakeContact.fmu"))
    assert path.exists(), f"{path} is missing: run `cargo xtask fmu`"
    return str(path)


@pytest.fixture(scope="session")
def steady_reference():
    """The physics core's steady march, through `cargo xtask steady` (not through the FMU)."""

    def solve(**values):
        args = [f"{k}={v}" for k, v in values.items()]
        out = subprocess.run(["cargo", "xtask", "steady", *args], cwd=ROOT, check=True, capture_output=True, text=True)
        return json.loads(out.stdout)

    return solve
