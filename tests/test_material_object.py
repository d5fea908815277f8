"""A material given from Python is validated on its own (``pipeline.config.material``): the same
object a pipeline file's ``material:`` gives, its problems named by the function and argument
(``apply_material material.shininess: ...``), the actor left as VTK lights it when it is invalid,
and NumPy values taken as the numbers they hold."""
from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv
from PIL import Image

import pipeline
from pipeline.analysis.lobe import lobe
from pipeline.config.material import parse_material
from pipeline.lighting import MODELS

#: One material of every model, with fields away from their defaults.
MATERIALS = {
    "lambert": {"model": "lambert", "color": "tan", "ambient": 0.2, "diffuse": 0.7},
    "phong": {"model": "phong", "color": [0.2, 0.4, 0.8], "specular": 0.5, "shininess": 30, "metal": True},
    "blinn_phong": {"model": "blinn_phong", "color": "#884422", "shininess": 64},
    "gooch": {"model": "gooch", "color": "steelblue", "specular": 0.5, "shininess": 24, "tone_space": "linear"},
    "gooch_metal": {"model": "gooch_metal", "axis": [1, 1, 0], "seed": 3},
    "anisotropic": {"model": "anisotropic", "roughness": [0.1, 0.4], "tangent": [0, 1, 0.3]},
    "measured": {"model": "measured", "tabulate": {"model": "blinn_phong", "color": "steelblue", "shininess": 16}},
    "unlit": {"model": "unlit", "color": {"temperature": 3200}},
}
SPHERE = {"source": {"primitive": "sphere"}}


def test_every_model_has_a_material_here():
    assert set(MATERIALS) == set(MODELS)


@pytest.mark.parametrize("model", MATERIALS)
def test_a_material_is_the_object_a_pipeline_file_gives_and_round_trips(model):
    material = parse_material(MATERIALS[model], "test")
    assert material == pipeline.load({"objects": [SPHERE | {"material": MATERIALS[model]}]}).objects[0].config.material
    assert parse_material(material, "test") is material  # an already validated one is taken as it is
    np.testing.assert_array_equal(lobe(material, 30, [0, 30, 60]), lobe(MATERIALS[model], 30, [0, 30, 60]))


@pytest.mark.parametrize("model", ["phong", "gooch"])
def test_a_validated_material_goes_back_into_apply_material(model):
    shots = []
    for material in (MATERIALS[model], parse_material(MATERIALS[model], "test")):
        pl = user_plotter()
        actor = pl.add_mesh(pv.Sphere(), smooth_shading=True)
        pipeline.apply_material(actor, material, renderer=pl)
        shots.append(pl.screenshot())
    np.testing.assert_array_equal(shots[0], shots[1])
    assert shots[0].std() > 5  # shaded: not one flat colour


def user_plotter() -> pv.Plotter:
    pl = pv.Plotter(off_screen=True, window_size=(80, 60))
    pl.ren_win.SetMultiSamples(0)
    return pl


@pytest.mark.parametrize("material, line", [
    ({"model": "phong", "shininess": -1}, "material.shininess: must be >= 0.0, got -1"),
    ({"model": "phong", "colour": "red"}, "material.colour: unknown key 'colour'; expected one of: texture, normal_map, bump, "
     "fluorescence, model, color, ambient, diffuse, specular, specular_color, metal, shininess"),
    ({"model": "toon"}, "material: unknown model 'toon'; choose from lambert, phong, blinn_phong, gooch, gooch_metal, "
     "anisotropic, measured, unlit"),
    ({"color": "red"}, "material: a material needs 'model', one of: lambert, phong, blinn_phong, gooch, gooch_metal, "
     "anisotropic, measured, unlit"),
    ({"model": "lambert", "color": [np.float64(2.0), 0, 0]}, "material.color: RGB components must be in 0..1 (sRGB-encoded), "
     "got [2.0, 0, 0]"),
])
def test_an_invalid_material_is_one_line_naming_the_function_and_field(material, line):
    pl = user_plotter()
    actor = pl.add_mesh(pv.Sphere(), color="tan")
    vtk_lit = pl.screenshot()
    with pytest.raises(pipeline.PipelineError) as err:
        pipeline.apply_material(actor, material, renderer=pl)
    assert str(err.value) == f"apply_material {line}"
    np.testing.assert_array_equal(pl.screenshot(), vtk_lit)  # the actor keeps VTK's lighting
    assert pl.renderer.GetActors().GetNumberOfItems() == 1

    pl = user_plotter()
    with pytest.raises(pipeline.PipelineError) as err:
        pipeline.add_mesh(pl, pv.Sphere(), material)
    assert str(err.value) == f"add_mesh {line}"
    assert pl.renderer.GetActors().GetNumberOfItems() == 0  # nothing was added

    with pytest.raises(pipeline.PipelineError) as err:
        lobe(material, 30, [0, 10])
    assert str(err.value) == f"lobe {line}"


