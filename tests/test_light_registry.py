"""Lights as a registry: each type knows its VTK light, its way back from one and its GLSL key.

A scene's lights reach a plotter as VTK lights (``Scene.plotter``) and come back through the
renderer when a mesh is added (``pipeline.add_mesh``): the light a VTK light was made from is
kept beside it, so what VTK cannot hold (an illuminant, blackbody or spectral colour, a spot
of 90° or more) survives, until the user changes the VTK light. A toy light type defined
here, outside the package, is registered with one line and rendered from a file and through a
plotter, against values computed here.
"""
from __future__ import annotations

import gc
import weakref
from typing import Literal

import numpy as np
import pytest
import pyvista as pv
import yaml
from pydantic import Field
from vtkmodules.vtkRenderingCore import vtkRenderer

import pipeline
from pipeline.lights import LIGHT_TYPES, Light
from pipeline.lights.vtk_frame import VtkFrame
from pipeline.lights.vtk_lights import renderer_lights, vtk_light
from pipeline.values.fields import Vec3

SIZE = [120, 90]
LAMBERT = {"model": "lambert"}


def shot(pl: pv.Plotter) -> np.ndarray:
    pl.ren_win.Render()  # screenshot() alone may return the previous frame
    return pl.screenshot(return_img=True).astype(int)


def one_sphere(name: str) -> dict:
    """configs/<name>.yaml's lights on one lambert sphere, RGB (add_mesh shades RGB), no ambient
    (add_mesh is given none), the camera fitted to the sphere."""
    with open(f"configs/{name}.yaml") as f:
        data = yaml.safe_load(f)
    data["render"].pop("spectral", None)
    data["render"]["size"] = SIZE
    data.pop("ambient", None)
    data.pop("camera", None)
    data["objects"] = [{"source": {"primitive": "sphere"}, "material": LAMBERT}]
    return data


def added(scene, mesh: pv.PolyData, material: dict) -> pv.Plotter:
    """The scene's plotter with its own objects taken away and ``mesh`` added through add_mesh."""
    pl = scene.plotter()
    pl.remove_actor(list(pl.renderer.actors.values()), render=False)
    pipeline.add_mesh(pl, mesh, material)
    return pl


def as_object(data: dict) -> np.ndarray:
    pl = pipeline.load(data).plotter()
    image = shot(pl)
    pl.close()
    return image


@pytest.mark.parametrize("name", ["colorchecker", "bunny", "fluorescence"])
def test_a_mesh_added_to_a_scene_plotter_is_lit_by_its_illuminant_and_blackbody_lights(name):
    """These files' lights have colours outside sRGB's 0..1 (an FL2 lamp, 3000 K, D65, A, a UV LED)."""
    pl = pipeline.load(f"configs/{name}.yaml").plotter()  # as the file is: spectral where it is
    pipeline.add_mesh(pl, pv.Sphere(), LAMBERT)
    shot(pl)
    pl.close()
    data = one_sphere(name)
    want = as_object(data)
    pl = added(pipeline.load(data), pv.Sphere(), LAMBERT)
    got = shot(pl)
    pl.close()
    lit = (want != want[0, 0]).any(axis=2)
    assert 0.1 < lit.mean() < 0.5 and want[lit].max() > 100  # a lit sphere
    assert np.array_equal(got, want)


def test_a_spot_wider_than_vtk_draws_stays_a_spot():
    """VTK draws a cone of 90° or more as a point light; the kept light keeps its exponent."""
    spot = {"type": "spot", "position": [0, 0, 0.8], "direction": [0, 0, -1], "cone_angle": 120, "exponent": 20}
    data = {"render": {"size": SIZE}, "lights": [spot], "objects": [{"source": {"primitive": "sphere"}, "material": LAMBERT}]}
    want = as_object(data)
    point = as_object(data | {"lights": [{"type": "point", "position": [0, 0, 0.8]}]})
    pl = added(pipeline.load(data), pv.Sphere(), LAMBERT)
    got = shot(pl)
    pl.close()
    assert np.abs(want - point).max() > 30  # the exponent shows
    assert np.array_equal(got, want)


