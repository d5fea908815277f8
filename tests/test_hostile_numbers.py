"""Numbers too large for the arithmetic they meet: lamp spectra and fluorescent emissions near
1e308 (their sums overflowed: warnings, a ``nan.0`` shader that failed to compile, a dropped
emission), integers no float holds (Python refused to read a 5,000-digit one with a traceback)
in a file, a mapping and ``sweep --set``, and OBJ face indices past int64."""
from __future__ import annotations

import numpy as np
import pytest

import pipeline
from tests.conftest import run_cli
from tests.test_fluorescence import GREEN_DYE, GREY, plane_scene

BIG = "9" * 5000


def lamp_scene(values: list[float], bands: int | None) -> str:
    spectral = f", spectral: {{bands: {bands}}}" if bands else ""
    return (f"render: {{size: [40, 30]{spectral}}}\n"
            f"lights: [{{type: directional, direction: [0, 0, -1], color: {{spectrum: {{wavelengths: [380, 730], "
            f"values: {values}}}}}}}]\nobjects: [{{source: {{primitive: sphere, resolution: 8}}}}]\n")


@pytest.mark.parametrize("bands", [None, 6])
def test_a_lamp_spectrum_near_1e308_renders_as_the_same_lamp_at_1(tmp_path, bands):
    """The lamp is normalised to Y = 1: its scale must not matter (before: overflow warnings on
    stderr and, spectrally, a shader with ``nan.0`` literals that failed to compile, exit 1)."""
    pictures = []
    for k, values in enumerate(([1e308, 1.7e308], [1.0, 1.7])):
        scene = tmp_path / f"s{k}.yaml"
        scene.write_text(lamp_scene(values, bands))
        result = run_cli("render", scene, "-o", tmp_path / f"s{k}.png")
        assert (result.returncode, result.stderr) == (0, "")
        pictures.append((tmp_path / f"s{k}.png").read_bytes())
    assert pictures[0] == pictures[1]


@pytest.mark.parametrize("bands", [31, None])
def test_a_fluorescent_emission_near_1e308_gives_the_same_picture_as_at_1(bands):
    """ê = e / Σ e (docs/README.md#fluorescence): the emission's scale must not matter (before, in
    RGB its sum overflowed and the emission was dropped: a grey patch, not a green one)."""
    def render(scale: float) -> np.ndarray:
        dye = GREEN_DYE | {"emission": {"wavelengths": [470, 500, 540, 570], "values": [0, scale, scale, 0]}}
        return pipeline.load(plane_scene({"color": GREY, "fluorescence": dye}, {"illuminant": "D65"}, bands)).render()

    at_one = render(1.0)
    assert at_one[4, 4, 1] > at_one[4, 4, 0] + 100  # green: the dye glows
    assert np.array_equal(render(1.7e308), at_one)


@pytest.mark.parametrize("field, text, path, line", [
    ("radius", f"{{primitive: sphere, radius: {BIG}}}", "objects[0].source.radius", 3),
    ("resolution", f"{{primitive: sphere, resolution: -{BIG}}}", "objects[0].source.resolution", 3),
    ("color", "{primitive: sphere}\n    material: {model: lambert, color: [" + "1" * 400 + ", 0, 0]}",
     "objects[0].material.color[0]", 4),
])
def test_an_integer_no_float_holds_in_a_file_is_a_located_error(tmp_path, field, text, path, line):
    scene = tmp_path / "s.yaml"
    scene.write_text(f"render: {{size: [40, 30]}}\nobjects:\n  - source: {text}\n")
    result = run_cli("validate", scene)
    assert result.returncode == 2
    digits = 400 if field == "color" else 5000
    assert result.stderr.startswith(f"{scene}:{line} {path}: a number too large: '")
    assert result.stderr.endswith(f" ({digits} digits; a number is at most 1.8e+308)\n")
    assert len(result.stderr.splitlines()) == 1 and len(result.stderr) < 300


def test_an_integer_no_float_holds_in_a_mapping_is_a_located_error():
    with pytest.raises(pipeline.PipelineError) as error:
        pipeline.load({"objects": [{"source": {"primitive": "sphere"}, "material": {"model": "lambert", "color": [10**5000, 0, 0]}}]})
    assert [str(p) for p in error.value.problems] == [
        "<dict> objects[0].material.color: RGB components must be in 0..1 (sRGB-encoded), got [an integer of about 5001 digits, 0, 0]"]


def test_an_integer_no_float_holds_in_sweep_set_is_a_located_error(tmp_path):
    scene = tmp_path / "s.yaml"
    scene.write_text("render: {size: [40, 30]}\nobjects:\n  - source: {primitive: sphere, resolution: 8}\n")
    result = run_cli("sweep", scene, "--set", f"objects[0].source.radius=1,{BIG}", "-o", tmp_path / "out")
    assert result.returncode == 2
    assert result.stderr.startswith("--set objects[0].source.radius=1,9999")
    assert "...: value 2: a number too large: '9999" in result.stderr
    assert len(result.stderr.splitlines()) == 1 and len(result.stderr) < 300
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("index", ["99999999999999999999999", "-99999999999999999999999", BIG])
def test_an_obj_index_past_int64_is_a_located_error(tmp_path, index):
    (tmp_path / "t.obj").write_text(f"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 {index}\n")
    scene = tmp_path / "s.yaml"
    scene.write_text("render: {size: [40, 30]}\nobjects:\n  - source: {file: t.obj}\n")
    result = run_cli("render", scene, "-o", tmp_path / "o.png")
    assert result.returncode == 2
    shown = index if len(index) <= 80 else index[:77] + "..."
    assert result.stderr == (f"{scene}:3 objects[0].source: cannot read mesh file {tmp_path / 't.obj'}: 1 face corner(s) "
                             f"name a vertex that does not exist, the first {shown} (the file has 3 vertices: indices 1..3)\n")


@pytest.mark.parametrize("value", [float("nan"), float("inf"), 1e39])
def test_no_value_float32_does_not_hold_reaches_a_shader(value):
    """The last guards between the values and the GPU: no ``nan.0`` literal (it failed to compile)
    and no uniform set to what float32 makes infinite; a uniform dict with one is not set at all."""
    from vtkmodules.vtkRenderingOpenGL2 import vtkOpenGLUniforms

    from pipeline.shaders.binding import set_uniforms
    from pipeline.shaders.snippets import glsl_float

    with pytest.raises(ValueError, match="not a finite float32"):
        glsl_float(value)
    uniforms = vtkOpenGLUniforms()
    with pytest.raises(ValueError, match=r"the shader value sp_b would be .*, not a finite float32"):
        set_uniforms(uniforms, {"sp_a": 1.0, "sp_b": (0.0, value, 0.0)})
    assert uniforms.GetNumberOfUniforms() == 0
