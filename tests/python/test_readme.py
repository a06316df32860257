"""Every code block of the README runs as written, from the root of a fresh copy of the
repository (its tracked files, nothing built, no PYTHONPATH): the Python examples with the
project's Python, the shell lines with bash. `text` blocks are diagrams, not code.

The copy shares what is slow to make and is not the README's business: the Python
environment (.venv, made by the same xtask), cargo-zigbuild in target/tools, and a cargo
target directory of its own under target/readme-copy, kept between runs. The one command
not run is `cargo xtask test`, which is this test suite itself."""

import os
import pathlib
import re
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
NOT_RUN = {"cargo xtask test"}


def blocks():
    text = (ROOT / "README.md").read_text()
    return [(lang, code) for lang, code in re.findall(r"^```(\w*)\n(.*?)^```", text, re.S | re.M)]


def test_every_block_is_python_shell_or_text():
    kinds = {lang for lang, _ in blocks()}
    assert kinds <= {"python", "sh", "text"}, kinds
    assert {"python", "sh"} <= kinds


@pytest.fixture(scope="module")
def fresh_copy():
    # A fixed place: cargo keeps its build of the copy there between runs, and xtask finds the
    # repository root at the path it was built from.
    copy = ROOT / "target" / "readme-copy" / "brake-contact"
    shutil.rmtree(copy, ignore_errors=True)
    files = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard"], cwd=ROOT,
                           check=True, capture_output=True, text=True).stdout.split()
    for f in files:
        if (ROOT / f).is_file():
            (copy / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / f, copy / f)
    (copy / "target").mkdir()
    os.symlink(ROOT / "target" / "tools", copy / "target" / "tools")
    os.symlink(ROOT / ".venv", copy / ".venv")
    # A user's shell: none of the variables that `cargo run` (of xtask test) or the test set.
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "BRAKE_CONTACT_FMU", "BRAKE_CONTACT_PANIC_PROBE_SO", "CARGO")
           and not k.startswith(("CARGO_", "RUSTC", "RUSTDOC"))}
    if "CARGO_HOME" in os.environ:
        env["CARGO_HOME"] = os.environ["CARGO_HOME"]
    env["CARGO_TARGET_DIR"] = str(ROOT / "target" / "readme-copy" / "cargo-target")
    # The examples use the packaged FMU: build it the way the README says.
    done = subprocess.run(["cargo", "xtask", "fmu"], cwd=copy, env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-3000:]
    return copy, env


def shell_lines():
    return [line.split("#", 1)[0].strip() for lang, code in blocks() if lang == "sh" for line in code.splitlines()
            if line.split("#", 1)[0].strip()]


def test_the_shell_lines_are_the_ones_expected():
    lines = shell_lines()
    assert lines[:2] == ["cargo xtask demo", "cargo xtask test"], "the README's first two commands"
    assert any(line.startswith("cargo xtask fit") for line in lines)


@pytest.mark.parametrize("line", [line for line in shell_lines() if line not in NOT_RUN])
def test_shell_line_runs(fresh_copy, line):
    copy, env = fresh_copy
    done = subprocess.run(["bash", "-c", line], cwd=copy, env=env, capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, f"{line}\n{done.stdout[-2000:]}\n{done.stderr[-2000:]}"
    if line == "cargo xtask demo":
        assert (copy / "out" / "summary.txt").exists()


@pytest.mark.parametrize("index", range(sum(1 for lang, _ in blocks() if lang == "python")))
def test_python_block_runs(fresh_copy, index):
    copy, env = fresh_copy
    code = [c for lang, c in blocks() if lang == "python"][index]
    done = subprocess.run([str(ROOT / ".venv" / "bin" / "python"), "-c", code], cwd=copy, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, f"{code}\n{done.stderr[-3000:]}"


def test_the_fmpy_example_brakes(fresh_copy):
    copy, env = fresh_copy
    code = [c for lang, c in blocks() if lang == "python"][0]
    code += "\nassert abs(result['Fx'][0]) < 50.0, result['Fx'][0]  # starts at free rolling\n"
    code += "assert result['Fx'][-1] < -500.0, result['Fx'][-1]  # and brakes\n"
    done = subprocess.run([str(ROOT / ".venv" / "bin" / "python"), "-c", code], cwd=copy, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-3000:]


def table(heading):
    """The rows of the README table whose header row starts with `| heading |`."""
    text = (ROOT / "README.md").read_text()
    block = re.search(rf"^\| {re.escape(heading)} \|.*?\n\|[- |]+\|\n((?:\|.*\|\n)+)", text, re.M).group(1)
    return [[cell.strip() for cell in row.strip().strip("|").split("|")] for row in block.splitlines()]


def test_the_variable_tables_agree_with_the_model_description(fmu_path):
    from fmpy import read_model_description

    from tire_fmu import selector_values

    md = read_model_description(fmu_path)
    by_name = {v.name: v for v in md.modelVariables}
    inputs = {row[0].strip("`"): row for row in table("input")}
    assert set(inputs) == {v.name for v in md.modelVariables if v.causality == "input"}
    for name, (_, unit, _, start) in inputs.items():
        assert by_name[name].unit == unit.replace("·", "."), name  # the README writes N·m for N.m
        assert float(start.split()[0]) == pytest.approx(float(by_name[name].start), rel=1e-4), name
    selectors = {row[0].strip("`"): row for row in table("selector (Integer)")}
    assert set(selectors) == {v.name for v in md.modelVariables if "; values: " in v.description}
    for name, (_, values, start) in selectors.items():
        listed = ", ".join(f"{n} = {item}" for item, n in selector_values(fmu_path, name).items())
        assert values == listed, name
        assert by_name[name].type == "Integer" and int(by_name[name].start) == int(start)
    named_outputs = set()
    for row in table("output"):
        for cell in row[0].split(","):
            named_outputs.add(cell.strip().strip("`"))
    scalars = {v.name for v in md.modelVariables if v.causality == "output" and "[" not in v.name}
    assert scalars <= named_outputs, scalars - named_outputs