@pytest.mark.parametrize("change", ["recolour", "move"])
def test_a_light_the_user_changes_after_plotter_is_read_from_vtk_again(change):
    """bunny.yaml's lights: the warm fill (3000 K) recoloured red, or the white key turned; each
    then lights as VTK says (as a plain sRGB colour), the other as the file says."""
    data = one_sphere("bunny")
    pl = added(pipeline.load(data), pv.Sphere(), LAMBERT)
    before = shot(pl)
    lights = pl.renderer.GetLights()
    if change == "recolour":
        lights.GetItemAsObject(1).SetColor(1.0, 0.0, 0.0)
        data["lights"][1]["color"] = "red"
    else:
        lights.GetItemAsObject(0).SetPosition(0.0, 1.0, 1.0)  # towards the focal point, the origin
        data["lights"][0]["direction"] = [0, -1, -1]
    got = shot(pl)
    pl.close()
    want = as_object(data)
    assert np.abs(got - before).max() > 20
    assert np.abs(got - want).max() <= 1


def test_a_blackbody_light_the_user_only_moves_keeps_its_colour():
    """bunny.yaml's warm fill (3000 K: outside sRGB's 0..1) turned after plotter(): its colour is
    the file's, not refused as a VTK colour, and it lights as the turned file light does."""
    data = one_sphere("bunny")
    pl = added(pipeline.load(data), pv.Sphere(), LAMBERT)
    before = shot(pl)
    pl.renderer.GetLights().GetItemAsObject(1).SetPosition(0.0, 1.0, 1.0)  # towards the origin
    data["lights"][1]["direction"] = [0, -1, -1]
    got = shot(pl)
    pl.close()
    want = as_object(data)
    assert np.abs(got - before).max() > 20
    assert np.abs(got - want).max() <= 1


def test_a_camera_frame_light_is_placed_for_the_current_camera_as_vtk_places_it():
    """VTK's camera-light frame is in units of the camera's distance: after a dolly, the kept
    light sits where VTK's own light reads back from, and keeps its colour."""
    light = LIGHT_TYPES["point"].model_validate(
        {"type": "point", "position": [0.5, 0.5, -1], "frame": "camera", "falloff": "inverse", "color": "tan"})
    pl = pv.Plotter(off_screen=True, window_size=SIZE, lighting=None)
    pl.camera_position = [(0, 1, 6), (0, 0, 0), (0, 1, 0)]
    pl.renderer.AddLight(vtk_light(light, pl.camera.distance))
    pl.renderer.AddLight(light.to_vtk(pl.camera.distance))  # VTK's light alone: read from VTK
    pl.add_mesh(pv.Sphere())
    pl.camera.Dolly(1.5)
    shot(pl)
    kept, read = renderer_lights(pl.renderer)
    pl.close()
    assert kept is not light and kept.color is light.color  # re-placed, and kept
    assert np.allclose(kept.position, read.position, atol=1e-12)
    assert np.allclose(kept.position, np.asarray(light.position) / 1.5)


def test_the_kept_light_lives_as_long_as_its_vtk_light():
    light = LIGHT_TYPES["directional"].model_validate({"type": "directional", "direction": [0, 0, -1], "color": {"illuminant": "A"}})
    alive = weakref.ref(light)
    renderer = vtkRenderer()
    renderer.AddLight(vtk_light(light, 5.0))
    gc.collect()  # no Python reference to the VTK light is left: VTK's wrapper keeps what was set on it
    assert renderer_lights(renderer) == [light]
    del light
    gc.collect()
    assert alive() is not None
    del renderer
    gc.collect()
    assert alive() is None


class AttenuatedLight(Light):
    """A toy light type: a point light with VTK's own attenuation ``1/(c + l·r + q·r²)``, all three terms."""

    kind = "attenuated"
    type: Literal["attenuated"]
    position: Vec3
    attenuation: tuple[float, float, float] = Field(strict=False, description="c, l, q")

    def glsl(self, i):
        return (f"sp_LightSample sp_sample_{i}(vec3 p) {{\n  vec3 d = sp_L{i}_pos - p;\n  float r = length(d);\n"
                f"  return sp_LightSample(d / r, sp_L{i}_E / dot(sp_L{i}_att, vec3(1.0, r, r * r)));\n}}\n")

    def static_uniforms(self, i, color_space):
        return super().static_uniforms(i, color_space) | {f"sp_L{i}_att": self.attenuation}

    def view_uniforms(self, i, view):
        return {f"sp_L{i}_pos": tuple(float(c) for c in self.in_view(view, point=self.position))}

    def to_vtk(self, camera_distance):
        frame = VtkFrame(self.frame, camera_distance)
        out = frame.new_light(self.color, self.intensity)
        out.SetPositional(True)
        out.SetPosition(*frame.to_vtk(self.position))
        out.SetConeAngle(180.0)
        out.SetAttenuationValues(*self.attenuation)
        return out

    @classmethod
    def from_vtk(cls, light, reading):
        if not light.GetPositional() or light.GetConeAngle() < 90:
            return None
        return cls.model_validate(reading.fields() | {
            "type": cls.kind, "position": list(reading.position), "attenuation": light.GetAttenuationValues()})


