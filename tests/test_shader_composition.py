"""The composed shader holds only what the scene uses, and frame-to-frame changes never rebuild it."""
import re

import numpy as np
import pytest
import pyvista as pv

import pipeline


def shader_of(material, scene_lights, ambient=None, **obj):
    spec = {"lights": scene_lights, "objects": [{"source": {"primitive": "sphere"}, "material": material, **obj}]}
    if ambient is not None:
        spec["ambient"] = ambient
    scene = pipeline.load(spec)
    return scene.shader(scene.objects[0]).source


DIRECTIONAL = {"name": "sun", "type": "directional", "direction": [0, -1, -1]}
POINT = {"name": "bulb", "type": "point", "position": [0, 2, 2], "falloff": "inverse_square"}
SPOT = {"name": "spot", "type": "spot", "position": [0, 2, 2], "direction": [0, -1, -1], "cone_angle": 25}


def lights_summed(src: str) -> int:
    """How many light samples sp_shade sums (either form)."""
    return len(re.findall(r"sp_sample_\d+\(s\.p\)", src))


def test_directional_lambert_has_no_point_spot_specular_or_ambient_code():
    src = shader_of({"model": "lambert"}, [DIRECTIONAL])
    print(src)
    assert "{ sp_LightSample L = sp_sample_0(s.p); sp_sum0 += L.E * sp_diffuse(s, L); }" in src
    assert "return (sp_kd * s.Cd) * sp_sum0;" in src
    assert "return sp_LightSample(sp_L0_l, sp_L0_E);" in src
    for absent in ("sp_specular", "sp_pow", "sp_L0_pos", "cos_cone", "float r", "sp_ambient", "sp_L1", "s.t", "sampler"):
        assert absent not in src, absent


def test_each_light_type_brings_only_its_own_code():
    src = shader_of({"model": "blinn_phong"}, [DIRECTIONAL, POINT, SPOT], ambient={"intensity": 0.2})
    print(src)
    assert lights_summed(src) == 3
    # the weights are summed over the lights and the material colours multiply once (as VTK does)
    assert src.count("sp_sum1 += L.E * sp_specular(s, L);") == 3
    assert "return sp_base(s) + (sp_kd * s.Cd) * sp_sum0 + (sp_ks * sp_Cs) * sp_sum1;" in src
    assert "sp_L1_E / (r * r)" in src  # inverse-square falloff on the point light
    assert "sp_L2_cos_cone" in src and "sp_L1_cos_cone" not in src
    assert "sp_ka * s.Cd * sp_ambient" in src and "sp_specular" in src and "sp_lobe" in src
    none = shader_of({"model": "lambert"}, [dict(POINT, falloff="none")])
    assert "sp_L0_E / r" not in none and "sp_L0_E / (r" not in none
    assert "return sp_LightSample(l, sp_L0_E);" in none


def test_zero_specular_compiles_no_specular_code_and_unlinked_lights_are_absent():
    src = shader_of({"model": "phong", "specular": 0}, [DIRECTIONAL, POINT, SPOT], lights=["bulb"])
    assert "sp_specular" not in src and "sp_pow" not in src and "sp_lobe" not in src
    assert lights_summed(src) == 1 and "sp_sum1" not in src and "sp_L0_pos" in src
    assert "cos_cone" not in src and "sp_L1" not in src


def test_a_model_with_its_own_light_term_is_summed_light_by_light():
    src = shader_of({"model": "anisotropic", "tangent": [1, 0, 0]}, [DIRECTIONAL, POINT])
    assert src.count("sp_color += sp_light(s, sp_sample_") == 2 and "sp_sum0" not in src


def test_unlit_uses_no_lights_and_display_mode_no_encoding():
    src = shader_of({"model": "unlit"}, [DIRECTIONAL, POINT])
    assert "sp_light" not in src and "normalVCVSOutput" not in src
    assert "sp_encode_srgb" in src and "#extension GL_ARB_shader_bit_encoding : require" in src
    scene = pipeline.load({"render": {"color_space": "display"}, "objects": [{"source": {"primitive": "cube"}}]})
    assert "sp_encode_srgb" not in scene.shader(scene.objects[0]).source
    assert "#extension" not in scene.shader(scene.objects[0]).source


def test_camera_moves_and_value_changes_do_not_rebuild_the_shader():
    """VTK rebuilds when the shader property's shader MTime (replacements, uniform *list*) moves."""
    pl = pv.Plotter(off_screen=True, window_size=(64, 48))
    actor = pl.add_mesh(pv.Sphere(), smooth_shading=True)
    binding = pipeline.apply_material(
        actor, {"model": "blinn_phong", "color": "tan"}, renderer=pl,
        lights=[{"type": "point", "position": [1, 1, 2]}, {"type": "spot", "position": [0, 0, 3], "direction": [0, 0, -1]}],
    )
    pl.ren_win.Render()
    prop = actor.GetShaderProperty()
    built = prop.GetShaderMTime()
    first = pl.screenshot(return_img=True)
    for _ in range(3):
        pl.camera.Azimuth(20)
        pl.ren_win.Render()
    binding.uniforms.SetUniform3f("sp_Cd", (0.1, 0.2, 0.9))
    pl.ren_win.Render()
    assert prop.GetShaderMTime() == built
    assert np.abs(pl.screenshot(return_img=True).astype(int) - first).max() > 30  # the changes did show
    binding.uniforms.SetUniformf("sp_new_thing", 1.0)  # a careless new uniform does rebuild
    assert prop.GetShaderMTime() > built
    pl.close()


