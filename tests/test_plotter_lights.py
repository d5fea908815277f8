"""apply_material lit by the plotter's own lights, against VTK lighting the same actor.

One actor in one plotter: VTK's pixels, then shadepipe's phong (``color_space: display``,
VTK's legacy behaviour) with the same lights read from the plotter, then VTK's again after
``remove_material``. VTK's general lighting path is docs/models.md's phong (tests/test_vtk_peer.py),
so the two agree to one 8-bit level (measured on llvmpipe: identical pixels in every case but
the positional spot, which differs by 1 level on under 0.01 % of pixels).

VTK draws a *lone headlight* by a shortcut: ``df = n_z``, ``sf = n_z^p`` (a Blinn highlight
for a viewer at infinity), not Phong. Its diffuse part is exact, so lambert is compared with
the shortcut; phong with a highlight is compared with VTK's general path, which VTK takes once
a second light (here of intensity 0) is on. (Phong against the shortcut differs by up to 72
levels in the highlight.)
"""
import numpy as np
import pytest
import pyvista as pv
from vtkmodules.vtkRenderingCore import vtkLight

import pipeline
from pipeline.values.colors import parse_color

SIZE = (160, 120)
PHONG = {"model": "phong", "color": "steelblue", "ambient": 0, "specular": 0.5, "shininess": 20}
LAMBERT = {"model": "lambert", "color": "tan", "ambient": 0}


def plotter(lighting=None) -> pv.Plotter:
    pl = pv.Plotter(off_screen=True, window_size=SIZE, lighting=lighting)
    pl.ren_win.SetMultiSamples(0)  # pixels are compared (PyVista's default is 4 or 8 samples)
    pl.set_background("black")
    return pl


def vtk_lit_sphere(pl: pv.Plotter, material: dict) -> pv.Actor:
    """A sphere whose VTK property matches ``material`` (ambient 0, white highlight)."""
    actor = pl.add_mesh(pv.Sphere(radius=1, theta_resolution=96, phi_resolution=96), smooth_shading=True)
    prop = actor.GetProperty()
    prop.SetColor(*parse_color(material["color"]).encoded)
    prop.SetAmbient(0.0)
    prop.SetDiffuse(material.get("diffuse", 1.0))
    prop.SetSpecular(material.get("specular", 0.0))
    prop.SetSpecularColor(1.0, 1.0, 1.0)
    prop.SetSpecularPower(material.get("shininess", 1.0))
    pl.camera_position = [(0, 0.4, 4), (0, 0, 0), (0, 1, 0)]
    pl.camera.view_angle = 30
    return actor


def shot(pl: pv.Plotter) -> np.ndarray:
    pl.ren_win.Render()  # screenshot() alone may return the previous frame
    return pl.screenshot(return_img=True).astype(int)


def assert_same(ours: np.ndarray, theirs: np.ndarray) -> None:
    assert (theirs > 0).any(), "VTK rendered nothing"
    diff = np.abs(ours - theirs)
    assert diff.max() <= 1, (diff.max(), (diff > 1).sum())  # one level of 8-bit rounding


def scene_light(**kw) -> pv.Light:
    return pv.Light(light_type="scene light", **kw)


def positional_spot() -> pv.Light:
    light = scene_light(position=(0.8, 1.5, 2.5), focal_point=(0, 0, 0), color="lightyellow", intensity=6.0,
                        positional=True, cone_angle=25, exponent=3)
    light.attenuation_values = (0, 0, 1)  # 1/r²: inverse_square
    return light


def positional(attenuation, cone_angle=90.0, **kw) -> pv.Light:
    """A positional light that is no spot (VTK: a cone of 90° or more), with these attenuation terms."""
    light = scene_light(position=(1.2, 1.6, 2.2), focal_point=(0, 0, 0), positional=True, cone_angle=cone_angle, **kw)
    light.attenuation_values = attenuation
    return light


def transformed() -> pv.Light:
    """A scene light placed by its own transform matrix (VTK lights by the transformed position)."""
    light = scene_light(position=(0, 0, 3), focal_point=(0, 0, 0), color="orange", intensity=0.9)
    light.transform_matrix = np.array([[1, 0, 0, 1.5], [0, 1, 0, 1.0], [0, 0, 1, 0], [0, 0, 0, 1]], dtype=float)
    return light