def test_the_settings_beside_a_material_are_named_by_their_argument():
    pl = user_plotter()
    actor = pl.add_mesh(pv.Sphere())
    with pytest.raises(pipeline.PipelineError) as err:
        pipeline.apply_material(actor, {"model": "phong", "shininess": -1}, renderer=pl, color_space="srgb",
                                lights=[{"type": "laser"}], edges={"width": 0})
    assert str(err.value).splitlines() == [
        "apply_material color_space: expected 'linear' or 'display', got 'srgb'",
        "apply_material lights[0]: unknown light type 'laser'; choose from directional, point, spot",
        "apply_material material.shininess: must be >= 0.0, got -1",
        "apply_material edges.width: must be > 0.0, got 0",
    ]
    twice = [{"name": "key", "type": "directional", "direction": [0, 0, -1]}] * 2
    with pytest.raises(pipeline.PipelineError) as err:
        pipeline.apply_material(actor, {"model": "phong"}, renderer=pl, lights=twice)
    assert str(err.value).splitlines() == ["apply_material lights[0].name: light name 'key' is used twice",
                                           "apply_material lights[1].name: light name 'key' is used twice"]
    with pytest.raises(pipeline.PipelineError) as err:
        pipeline.add_mesh(pl, pv.Sphere(), {"model": "phong"}, ambient={"colour": "red"})
    assert str(err.value) == "add_mesh ambient.colour: unknown key 'colour'; expected one of: color, intensity"


DYE = {"absorption": {"wavelengths": [380, 420, 460], "values": [0, 0.8, 0]},
       "emission": {"wavelengths": [470, 520, 570], "values": [0, 1, 0]}, "quantum_yield": 0.5}


def test_a_fluorescent_material_is_checked_against_the_python_api_own_rendering():
    pl = user_plotter()
    with pytest.raises(pipeline.PipelineError) as err:
        pipeline.add_mesh(pl, pv.Sphere(), {"model": "lambert", "color": "red", "fluorescence": DYE}, color_space="display")
    assert str(err.value) == "add_mesh material.fluorescence: shades in linear light: it needs color_space 'linear'"
    infrared = DYE | {"emission": {"wavelengths": [740, 760], "values": [1, 1]}}
    with pytest.raises(pipeline.PipelineError) as err:
        lobe({"model": "lambert", "color": "red", "fluorescence": infrared}, 30, [0])
    assert str(err.value) == "lobe material.fluorescence: the emission has no power in the rendered range 380–730 nm"


def test_a_relative_file_is_read_from_the_working_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(pipeline.PipelineError) as err:
        lobe({"model": "lambert", "texture": {"file": "wood.png"}}, 30, [0])
    assert str(err.value) == "lobe material.texture.file: wood.png: texture image not found"
    Image.fromarray(np.full((4, 4, 3), 200, np.uint8)).save(tmp_path / "wood.png")
    assert lobe({"model": "lambert", "texture": {"file": "wood.png"}}, 30, [0]).shape == (1, 3)


def test_numpy_values_are_the_numbers_they_hold():
    plain = {"model": "phong", "color": [0.8, 0.5, 0.2], "shininess": 40.0, "specular": 0.5}
    numpy = {"model": "phong", "color": np.array([0.8, 0.5, 0.2]), "shininess": np.float64(40), "specular": np.float32(0.5)}
    assert parse_material(numpy, "test") == parse_material(plain, "test")
    np.testing.assert_array_equal(lobe(numpy, 30, [0, 30, 60]), lobe(plain, 30, [0, 30, 60]))
    shots = []
    for material in (plain, numpy):
        pl = user_plotter()
        pipeline.add_mesh(pl, pv.Sphere(), material, lights=[{"type": "directional", "direction": np.array([-1.0, -1, -1])}])
        shots.append(pl.screenshot())
    np.testing.assert_array_equal(shots[0], shots[1])
    assert shots[0].std() > 5  # lit: not one flat colour
