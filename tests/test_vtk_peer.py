"""Peer check against VTK's own lighting: in ``color_space: display`` (VTK's legacy behaviour)
shadepipe's Lambert and Phong under directional, point and spot lights give VTK's pixels.

VTK's built-in fragment lighting (vtkOpenGLPolyDataMapper) sums, per light,
``df = max(n·l, 0)`` and ``sign(df)·max(r·v, 1e-5)^p`` with VTK's attenuation
``1/(c + l r + q r²)`` and cone ``dot ≥ cos(angle) → dot^exponent``: the same formulas as
docs/models.md, so the same mesh under the same camera must render the same, give or take rounding.
"""
import numpy as np
import pytest
import pyvista as pv
from vtkmodules.vtkRenderingCore import vtkLight

import pipeline

SIZE = (160, 120)
ATTENUATION = {"none": (1, 0, 0), "inverse": (0, 1, 0), "inverse_square": (0, 0, 1)}


def vtk_light(spec: dict) -> vtkLight:
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetColor(*pipeline.values.colors.parse_color(spec.get("color", "white")).encoded)
    light.SetIntensity(spec.get("intensity", 1.0))
    if spec["type"] == "directional":
        light.SetPositional(False)
        light.SetPosition(*(-np.asarray(spec["direction"], float)))
        light.SetFocalPoint(0, 0, 0)
        return light
    light.SetPositional(True)
    light.SetPosition(*spec["position"])
    light.SetAttenuationValues(*ATTENUATION[spec.get("falloff", "none")])
    if spec["type"] == "spot":
        light.SetFocalPoint(*(np.asarray(spec["position"]) + np.asarray(spec["direction"])))
        light.SetConeAngle(spec["cone_angle"])
        light.SetExponent(spec["exponent"])
    else:
        light.SetConeAngle(180)  # VTK: a positional light with a cone of 90° or more is a point light
    return light


def render_both(material: dict, lights: list[dict]):
    scene = pipeline.load({
        "render": {"size": list(SIZE), "background": "black", "color_space": "display"},
        "camera": {"position": [0, 0, 4], "focal_point": [0, 0, 0], "view_angle": 30},
        "lights": lights,
        "objects": [{"source": {"primitive": "sphere", "radius": 1, "resolution": 96}, "material": material}],
    })
    ours = scene.render()
    pl = pv.Plotter(off_screen=True, window_size=SIZE, lighting=None)
    pl.ren_win.SetMultiSamples(0)
    pl.set_background("black")
    actor = pl.add_mesh(scene.objects[0].mesh, smooth_shading=True)
    prop = actor.GetProperty()
    prop.SetColor(*pipeline.values.colors.parse_color(material["color"]).encoded)
    prop.SetAmbient(0.0)
    prop.SetDiffuse(material.get("diffuse", 1.0))
    prop.SetSpecular(material.get("specular", 0.0))
    prop.SetSpecularColor(1.0, 1.0, 1.0)
    prop.SetSpecularPower(material.get("shininess", 1.0))
    for spec in lights:
        pl.renderer.AddLight(vtk_light(spec))
    pl.camera_position = [(0, 0, 4), (0, 0, 0), (0, 1, 0)]
    pl.camera.view_angle = 30
    theirs = pl.screenshot(return_img=True)
    pl.close()
    return ours, theirs


LIGHTS = {
    "directional": [{"type": "directional", "direction": [-1, -1, -1]}],
    "two_coloured": [{"type": "directional", "direction": [-1, -1, -1], "color": "orange", "intensity": 0.7},
                     {"type": "directional", "direction": [1, 0.2, -0.5], "color": "skyblue", "intensity": 0.5}],
    "point_none": [{"type": "point", "position": [1.5, 1.5, 2.5]}],
    "point_inverse": [{"type": "point", "position": [1.5, 1.5, 2.5], "falloff": "inverse", "intensity": 3}],
    "point_inverse_square": [{"type": "point", "position": [1.5, 1.5, 2.5], "falloff": "inverse_square", "intensity": 9}],
    "spot": [{"type": "spot", "position": [0.5, 1.0, 3.0], "direction": [-0.2, -0.35, -1], "cone_angle": 20, "exponent": 4}],
}
MATERIALS = {
    "lambert": {"model": "lambert", "color": "tan", "ambient": 0},
    "phong": {"model": "phong", "color": "steelblue", "ambient": 0, "specular": 0.5, "shininess": 20},
}


@pytest.mark.parametrize("lights", LIGHTS, ids=str)
@pytest.mark.parametrize("material", MATERIALS, ids=str)
def test_display_mode_matches_vtk_lighting(material, lights):
    ours, theirs = render_both(MATERIALS[material], LIGHTS[lights])
    diff = np.abs(ours.astype(int) - theirs)
    assert np.any(theirs > 0), "VTK rendered nothing"
    assert diff.max() <= 1, (diff.max(), (diff > 1).sum())  # one level of 8-bit rounding
