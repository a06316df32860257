"""The Windows binary of the packaged FMU, run for real: a C harness (tests/windows/lifecycle.c)
built with Debian's mingw-w64 loads binaries/win64/BrakeContact.dll under Wine; the same harness
built for Linux loads binaries/linux64/BrakeContact.so. Both print every output as the hex of
its bits, and the two transcripts must be identical.

Debian 12's Wine 8 lacks ProcessPrng in bcryptprimitives.dll (Rust's std imports it on
Windows): tests/windows/bcryptprimitives.c, built next to the harness, provides it for Wine.
It is a test shim and never ships in the FMU."""

import os
import pathlib
import shutil
import subprocess
import zipfile

import pytest
from fmpy import read_model_description

from conftest import require

ROOT = pathlib.Path(__file__).resolve().parents[2]
HARNESS = ROOT / "tests" / "windows" / "lifecycle.c"
STUB = ROOT / "tests" / "windows" / "bcryptprimitives.c"
MINGW = "x86_64-w64-mingw32-gcc"
# DLLs every Windows 10 and newer has (the UCRT's api sets included).
ALLOWED_IMPORTS = {
    "kernel32.dll", "ntdll.dll", "bcryptprimitives.dll", "ws2_32.dll", "userenv.dll", "advapi32.dll",
    "api-ms-win-core-synch-l1-2-0.dll", "api-ms-win-crt-heap-l1-1-0.dll", "api-ms-win-crt-math-l1-1-0.dll",
    "api-ms-win-crt-runtime-l1-1-0.dll", "api-ms-win-crt-stdio-l1-1-0.dll", "api-ms-win-crt-string-l1-1-0.dll",
    "api-ms-win-crt-private-l1-1-0.dll",
}
NAMES = ["Fz", "V", "omega", "Tb", "wheel.mode", "Fx", "mu", "slip", "omegaWheel", "omegaDot", "xC",
         "adhesionFraction", "frictionPower"]


@pytest.fixture(scope="module")
def unpacked(fmu_path, tmp_path_factory):
    where = tmp_path_factory.mktemp("windows")
    with zipfile.ZipFile(fmu_path) as z:
        z.extractall(where / "fmu")
    return where


def run(cmd, **kw):
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=600, **kw)
    assert done.returncode == 0, f"{cmd}\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done.stdout


def test_the_fmu_carries_both_platforms(fmu_path):
    names = zipfile.ZipFile(fmu_path).namelist()
    assert "binaries/linux64/BrakeContact.so" in names
    assert "binaries/win64/BrakeContact.dll" in names


def test_the_dll_exports_the_linux_librarys_functions_and_imports_only_windows_dlls(unpacked):
    require("mingw-w64")
    dll = unpacked / "fmu" / "binaries" / "win64" / "BrakeContact.dll"
    so = unpacked / "fmu" / "binaries" / "linux64" / "BrakeContact.so"
    header = run(["x86_64-w64-mingw32-objdump", "-p", str(dll)])
    table = header.split("[Ordinal/Name Pointer] Table", 1)[1].split("\n\n", 1)[0]
    exports = sorted(line.split()[-1] for line in table.strip().splitlines())
    linux = sorted(line.split()[2] for line in run(["nm", "-D", "--defined-only", str(so)]).splitlines())
    fmi2, fmi3 = ([e for e in exports if e.startswith(v)] for v in ("fmi2", "fmi3"))
    assert exports == linux and (len(fmi2), len(fmi3), len(exports)) == (34, 75, 109), exports
    imports = {line.split("DLL Name:")[1].strip().lower() for line in header.splitlines() if "DLL Name:" in line}
    assert imports <= ALLOWED_IMPORTS, imports - ALLOWED_IMPORTS


def test_windows_under_wine_gives_the_linux_bits(unpacked, fmu_path):
    require("wine", "mingw-w64")
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    args = [md.guid] + [f"{n}={vr[n]}" for n in NAMES]
    run([MINGW, "-O2", "-o", str(unpacked / "lifecycle.exe"), str(HARNESS)])
    run([MINGW, "-O2", "-shared", "-o", str(unpacked / "bcryptprimitives.dll"), str(STUB), "-ladvapi32"])
    run(["cc", "-O2", "-o", str(unpacked / "lifecycle"), str(HARNESS), "-ldl"])
    shutil.copy(unpacked / "fmu" / "binaries" / "win64" / "BrakeContact.dll", unpacked / "BrakeContact.dll")
    linux = run([str(unpacked / "lifecycle"), str(unpacked / "fmu" / "binaries" / "linux64" / "BrakeContact.so"), *args])
    env = {**os.environ, "WINEPREFIX": str(unpacked / "wineprefix"), "WINEDEBUG": "-all",
           "WINEDLLOVERRIDES": "bcryptprimitives=n,b;mscoree,mshtml="}
    windows = run(["wine", "lifecycle.exe", "BrakeContact.dll", *args], cwd=unpacked, env=env).replace("\r\n", "\n")
    assert linux.endswith("done\n") and windows.endswith("done\n"), windows[-500:]
    assert "FAIL" not in windows
    steps = [line for line in linux.splitlines() if line.startswith(("mode1 ", "mode2 "))]
    assert len(steps) == 2 * 20 * 8, "1000 steps per wheel mode, every 50th printed"
    assert windows == linux, next((a, b) for a, b in zip(linux.splitlines(), windows.splitlines()) if a != b)
    # What the transcript shows: states restore bit for bit, bad values are refused.
    lines = dict(line.rsplit(" ", 1) for line in linux.splitlines() if line.count(" ") >= 1)
    for name in ("Fx", "omegaWheel"):
        assert lines[f"run 119 {name}"] == lines[f"restored 119 {name}"] == lines[f"deserialized 119 {name}"]
    assert lines["truncated status"] == lines["selector 3 status"] == "3"  # fmi2Error
    assert lines["nan status"] == lines["huge status"] == "2"  # fmi2Discard
    assert lines["Fz before"] == lines["Fz after"]
