"""The demo's script on the packaged FMU, in its quick form: the plots and the summary that
`cargo xtask demo` writes. (Under --all, test_readme.py also runs `cargo xtask demo` itself
from a fresh copy.)"""

import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_the_quick_demo_writes_its_plots_and_summary(fmu_path, tmp_path):
    done = subprocess.run([sys.executable, str(ROOT / "scripts" / "abs_demo.py"), "--fmu", fmu_path,
                           "--out", str(tmp_path), "--quick"], capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    summary = (tmp_path / "summary.txt").read_text()
    for road in ("paper", "dry", "wet", "snow"):
        assert f"{road}  " in summary and f"stop_{road}.png" in {p.name for p in tmp_path.iterdir()}, road
    for plot in ("tire_characteristics.png", "fig7_contact.png", "wheel_exchange.png"):
        assert (tmp_path / plot).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", plot