CASES = {
    "headlight_lambert": (LAMBERT, [pv.Light(light_type="headlight")]),
    "headlight_phong": (PHONG, [pv.Light(light_type="headlight"), scene_light(intensity=0.0)]),
    "scene_light": (PHONG, [scene_light(position=(2, 3, 1.5), focal_point=(0, 0, 0), color="orange", intensity=0.8)]),
    "positional_spot": (PHONG, [positional_spot()]),
    "camera_light_and_off_light": (PHONG, [pv.Light(light_type="camera light", position=(1, 1, 1), intensity=0.9),
                                            scene_light(position=(0, -3, 1), color="red", intensity=5.0)]),
    "light_kit": (PHONG, "light kit"),
    "scaled_attenuation": (PHONG, [positional((0, 0, 2.5), intensity=12.0)]),  # inverse_square at 12 / 2.5
    "positional_cone_90": (PHONG, [positional((1, 0, 0), intensity=0.8)]),  # a point light, not a spot
    "transformed_light": (PHONG, [transformed()]),
}


@pytest.mark.parametrize("case", CASES)
def test_phong_under_the_plotters_lights_gives_vtks_pixels(case):
    material, lights = CASES[case]
    pl = plotter("light kit" if lights == "light kit" else None)
    for light in [] if lights == "light kit" else lights:
        pl.add_light(light)
    if case == "camera_light_and_off_light":
        pl.renderer.lights[1].switch_off()
    actor = vtk_lit_sphere(pl, material)
    theirs = shot(pl)
    pipeline.apply_material(actor, material, renderer=pl, color_space="display")
    ours = shot(pl)
    assert_same(ours, theirs)
    pipeline.remove_material(actor)
    assert np.array_equal(shot(pl), theirs)  # VTK's own lighting again, to the bit
    pl.close()


def test_lights_the_user_moves_recolours_adds_or_switches_still_count():
    pl = plotter()
    key = scene_light(position=(2, 3, 1.5), intensity=0.9)
    pl.add_light(key)
    actor = vtk_lit_sphere(pl, PHONG)
    binding = pipeline.apply_material(actor, PHONG, renderer=pl, color_space="display")
    shader = actor.GetShaderProperty()
    built = shader.GetShaderMTime()
    steps = [
        lambda: setattr(key, "position", (-2, 1, 2)),
        lambda: setattr(key, "diffuse_color", "skyblue"),
        lambda: pl.camera.Azimuth(40),
    ]
    for step in steps:  # values only: the shader is not rebuilt
        step()
        ours = shot(pl)
        assert shader.GetShaderMTime() == built
        pipeline.remove_material(actor)
        theirs = shot(pl)
        binding = pipeline.apply_material(actor, PHONG, renderer=pl, color_space="display")
        built = shader.GetShaderMTime()
        assert_same(ours, theirs)
    pl.add_light(positional_spot())  # one more light, of another kind: a new shader, same pixels as VTK's
    ours = shot(pl)
    assert len(binding.shader.lights) == 2 and binding.shader.lights[1].kind == "spot"
    pipeline.remove_material(actor)
    assert_same(ours, shot(pl))
    pipeline.apply_material(actor, PHONG, renderer=pl, color_space="display")
    key.switch_off()
    ours = shot(pl)
    pipeline.remove_material(actor)
    assert_same(ours, shot(pl))
    pl.close()


def test_a_light_with_mixed_attenuation_is_an_input_error_naming_it():
    pl = plotter()
    pl.add_light(pv.Light(light_type="headlight"))
    light = scene_light(position=(1, 1, 1), positional=True)
    light.attenuation_values = (1, 0.5, 0)
    pl.add_light(light)
    actor = pl.add_mesh(pv.Sphere())
    with pytest.raises(pipeline.PipelineError, match=r"apply_material renderer.lights\[1\]: attenuation values"):
        pipeline.apply_material(actor, PHONG, renderer=pl)
    pl.close()


def test_a_light_given_mixed_attenuation_later_warns_once_naming_it_and_keeps_the_last_lights(capfd):
    """``L.attenuation_values = (1, 0.5, 0.1)`` after apply_material: at the next render one
    warning names the light, no traceback from the render callback, the last good picture stays;
    a readable value again is followed."""
    pl = plotter(lighting="none")
    light = positional((0, 0, 1), intensity=4.0)
    pl.add_light(light)
    pipeline.apply_material(vtk_lit_sphere(pl, LAMBERT), LAMBERT, renderer=pl)
    before = shot(pl)
    light.attenuation_values = (1, 0.5, 0.1)
    with pytest.warns(RuntimeWarning) as said:
        during = shot(pl)
        again = shot(pl)
    assert [str(w.message) for w in said] == [
        "apply_material renderer.lights[0]: attenuation values (1, 0.5, 0.1) have no shadepipe falloff: give exactly one "
        "non-zero, positive term ((1, 0, 0) none, (0, 1, 0) inverse, (0, 0, 1) inverse_square, or a multiple); "
        "the last good lights are kept"]
    np.testing.assert_array_equal(during, before)
    np.testing.assert_array_equal(again, before)
    light.attenuation_values = (1, 0, 0)  # no falloff: brighter than 1/r² at r ≈ 3
    assert shot(pl).sum() > before.sum() * 1.2
    assert "Traceback" not in capfd.readouterr().err
    pl.close()


