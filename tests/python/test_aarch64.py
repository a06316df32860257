"""The aarch64 Linux library, run for real: the C harness (tests/c/lifecycle.c) built with
Debian's aarch64-linux-gnu-gcc loads binaries/aarch64-linux/BrakeContact.so under qemu-user;
its transcript, the hex of every output, must equal the x86-64 library's, bit for bit.

Two archives carry the library (docs/platforms.md): BrakeContact.fmu in binaries/aarch64-linux,
the folder FMI 2.0.4 names, and BrakeContact-aarch64-linux.fmu in binaries/linux64 as well,
where fmpy, FMI Library and fmi4c look on an aarch64 host. What fmpy does there is checked
with its machine detection pointed at aarch64."""

import json
import pathlib
import re
import subprocess
import sys
import zipfile

import pytest

import harness
from conftest import require
from harness import run

QEMU = ["qemu-aarch64", "-L", "/usr/aarch64-linux-gnu"]
COPY = "BrakeContact-aarch64-linux.fmu"
AARCH64 = "binaries/aarch64-linux/BrakeContact.so"
LINUX64 = "binaries/linux64/BrakeContact.so"
# The C runtime only, as for x86-64 (tests/c_abi.rs).
ALLOWED_NEEDED = {"libc.so.6", "libm.so.6", "libgcc_s.so.1", "ld-linux-aarch64.so.1", "libpthread.so.0",
                  "libdl.so.2", "librt.so.1"}


@pytest.fixture(scope="module")
def unpacked(fmu_path, tmp_path_factory):
    return harness.unpack(fmu_path, tmp_path_factory.mktemp("aarch64"))


@pytest.fixture(scope="module")
def copy_path(fmu_path):
    path = pathlib.Path(fmu_path).with_name(COPY)
    assert path.exists(), f"{path} is missing: run `cargo xtask fmu`"
    return path


def entries(path):
    with zipfile.ZipFile(path) as z:
        return {name: z.read(name) for name in z.namelist()}


def test_the_copy_is_the_distributable_with_the_aarch64_library_in_linux64(fmu_path, copy_path):
    distributable, copy = entries(fmu_path), entries(copy_path)
    assert {n for n in copy if n.startswith("binaries/")} == {LINUX64, AARCH64}
    assert copy[LINUX64] == copy[AARCH64] == distributable[AARCH64]
    assert copy[LINUX64] != distributable[LINUX64]
    for name in (n for n in copy if not n.startswith(("binaries/", "documentation/"))):
        assert copy[name] == distributable[name], name


def test_the_library_is_aarch64_for_glibc_2_17_and_exports_what_x86_64_does(unpacked):
    library = unpacked / "fmu" / AARCH64
    assert "Machine:                           AArch64" in run(["readelf", "-h", str(library)])
    symbols = run(["readelf", "--dyn-syms", "-W", str(library)])
    versions = {tuple(int(p) for p in v.split(".")) for v in re.findall(r"@GLIBC_([0-9.]+)", symbols)}
    assert versions and max(versions) <= (2, 17), sorted(versions)
    needed = {line.split("[")[1].split("]")[0] for line in run(["readelf", "-d", str(library)]).splitlines()
              if "(NEEDED)" in line}
    assert needed <= ALLOWED_NEEDED, needed - ALLOWED_NEEDED

    def exports(path):
        return sorted(line.split()[2] for line in run(["nm", "-D", "--defined-only", str(path)]).splitlines())

    assert exports(library) == exports(unpacked / "fmu" / LINUX64)


def test_aarch64_under_qemu_gives_the_x86_64_bits(unpacked, fmu_path):
    require("qemu-aarch64", "gcc-aarch64")
    x86_64 = harness.x86_64_transcript(unpacked / "fmu", unpacked, fmu_path)
    executable = harness.build("aarch64-linux-gnu-gcc", unpacked / "lifecycle-aarch64", "-ldl")
    aarch64 = run([*QEMU, str(executable), str(unpacked / "fmu" / AARCH64), *harness.arguments(fmu_path)])
    assert aarch64 == x86_64, harness.first_difference(x86_64, aarch64)


