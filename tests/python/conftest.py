import json
import os
import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

# The system tools some tests need, how to tell whether the machine has them, and how to get
# them (Debian's package names, as .ci/run installs them).
TOOLS = {
    "wine": (lambda: shutil.which("wine"), "Wine, to run the Windows harness", "apt-get install wine64"),
    "mingw-w64": (lambda: shutil.which("x86_64-w64-mingw32-gcc"), "mingw-w64, to build the Windows harness",
                  "apt-get install gcc-mingw-w64-x86-64"),
    "chromium": (lambda: shutil.which("chromium"), "Chromium, to render the FMU's documentation",
                 "apt-get install chromium"),
    "valgrind": (lambda: shutil.which("valgrind"), "valgrind", "apt-get install valgrind"),
    "qemu-aarch64": (lambda: shutil.which("qemu-aarch64"), "qemu-user, to run the aarch64 harness",
                     "apt-get install qemu-user"),
    "gcc-aarch64": (lambda: shutil.which("aarch64-linux-gnu-gcc")
                    and os.path.exists("/usr/aarch64-linux-gnu/include/stdio.h"),
                    "the aarch64 cross compiler and C library, to build the aarch64 harness",
                    "apt-get install gcc-aarch64-linux-gnu libc6-dev-arm64-cross"),
}


def full_run():
    """Whether this is `cargo xtask test --all`, which skips nothing."""
    return os.environ.get("BRAKE_CONTACT_TEST_ALL") == "1"


def require(*tools):
    """Skips the calling test, with the reason and the install command, when a tool is absent;
    under `cargo xtask test --all` an absent tool fails the test."""
    for tool in tools:
        present, what, install = TOOLS[tool]
        if not present():
            reason = f"needs {what}: {install}"
            if full_run():
                pytest.fail(f"{reason} (--all skips nothing)")
            pytest.skip(reason)


def only_in_full_run(why):
    """Skips the calling test outside `cargo xtask test --all`: for the checks that would
    take a large part of the default run (`why` says what they cost)."""
    if not full_run():
        pytest.skip(f"run by `cargo xtask test --all` only: {why}")


def fmu_file():
    """The FMU under test: BRAKE_CONTACT_FMU (what `cargo xtask test` sets), else the packaged one."""
    path = pathlib.Path(os.environ.get("BRAKE_CONTACT_FMU", ROOT / "target" / "fmu" / "BrakeContact.fmu"))
    assert path.exists(), f"{path} is missing: run `cargo xtask fmu`"
    return str(path)


@pytest.fixture(scope="session")
def fmu_path():
    return fmu_file()


def fmi3_fmu_file():
    """The FMI 3.0 unit under test: BrakeContact-fmi3.fmu beside the FMU under test, which
    `cargo xtask fmu` and `cargo xtask test` write from the same libraries."""
    path = pathlib.Path(fmu_file()).with_name("BrakeContact-fmi3.fmu")
    assert path.exists(), f"{path} is missing: run `cargo xtask fmu`"
    return str(path)


@pytest.fixture(scope="session")
def fmi3_path():
    return fmi3_fmu_file()


@pytest.fixture(scope="session")
def steady_reference():
    """The physics core's steady march, through `cargo xtask steady` (not through the FMU)."""

    def solve(**values):
        args = [f"{k}={v}" for k, v in values.items()]
        out = subprocess.run(["cargo", "xtask", "steady", *args], cwd=ROOT, check=True, capture_output=True, text=True)
        return json.loads(out.stdout)

    return solve
