"""The Windows binary of the packaged FMU, run for real: the C harness (tests/c/lifecycle.c)
built with Debian's mingw-w64 loads binaries/win64/BrakeContact.dll under Wine; the same harness
built for Linux loads binaries/linux64/BrakeContact.so. Both print every output as the hex of
its bits, and the two transcripts must be identical.

Debian 12's Wine 8 lacks ProcessPrng in bcryptprimitives.dll (Rust's std imports it on
Windows): tests/windows/bcryptprimitives.c, built next to the harness, provides it for Wine.
It is a test shim and never ships in the FMU."""

import os
import pathlib
import shutil
import zipfile

import pytest

import harness
from conftest import require
from harness import run

ROOT = pathlib.Path(__file__).resolve().parents[2]
STUB = ROOT / "tests" / "windows" / "bcryptprimitives.c"
MINGW = "x86_64-w64-mingw32-gcc"
# DLLs every Windows 10 and newer has (the UCRT's api sets included).
ALLOWED_IMPORTS = {
    "kernel32.dll", "ntdll.dll", "bcryptprimitives.dll", "ws2_32.dll", "userenv.dll", "advapi32.dll",
    "api-ms-win-core-synch-l1-2-0.dll", "api-ms-win-crt-heap-l1-1-0.dll", "api-ms-win-crt-math-l1-1-0.dll",
    "api-ms-win-crt-runtime-l1-1-0.dll", "api-ms-win-crt-stdio-l1-1-0.dll", "api-ms-win-crt-string-l1-1-0.dll",
    "api-ms-win-crt-private-l1-1-0.dll",
}


@pytest.fixture(scope="module")
def unpacked(fmu_path, tmp_path_factory):
    return harness.unpack(fmu_path, tmp_path_factory.mktemp("windows"))


def test_the_fmu_carries_both_x86_64_platforms(fmu_path):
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
    linux = harness.x86_64_transcript(unpacked / "fmu", unpacked, fmu_path)
    harness.build(MINGW, unpacked / "lifecycle.exe")
    run([MINGW, "-O2", "-shared", "-o", str(unpacked / "bcryptprimitives.dll"), str(STUB), "-ladvapi32"])
    shutil.copy(unpacked / "fmu" / "binaries" / "win64" / "BrakeContact.dll", unpacked / "BrakeContact.dll")
    env = {**os.environ, "WINEPREFIX": str(unpacked / "wineprefix"), "WINEDEBUG": "-all",
           "WINEDLLOVERRIDES": "bcryptprimitives=n,b;mscoree,mshtml="}
    args = harness.arguments(fmu_path)
    windows = run(["wine", "lifecycle.exe", "BrakeContact.dll", *args], cwd=unpacked, env=env).replace("\r\n", "\n")
    assert windows == linux, harness.first_difference(linux, windows)