def test_a_shader_that_fails_to_compile_raises_at_apply_and_leaves_vtks_lighting():
    pl = plotter()
    pl.add_light(pv.Light(light_type="headlight"))
    actor = vtk_lit_sphere(pl, LAMBERT)
    theirs = shot(pl)
    # another feature declaring one of shadepipe's uniform names: GLSL rejects the redeclaration
    actor.add_shader_replacement("fragment", "//VTK::Color::Dec", "//VTK::Color::Dec\nuniform vec3 sp_Cd;\n")
    with pytest.raises(pipeline.ShaderCompileError, match="sp_Cd"):
        pipeline.apply_material(actor, LAMBERT, renderer=pl, color_space="display")
    actor.clear_shader_replacements(_feature_name="_user")
    assert np.array_equal(shot(pl), theirs)
    pl.close()


def test_coexists_with_pyvistas_camera_distortion():
    """PyVista's camera distortion keeps its vertex replacement (keyed by feature) beside
    shadepipe's; both show: the distorted shadepipe image equals the distorted VTK one."""
    pl = plotter()
    pl.add_light(scene_light(position=(2, 3, 1.5)))
    actor = vtk_lit_sphere(pl, PHONG)
    plain = shot(pl)
    pl.enable_camera_distortion((0.5, 0.2, 0.0, 0.0))
    theirs = shot(pl)
    assert np.abs(theirs - plain).max() > 100  # the distortion shows
    pipeline.apply_material(actor, PHONG, renderer=pl, color_space="display")
    ours = shot(pl)
    assert set(actor._shader_replacements) == {"camera_distortion", "shadepipe"}
    assert_same(ours, theirs)
    pipeline.remove_material(actor)
    assert set(actor._shader_replacements) == {"camera_distortion"}
    assert np.array_equal(shot(pl), theirs)
    pl.close()


def test_plain_vtk_lights_and_actors_work_too():
    """A bare vtkActor (no PyVista bookkeeping) under a bare vtkLight: the direct VTK path."""
    from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper

    pl = plotter()
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPosition(1, 2, 3)
    light.SetFocalPoint(0, 0, 0)
    pl.renderer.AddLight(light)
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(pv.Sphere(radius=1, theta_resolution=96, phi_resolution=96))
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetInterpolationToPhong()
    prop = actor.GetProperty()
    prop.SetColor(*parse_color("steelblue").encoded)  # also the specular colour: white again below
    prop.SetSpecularColor(1.0, 1.0, 1.0)
    prop.SetAmbient(0.0)
    prop.SetSpecular(0.5)
    prop.SetSpecularPower(20.0)
    pl.renderer.AddActor(actor)
    pl.camera_position = [(0, 0.4, 4), (0, 0, 0), (0, 1, 0)]
    pl.camera.view_angle = 30
    theirs = shot(pl)
    pipeline.apply_material(actor, PHONG, renderer=pl, color_space="display")
    assert_same(shot(pl), theirs)
    pipeline.remove_material(actor)
    assert np.array_equal(shot(pl), theirs)
    pl.close()


def test_another_feature_replacing_the_lighting_is_an_input_error():
    pl = plotter()
    actor = pl.add_mesh(pv.Sphere())
    actor.add_shader_replacement("fragment", "//VTK::Light::Impl", "fragOutput0 = vec4(1.0);\n")
    with pytest.raises(pipeline.PipelineError, match="apply_material actor: Shader replacement conflict: feature '_user'"):
        pipeline.apply_material(actor, LAMBERT, renderer=pl)
    assert set(actor._shader_replacements) == {"_user"}
    pl.close()


ROUND_TRIP = [
    {"type": "directional", "direction": [-1, -2, -3], "color": "orange", "intensity": 0.7},
    {"type": "directional", "direction": [0.3, 0, -1], "frame": "camera"},
    {"type": "point", "position": [1, 2, 3], "falloff": "inverse", "intensity": 4},
    {"type": "point", "position": [0.5, 0.5, -1], "frame": "camera", "falloff": "inverse_square", "intensity": 9},
    {"type": "spot", "position": [0, 3, 1], "direction": [0, -1, -0.2], "cone_angle": 35, "exponent": 8,
     "color": [0.2, 0.4, 1.0]},
    {"type": "spot", "position": [1, 0, 0], "direction": [-1, 0, -1], "cone_angle": 20, "frame": "camera"},
]


