"""The README's fmpy example runs and brakes."""

import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_readme_fmpy_example_runs(fmu_path, capsys, monkeypatch):
    text = (ROOT / "README.md").read_text()
    code = re.search(r"## Use it from fmpy\n\n```python\n(.*?)```", text, re.S).group(1)
    monkeypatch.chdir(ROOT)
    code = code.replace('"target/fmu/BrakeContact.fmu"', repr(fmu_path))
    namespace = {}
    exec(compile(code, "README.md", "exec"), namespace)
    assert namespace["result"]["Fx"][-1] < -500.0
