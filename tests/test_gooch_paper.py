"""Gooch et al. 1998 as the paper draws it (docs/models.md#gooch): the paper's key light when a
file names none, the brightest of a plotter's lights as key, outlines by default in the API,
tones blended on display values, and metal bands that fade where φ is ill-defined."""
import numpy as np
import pytest
import pyvista as pv

import pipeline
from pipeline.config.schema import PAPER_KEY_LIGHT

SIZE = (160, 160)
SPHERE = {"primitive": "sphere", "radius": 1, "resolution": 96}
NO_EDGES = {"silhouette": False, "crease": False}
PAPER = {"type": "directional", "direction": [-1, -1, 0], "frame": "camera"}


def spec(material, lights=None, edges=NO_EDGES, source=SPHERE, **render):
    out = {"render": {"size": list(SIZE), "background": "black", **render}, "camera": {"position": [0, 0, 4.5]},
           "objects": [{"source": source, "material": material, "edges": edges}]}
    return out if lights is None else out | {"lights": lights}


def cool_share(img: np.ndarray) -> float:
    """Share of the object's pixels (not black) where blue beats red: the cool side."""
    lit = img.max(axis=2) > 0
    return float(((img[..., 2].astype(int) > img[..., 0]) & lit).sum() / lit.sum())


# -- 1. the key light --------------------------------------------------------------------------

@pytest.mark.parametrize("model", ["gooch", "gooch_metal"])
def test_a_file_without_lights_gives_gooch_objects_the_papers_light(model):
    """No ``lights:`` key: the paper's light (camera frame, [-1, -1, 0]), pixel for pixel; the
    lower left of a sphere is cool. Measured: 0 levels between the two; cool share 0.32 (the
    headlight: 0), bound 0.2."""
    material = {"model": model, "color": "tan"}
    default = pipeline.load(spec(material)).render()
    assert np.array_equal(default, pipeline.load(spec(material, [PAPER])).render())
    assert pipeline.load(spec(material)).objects[0].lights == [PAPER_KEY_LIGHT]
    if model == "gooch":
        assert cool_share(default) > 0.2
        assert default[120, 40, 2] > default[120, 40, 0] and default[40, 120, 0] > default[40, 120, 2]


def test_other_models_keep_the_headlight_and_named_lights_win():
    lambert = pipeline.load(spec({"model": "lambert"}))
    assert [light.name for light in lambert.objects[0].lights] == ["headlight"]
    head = {"type": "directional", "direction": [0, 0, -1], "frame": "camera"}
    named = pipeline.load(spec({"model": "gooch", "color": "tan"}, [head])).render()
    assert cool_share(named) < 0.05  # a file that names its lights keeps them (the headlight: all warm)


def light_kit_plotter() -> pv.Plotter:
    pl = pv.Plotter(off_screen=True, window_size=SIZE, lighting="light kit")
    pl.ren_win.SetMultiSamples(0)
    pl.set_background("black")
    pl.camera_position = [(0, 0, 4.5), (0, 0, 0), (0, 1, 0)]
    return pl


def test_apply_material_takes_the_brightest_plotter_light_as_key():
    """PyVista's light kit puts its 0.25 headlight first; the key (0.75) is the brightest and
    gives the gooch sphere the same pixels as that light alone (measured: 0 levels; cool pixels
    3.5 %, from above and a little to the side; the headlight as key gave 0 %)."""
    from pipeline.lights.vtk_lights import renderer_lights

    pl = light_kit_plotter()
    actor = pl.add_mesh(pv.Sphere(radius=1, theta_resolution=96, phi_resolution=96), smooth_shading=True)
    pipeline.apply_material(actor, {"model": "gooch", "color": "tan"}, renderer=pl, edges=NO_EDGES)
    pl.ren_win.Render()
    kit = pl.screenshot(return_img=True)
    lights = renderer_lights(pl.renderer)
    assert lights[0].intensity == 0.25  # the headlight first
    key = max(lights, key=lambda light: light.intensity)
    alone = key.model_dump(exclude={"name"})
    pipeline.apply_material(actor, {"model": "gooch", "color": "tan"}, renderer=pl, lights=[alone], edges=NO_EDGES)
    pl.ren_win.Render()
    only_key = pl.screenshot(return_img=True)
    pl.close()
    assert np.abs(kit.astype(int) - only_key.astype(int)).max() <= 1
    assert cool_share(kit) > 0.02