def test_world_lights_follow_the_camera_but_camera_lights_do_not():
    """Orbiting the camera around a sphere lit by a world light shows a different side; a camera light looks the same."""
    def images(frame):
        pl = pv.Plotter(off_screen=True, window_size=(64, 64))
        pl.ren_win.SetMultiSamples(0)
        actor = pl.add_mesh(pv.Sphere(theta_resolution=60, phi_resolution=60), smooth_shading=True)
        pipeline.apply_material(actor, {"model": "lambert"}, renderer=pl,
                                lights=[{"type": "directional", "direction": [-1, 0, -1], "frame": frame}])
        pl.camera_position = [(0, 0, 3), (0, 0, 0), (0, 1, 0)]
        a = pl.screenshot(return_img=True).astype(int)
        pl.camera.Azimuth(90)
        pl.ren_win.Render()
        b = pl.screenshot(return_img=True).astype(int)
        pl.close()
        return a, b

    a, b = images("camera")
    assert np.abs(a - b).max() <= 2
    a, b = images("world")
    assert np.abs(a - b).max() > 60


def test_apply_material_gouraud_on_a_pyvista_actor_matches_the_scene_pixels():
    """The same material through apply_material and through a Scene gives the same pixels."""
    import pipeline as sp

    scene = sp.load({"render": {"size": [64, 64], "background": "black"},
                     "camera": {"position": [0, 0, 3], "focal_point": [0, 0, 0]},
                     "objects": [{"source": {"primitive": "sphere", "radius": 1, "resolution": 24},
                                  "interpolation": "gouraud", "material": {"model": "blinn_phong", "color": "tan"}}]})
    expected = scene.render()
    pl = pv.Plotter(off_screen=True, window_size=(64, 64), lighting=None)
    pl.add_light(pv.Light(light_type="headlight"))  # the plotter's own light: the scene's default headlight
    pl.ren_win.SetMultiSamples(0)
    pl.set_background("black")
    actor = pl.add_mesh(pv.Sphere(radius=1, theta_resolution=24, phi_resolution=24), smooth_shading=True)
    sp.apply_material(actor, {"model": "blinn_phong", "color": "tan"}, renderer=pl, interpolation="gouraud")
    pl.camera_position = [(0, 0, 3), (0, 0, 0), (0, 1, 0)]
    got = pl.screenshot(return_img=True)
    pl.close()
    assert np.abs(got.astype(int) - expected).max() <= 1
    with pytest.raises(sp.PipelineError, match="interpolation: flat shading needs exploded faces"):
        sp.apply_material(actor, {"model": "lambert"}, interpolation="flat")


def test_new_models_bring_only_what_they_declare(tmp_path):
    from pipeline.lighting import merl
    from tests._brdfs import lambert_table

    gooch = shader_of({"model": "gooch"}, [DIRECTIONAL, POINT, SPOT])
    assert "sp_sample_0" in gooch and "sp_sample_1" not in gooch and "sp_L1" not in gooch  # the key light alone
    assert "sp_specular" not in gooch and "sp_pow" not in gooch and "vec3 t;" not in gooch and "sampler" not in gooch
    assert "sp_ambient" not in shader_of({"model": "gooch"}, [DIRECTIONAL], ambient={"intensity": 0.5})  # no ambient term
    ward = shader_of({"model": "anisotropic", "tangent": [0, 1, 0]}, [DIRECTIONAL])
    assert "vec3 t;" in ward and "sp_tangent" in ward and "sp_tangentMC" not in ward  # a vector: a uniform, no attribute
    assert "vec3 t;" not in shader_of({"model": "anisotropic", "specular": 0}, [DIRECTIONAL])  # no lobe, no tangent
    merl.write(tmp_path / "t.binary", lambert_table([0.5, 0.5, 0.5]))
    measured = shader_of({"model": "measured", "file": str(tmp_path / "t.binary")}, [DIRECTIONAL])
    assert "uniform sampler2D sp_brdf;" in measured and "vec3 Cd;" not in measured and "sp_Cd" not in measured
    plain = shader_of({"model": "lambert"}, [DIRECTIONAL])
    assert "sampler" not in plain and "vec3 t;" not in plain and "sp_decode_srgb" not in plain
    mapped = shader_of({"model": "lambert", "color": {"array": "Normals", "component": 2}}, [DIRECTIONAL])
    assert "s.Cd = sp_decode_srgb(diffuseColor);" in mapped and "sp_Cd" not in mapped