@pytest.mark.parametrize("spec", ROUND_TRIP, ids=lambda s: f"{s['type']}-{s.get('frame', 'world')}")
def test_a_scene_light_given_to_vtk_reads_back_as_itself(spec):
    from pipeline.lights import LIGHT_TYPES
    from pipeline.lights.vtk_lights import renderer_lights

    light = LIGHT_TYPES[spec["type"]].model_validate(spec)
    pl = plotter()
    pl.camera_position = [(0, 1, 6), (0, 0, 0), (0, 1, 0)]
    pl.renderer.AddLight(light.to_vtk(pl.camera.distance))  # VTK's light alone: read back from VTK
    (back,) = renderer_lights(pl.renderer)
    pl.close()
    assert (back.kind, back.frame, getattr(back, "falloff", None)) == (light.kind, light.frame, getattr(light, "falloff", None))
    assert back.intensity == pytest.approx(light.intensity)
    assert np.allclose(back.color.encoded, light.color.encoded)
    for name in ("direction", "position"):
        if hasattr(light, name):
            want, got = np.asarray(getattr(light, name)), np.asarray(getattr(back, name))
            if name == "direction":
                want, got = want / np.linalg.norm(want), got / np.linalg.norm(got)
            assert np.allclose(got, want, atol=1e-9), name
    if light.kind == "spot":
        assert (back.cone_angle, back.exponent) == (light.cone_angle, light.exponent)


def test_remove_material_undoes_a_swapped_mapper_and_an_added_tangent_field():
    """A Ward material with a curvature tangent swaps PyVista's mapper and adds a Tangent array;
    applying twice replaces, and remove_material puts mapper, mesh and pixels back."""
    pl = plotter()
    pl.add_light(scene_light(position=(2, 3, 1.5)))
    actor = vtk_lit_sphere(pl, PHONG)
    theirs = shot(pl)
    mapper = actor.GetMapper()
    ward = {"model": "anisotropic", "color": "silver", "specular": 0.6, "tangent": "curvature"}
    pipeline.apply_material(actor, ward, renderer=pl)
    first = shot(pl)
    pipeline.apply_material(actor, ward, renderer=pl)  # replaces: the same picture, not a second layer
    assert np.array_equal(shot(pl), first)
    assert actor.GetMapper() is not mapper and np.abs(first - theirs).max() > 30
    pipeline.remove_material(actor)
    assert actor.GetMapper() is mapper
    assert not mapper.GetInput().GetPointData().HasArray("Tangent")
    assert np.array_equal(shot(pl), theirs)
    pl.close()


@pytest.mark.parametrize("material", [{"model": "gooch", "color": "tan"}, {"model": "unlit", "color": "tan"}, PHONG],
                         ids=lambda m: m["model"])
def test_camera_moves_under_the_light_kit_do_not_rebuild_the_shader(material):
    """Models that take only the key light (gooch) or none (unlit) are handed fewer lights than
    the plotter has; that is no change of layout."""
    pl = plotter("light kit")
    actor = vtk_lit_sphere(pl, PHONG)
    pipeline.apply_material(actor, material, renderer=pl)
    shot(pl)
    built = actor.GetShaderProperty().GetShaderMTime()
    for _ in range(3):
        pl.camera.Azimuth(30)
        shot(pl)
    assert actor.GetShaderProperty().GetShaderMTime() == built
    pl.close()


def test_a_negative_plotter_light_is_never_gooch_s_key_light():
    """The key light is the brightest by signed power: a strong negative light (it darkens)
    is not it, and gooch draws as under the positive light alone."""
    def render(lights):
        pl = plotter()
        for light in lights:
            pl.add_light(light)
        actor = vtk_lit_sphere(pl, LAMBERT)
        pipeline.apply_material(actor, {"model": "gooch", "color": "tan"}, renderer=pl, edges={"silhouette": False, "crease": False})
        image = shot(pl)
        pl.close()
        return image

    positive = scene_light(position=(2, 3, 1.5), focal_point=(0, 0, 0), intensity=1.0)
    negative = scene_light(position=(-3, -1, 2), focal_point=(0, 0, 0), intensity=-3.0)
    alone = render([scene_light(position=(2, 3, 1.5), focal_point=(0, 0, 0), intensity=1.0)])
    assert np.abs(render([negative, positive]) - alone).max() <= 1