def test_equally_bright_lights_take_the_first():
    from pipeline.lights.vtk_lights import brightest_first

    lights = pipeline.load(spec({"model": "lambert"}, [
        {"name": "a", "type": "directional", "direction": [1, 0, 0]},
        {"name": "b", "type": "directional", "direction": [0, 1, 0], "intensity": 2},
        {"name": "c", "type": "directional", "direction": [0, 0, 1], "intensity": 2}])).config.lights
    assert [light.name for light in brightest_first(list(lights))] == ["b", "a", "c"]
    assert brightest_first([]) == []


@pytest.mark.parametrize("model,outlined", [("gooch", True), ("gooch_metal", True), ("phong", False)])
def test_apply_material_draws_outlines_for_gooch_unless_edges_says_not(model, outlined):
    pl = light_kit_plotter()
    actor = pl.add_mesh(pv.Sphere(radius=1), smooth_shading=True)
    pipeline.apply_material(actor, {"model": model}, renderer=pl)
    assert len(actor._shadepipe.added_actors) == (2 if outlined else 0)
    pl.ren_win.Render()
    with_lines = pl.screenshot(return_img=True)
    pipeline.apply_material(actor, {"model": model}, renderer=pl, edges=NO_EDGES)
    assert actor._shadepipe.added_actors == [] and pl.renderer.GetActors().GetNumberOfItems() == 1
    pl.ren_win.Render()
    without = pl.screenshot(return_img=True)
    pl.close()
    black_ring = (with_lines.max(axis=2) == 0) & (without.max(axis=2) > 0)
    assert (black_ring.sum() > 100) == outlined  # the silhouette's black pixels over the surface


# -- 2. the tones ------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["indianred", "darkviolet", "tan"])
def test_display_tones_blend_the_encoded_colour_by_hand(name):
    """At the sphere's centre the paper's light is perpendicular (t = 1/2): T = (y, y, b)/2 +
    (α + β)/2 · C_d = 0.2 + 0.4·C_d, on encoded values in tone_space display (written as they
    are, since the render encodes what was decoded), on linear values in tone_space linear.
    Measured: 0 levels off (indianred [133, 88, 88] against [178, 135, 135] linear)."""
    from pipeline.values.colors import linear_to_srgb, srgb_to_linear

    encoded = np.array(pv.Color(name).float_rgb)
    display = pipeline.load(spec({"model": "gooch", "color": name})).render()[80, 80].astype(int)
    linear = pipeline.load(spec({"model": "gooch", "color": name, "tone_space": "linear"})).render()[80, 80].astype(int)
    assert np.abs(display - np.round(255 * (0.2 + 0.4 * encoded))).max() <= 1
    by_hand_linear = linear_to_srgb(0.2 + 0.4 * srgb_to_linear(encoded))
    assert np.abs(linear - np.round(255 * by_hand_linear)).max() <= 1


@pytest.mark.parametrize("name", ["indianred", "darkviolet", "seagreen", "gold"])
def test_display_tones_keep_the_colour_name_where_linear_ones_wash_out(name):
    """Fig. 9's claim, measured as the median HSV saturation of the sphere's pixels: display
    tones over linear ones 1.39 (indianred), 1.97 (darkviolet), 1.56 (seagreen), 1.71 (gold);
    bound 1.25."""
    import matplotlib.colors as mc

    def saturation(tone_space):
        img = pipeline.load(spec({"model": "gooch", "color": name, "tone_space": tone_space})).render()
        return np.median(mc.rgb_to_hsv(img[img.max(axis=2) > 0] / 255.0)[:, 1])

    assert saturation("display") >= 1.25 * saturation("linear")


@pytest.mark.parametrize("material", [{"model": "gooch", "color": "indianred", "specular": 0.5},
                                      {"model": "gooch_metal", "color": "gold", "cool_warm": True}])
def test_tone_space_is_moot_in_a_display_render(material):
    """In color_space: display the shading values are the encoded ones: both tone spaces agree exactly."""
    display = pipeline.load(spec(material, color_space="display")).render()
    linear = pipeline.load(spec(dict(material, tone_space="linear"), color_space="display")).render()
    assert np.array_equal(display, linear)