# fmpy imports platform.machine at its own import: replaced before, it sees an aarch64 host.
FMPY_ON_AARCH64 = """
import json, platform, sys
platform.machine = lambda: "aarch64"
import fmpy
from fmpy import extract, read_model_description, simulate_fmu, supported_platforms
from fmpy.fmi2 import FMU2Slave

report = {"platform": fmpy.platform, "platform_tuple": fmpy.platform_tuple}
for n, path in enumerate(sys.argv[2:]):
    md = read_model_description(path)
    unzipped = extract(path, unzipdir=f"{sys.argv[1]}/{n}")
    try:
        FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier)
        loaded = "loaded"
    except Exception as e:
        loaded = str(e)
    try:
        simulate_fmu(path, stop_time=1e-3)
        simulated = "simulated"
    except Exception as e:
        simulated = str(e)
    report[path] = {"supported": supported_platforms(path), "load": loaded, "simulate": simulated}
print(json.dumps(report))
"""


def test_fmpy_on_an_aarch64_host_loads_an_fmi2_library_from_linux64_only(fmu_path, copy_path, tmp_path):
    # An archive with only binaries/aarch64-linux, as FMI 2.0.4 alone would have it.
    tuple_only = tmp_path / "tuple-only.fmu"
    with zipfile.ZipFile(tuple_only, "w") as z:
        for name, data in entries(fmu_path).items():
            if not name.startswith("binaries/") or name == AARCH64:
                z.writestr(name, data)
    paths = [str(fmu_path), str(copy_path), str(tuple_only)]
    script = [sys.executable, "-c", FMPY_ON_AARCH64, str(tmp_path / "unzipped"), *paths]
    report = json.loads(subprocess.run(script, check=True, capture_output=True, text=True).stdout)
    assert (report["platform"], report["platform_tuple"]) == ("linux64", "aarch64-linux")
    distributable, copy, alone = (report[p] for p in paths)
    # The distributable: fmpy takes linux64 (here the x86-64 library, which this x86-64 host can
    # load; an aarch64 host cannot). Its pre-check never looks at aarch64-linux.
    assert distributable["supported"] == ["linux64", "win64"] and distributable["load"] == "loaded"
    # The copy: linux64 holds the aarch64 library, which this x86-64 host refuses to load.
    assert copy["supported"] == ["linux64"]
    assert f"{LINUX64}." in copy["load"] and "aarch64-linux" not in copy["load"], copy["load"]
    # aarch64-linux alone: the pre-check rejects the archive, and the loader looks in linux64.
    assert alone["supported"] == [] and "on the current platform (linux64)" in alone["simulate"], alone
    assert "Cannot find shared library" in alone["load"] and LINUX64 in alone["load"], alone["load"]


FMPY3_ON_AARCH64 = """
import json, platform, sys
platform.machine = lambda: "aarch64"
from fmpy import extract, read_model_description, supported_platforms
from fmpy.fmi3 import FMU3Slave

path = sys.argv[2]
md = read_model_description(path)
try:
    FMU3Slave(guid=md.guid, unzipDirectory=extract(path, unzipdir=sys.argv[1]),
              modelIdentifier=md.coSimulation.modelIdentifier)
    loaded = "loaded"
except Exception as e:
    loaded = str(e)
print(json.dumps({"supported": supported_platforms(path), "load": loaded}))
"""


def test_fmpy_on_an_aarch64_host_loads_the_fmi3_library_from_aarch64_linux(fmi3_path, tmp_path):
    script = [sys.executable, "-c", FMPY3_ON_AARCH64, str(tmp_path / "unzipped"), str(fmi3_path)]
    report = json.loads(subprocess.run(script, check=True, capture_output=True, text=True).stdout)
    # The pre-check passes on x86_64-linux's library; the FMI 3.0 loader then opens
    # aarch64-linux's, which this x86-64 host refuses to load (an aarch64 host loads it).
    assert "linux64" in report["supported"], report
    assert AARCH64 in report["load"] and "x86_64-linux" not in report["load"], report["load"]
