"""The FMU documents itself (FMI 2.0: documentation/index.html and model.png): the page is
generated from the packaged model description and the README, lists every variable, and
renders in a real browser (headless Chromium)."""

import html
import pathlib
import shutil
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description
from matplotlib.image import imread


@pytest.fixture(scope="module")
def unpacked(fmu_path, tmp_path_factory):
    where = tmp_path_factory.mktemp("documentation")
    with zipfile.ZipFile(fmu_path) as z:
        z.extractall(where)
    return where


def test_the_archive_has_the_page_and_the_icon(unpacked):
    assert (unpacked / "documentation" / "index.html").is_file()
    icon = unpacked / "model.png"
    assert icon.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    pixels = imread(icon)
    assert pixels.shape[0] >= 64 and pixels.shape[1] >= 64
    assert np.std(pixels[..., :3]) > 0.1, "the icon shows something"


def test_the_page_lists_every_variable_with_its_unit_and_range(unpacked, fmu_path):
    page = (unpacked / "documentation" / "index.html").read_text()
    md = read_model_description(fmu_path)
    for v in md.modelVariables:
        assert f"<code>{html.escape(v.name)}</code>" in page, v.name
        row = page.split(f"<code>{html.escape(v.name)}</code>", 1)[1].split("</tr>", 1)[0]
        if v.unit:
            assert html.escape(v.unit) in row, v.name
        for bound in (v.min, v.max, v.start):
            if bound is not None and v.type == "Real":
                assert str(bound) in row, (v.name, bound)
    for heading in ("Inputs", "Outputs", "Parameters", "Wheel modes", "The model, and the choices", "Limitations"):
        assert heading in page, heading
    assert "Validity limits" in page and "Ivkovi" in page, "the envelope and the reference"


def test_the_page_renders_in_chromium(unpacked, tmp_path):
    browser = shutil.which("chromium")
    assert browser, "needs Debian's chromium (.ci/run installs it)"
    shot = tmp_path / "page.png"
    subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu", f"--screenshot={shot}",
                    "--window-size=1200,1400", (unpacked / "documentation" / "index.html").as_uri()],
                   check=True, capture_output=True, timeout=120)
    pixels = imread(shot)[..., :3]
    ink = np.mean(np.any(pixels < 0.9, axis=-1))
    assert 0.02 < ink < 0.9, f"share of non-white pixels {ink:.3f}: blank or broken"
    # The icon is drawn (its blue fill is in the header) and the tables' header shading shows.
    assert np.any((pixels[..., 2] > 0.7) & (pixels[..., 0] < 0.7)), "model.png shown"