@pytest.fixture
def toy():
    with pytest.MonkeyPatch.context() as mp:
        mp.setitem(LIGHT_TYPES, AttenuatedLight.kind, AttenuatedLight)  # the one line that registers it
        yield AttenuatedLight


W = 41  # odd: the middle pixel's centre is the plane's centre
PLANE_SCENE = {
    "render": {"size": [W, W]},
    "camera": {"position": [0, 0, 10], "focal_point": [0, 0, 0], "projection": "parallel", "parallel_scale": 1},
    "lights": [{"type": "attenuated", "position": [0, 0, 1], "attenuation": [0.2, 0.3, 0.5], "intensity": 0.8}],
    "objects": [{"source": {"primitive": "plane", "size": 2}, "material": {"model": "lambert", "color": "white", "ambient": 0}}],
}
COLUMNS = [20, 25, 30, 35, 40]


def expected_row(light_xy: tuple[float, float]) -> np.ndarray:
    """The middle row's pixels at COLUMNS, computed here: a white lambert plane at z = 0 seen
    from +z (pixel centres 2/41 apart), lit by the toy light 1 above ``light_xy``, sRGB-encoded."""
    x = (np.array(COLUMNS) + 0.5) * 2 / W - 1
    d = np.stack([light_xy[0] - x, np.full_like(x, light_xy[1]), np.ones_like(x)], axis=1)
    r = np.linalg.norm(d, axis=1)
    c, l, q = PLANE_SCENE["lights"][0]["attenuation"]
    linear = 0.8 / (c + l * r + q * r * r) * (1.0 / r)  # E · max(n·l, 0), n = +z
    encoded = np.where(linear <= 0.0031308, 12.92 * linear, 1.055 * linear ** (1 / 2.4) - 0.055)
    return np.round(255 * encoded)


def middle_row(image: np.ndarray) -> np.ndarray:
    return image[W // 2, COLUMNS, 0]


def test_a_light_type_registered_from_outside_renders_from_a_file(toy):
    image = pipeline.load(PLANE_SCENE).render()
    assert np.abs(middle_row(image.astype(int)) - expected_row((0.0, 0.0))).max() <= 1
    assert pipeline.load(PLANE_SCENE).config.lights[0].glsl_key() == ("attenuated",)


def test_a_light_type_registered_from_outside_goes_through_a_plotter_and_back(toy):
    """Kept beside its VTK light while unchanged; moved by the user, read back by its own from_vtk
    (the built-in point type refuses VTK's mixed attenuation terms)."""
    scene = pipeline.load(PLANE_SCENE)
    pl = added(scene, pv.Plane(i_size=2, j_size=2), {"model": "lambert", "color": "white", "ambient": 0})
    assert np.array_equal(shot(pl), scene.render())
    assert np.abs(middle_row(shot(pl)) - expected_row((0.0, 0.0))).max() <= 1
    pl.renderer.GetLights().GetItemAsObject(0).SetPosition(0.5, 0.25, 1.0)
    moved = shot(pl)
    (read,) = renderer_lights(pl.renderer)
    pl.close()
    assert isinstance(read, toy) and read.attenuation == (0.2, 0.3, 0.5)
    assert np.abs(middle_row(moved) - expected_row((0.5, 0.25))).max() <= 1


def test_the_schema_of_a_file_lists_a_registered_light_type(toy):
    from pipeline.config.schema import json_schema

    assert "AttenuatedLight" in json_schema()["$defs"]
    with pytest.raises(pipeline.PipelineError, match=r"lights\[0\]\.attenuation: required field is missing"):
        pipeline.load(PLANE_SCENE | {"lights": [{"type": "attenuated", "position": [0, 0, 1]}]})
