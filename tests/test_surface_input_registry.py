"""Surface inputs as a registry (pipeline.detail.registry): a kind written outside the package
and registered with one line renders on the GPU and in the float64 reference, and the files
every registered kind reads are inputs that no output may replace."""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from pipeline.cli import main
from pipeline.detail.registry import SURFACE_INPUTS
from pipeline.values.colors import linear_to_srgb
from tests.conftest import ROOT, cli_env

TINT = [0.5, 0.2, 0.8]

#: Run in a fresh interpreter: the toy joins the registry before pipeline's own modules build the
#: material schema from it (what one more line in pipeline/detail/registry.py does).
TOY_SCRIPT = f"""
import importlib.util, json, sys
spec = importlib.util.find_spec("pipeline")
package = importlib.util.module_from_spec(spec)
sys.modules["pipeline"] = package  # its __init__ runs below, after the registration
from pipeline.detail.registry import SURFACE_INPUTS
from tests._toy_surface_input import TintInput
SURFACE_INPUTS.append(TintInput)
spec.loader.exec_module(package)

import numpy as np
from pipeline.reference import render_reference

def scene(interpolation="phong", tint=True):
    material = {{"model": "lambert", "color": "white", "ambient": 0.0}} | ({{"tint": {{"factor": {TINT}}}}} if tint else {{}})
    return {{"render": {{"size": [48, 40], "background": "black"}},
            "camera": {{"position": [0, 0, 3], "focal_point": [0, 0, 0], "view_up": [0, 1, 0]}},
            "lights": [{{"type": "directional", "direction": [0, 0, -1]}}],
            "objects": [{{"source": {{"primitive": "plane", "size": 2.0, "resolution": 4}},
                         "interpolation": interpolation, "material": material}}]}}

gpu, ref = package.load(scene()).render(), render_reference(package.load(scene())).pixels
plain = package.load(scene(tint=False)).render()
try:
    package.load(scene("gouraud"))
    refused = ""
except package.PipelineError as exc:
    refused = str(exc)
print(json.dumps({{"gpu": gpu[20, 24].tolist(), "reference": ref[20, 24].tolist(), "plain": plain[20, 24].tolist(),
                  "gpu_spread": int(np.ptp(gpu[8:32, 8:40].reshape(-1, 3), axis=0).max()), "refused": refused}}))
"""


@pytest.fixture(scope="module")
def toy():
    done = subprocess.run([sys.executable, "-c", TOY_SCRIPT], capture_output=True, text=True, cwd=ROOT, env=cli_env(),
                          timeout=300)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.strip().splitlines()[-1])


def test_a_toy_surface_input_registered_outside_the_package_renders_on_the_gpu_and_in_the_reference(toy):
    # a white plane lit head on with k_a = 0: R = C_d = white x the tint, encoded
    expected = np.rint(255 * linear_to_srgb(np.asarray(TINT))).astype(int).tolist()
    assert toy["plain"] == [255, 255, 255]
    assert toy["reference"] == expected
    assert max(abs(a - b) for a, b in zip(toy["gpu"], expected)) <= 1
    assert toy["gpu_spread"] <= 1  # the per-vertex factor reaches every pixel of the plane


def test_a_toy_surface_input_gets_the_protocols_checks(toy):
    assert "objects[0].material.tint: a tint is evaluated per pixel: use interpolation: phong, not gouraud" in toy["refused"]


FILE_KINDS = [kind for kind in SURFACE_INPUTS if kind.file_fields]


@pytest.mark.parametrize("kind", FILE_KINDS, ids=lambda kind: kind.field)
@pytest.mark.parametrize("verb", ["batch", "render", "sweep"])
def test_no_output_replaces_a_file_a_surface_input_reads(kind, verb, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    image = tmp_path / ("sheet.png" if verb == "sweep" else "scene.png")  # a name the verb writes
    Image.fromarray(np.full((4, 4, 3), 128, np.uint8)).save(image)
    (tmp_path / "scene.yaml").write_text(
        "render: {size: [20, 20]}\nobjects:\n  - source: {primitive: plane}\n"
        f"    material: {{model: lambert, {kind.field}: {{file: {image.name}}}}}\n")
    before = image.read_bytes()
    argv = {"batch": ["batch", "scene.yaml", "-o", "."], "render": ["render", "scene.yaml", "-o", "scene.png", "--force"],
            "sweep": ["sweep", "scene.yaml", "--set", "objects[0].material.diffuse=0.5,1", "-o", "."]}[verb]
    assert main(argv) == 2
    assert "the output is an input file" in capsys.readouterr().err
    assert image.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([image.name, "scene.yaml"])  # nothing written