# -- 3. metal without noise ----------------------------------------------------------------------

@pytest.mark.parametrize("interpolation", ["phong", "gouraud", "flat"])
@pytest.mark.parametrize("rotate", [[90, 0, 0], [60, 25, 0]], ids=["facing", "oblique"])
@pytest.mark.parametrize("cool_warm", [False, True])
def test_a_gooch_metal_cylinders_cap_facing_the_camera_is_one_tone(interpolation, rotate, cool_warm):
    """The cap's normal lies along the axis, where φ has no direction: it shows the mean stripe
    (docs/models.md#gooch_metal), one tone. The cap's pixels are those whose ray-cast point lies in the cap's
    plane (object frame y = 0.5). Measured: spread 0 levels in every case; before the fade,
    167–220 levels (salt and pepper) flat facing and Phong oblique. Bound 1."""
    from scipy import ndimage

    from pipeline.reference import render_reference

    cylinder = {"primitive": "cylinder", "radius": 1, "height": 1, "direction": [0, 1, 0], "resolution": 96}
    material = {"model": "gooch_metal", "color": "lightsteelblue", "axis": [0, 1, 0], "cool_warm": cool_warm}
    scene = spec(material, source=cylinder)
    scene["objects"][0] |= {"interpolation": interpolation, "transform": {"rotate": rotate}}
    scene = pipeline.load(scene)
    img = scene.render().astype(int)
    ref = render_reference(scene)
    to_object = np.linalg.inv(scene.objects[0].matrix)
    y = (ref.points @ to_object[:3, :3].T + to_object[:3, 3])[..., 1]
    cap = ndimage.binary_erosion((ref.object_index >= 0) & (np.abs(y - 0.5) < 1e-6), iterations=2)
    assert cap.sum() > 10000
    spread = img[cap].max(axis=0) - img[cap].min(axis=0)
    assert spread.max() <= 1, spread


@pytest.mark.parametrize("interpolation", ["phong", "gouraud", "flat"])
def test_axis_curvature_shows_the_mean_stripe_where_no_milling_direction_exists(interpolation):
    """A sphere is all umbilics (k1 = k2, q = 0): its minimum-curvature direction is noise, so
    axis: curvature fades to the mean stripe, one tone. Measured: spread 0 levels (before the
    q weight: 168–221, camouflage blotches). Bound 1."""
    from scipy import ndimage

    material = {"model": "gooch_metal", "color": "lightsteelblue", "axis": "curvature"}
    scene = spec(material, source={"primitive": "sphere", "radius": 1, "resolution": 64})
    scene["objects"][0] |= {"interpolation": interpolation, "transform": {"rotate": [-35, 20, 0]}}
    img = pipeline.load(scene).render().astype(int)
    inside = ndimage.binary_erosion(img.max(axis=2) > 0, iterations=2)
    assert inside.sum() > 10000
    assert (img[inside].max(axis=0) - img[inside].min(axis=0)).max() <= 1


def test_the_milling_weight_is_the_formula_by_hand_on_a_torus_with_saddles(tmp_path):
    """A torus's inner half is saddles (k1 > 0 > k2): there ``q = (k1 − k2)/(|k1| + |k2|) = 1``, a
    milling direction as on a cylinder. The direction field's length is ``smoothstep(0.2, 0.5, q)``
    computed here from the mesh's own k1, k2."""
    pv.ParametricTorus(ringradius=1, crosssectionradius=0.4, u_res=60, v_res=40).triangulate().save(tmp_path / "torus.vtp")
    scene = pipeline.load({"objects": [{"source": {"file": str(tmp_path / "torus.vtp")},
                                        "material": {"model": "gooch_metal", "axis": "curvature"}}]})
    mesh = scene.objects[0].mesh
    k1, k2 = (np.asarray(mesh.point_data[k], dtype=np.float64) for k in ("k1", "k2"))
    saddle = k1 * k2 < 0
    assert saddle.mean() > 0.3
    q = (k1 - k2) / (np.abs(k1) + np.abs(k2))
    t = np.clip((q - 0.2) / 0.3, 0, 1)
    np.testing.assert_allclose(np.linalg.norm(mesh.point_data["Tangent"], axis=1), t * t * (3 - 2 * t), atol=1e-5)
