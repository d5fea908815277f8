"""gooch, gooch_metal, anisotropic and measured on the GPU against their float64 references.

Phong interpolation of finely tessellated primitives against the exact ray-cast (sphere,
cylinder, plane), CIEDE2000 over interior pixels (a 2-pixel silhouette band excluded).
Measured on this machine (llvmpipe, 200×160): mean 0.000–0.021, p99 0.00–0.74, max ≤ 1.6 —
8-bit rounding of float32 against float64 (gooch's display tones, 2026-12-17: mean 0.003–0.021,
p99 0.16–0.74, the banded cylinder the worst). Bounds: mean ≤ 0.05 and p99 ≤ 1.0, about 2.4×
and 1.35× the worst case; a 2 % error in k_d, C_d or a tone coefficient moves the mean by
0.2–0.7 and fails (a 1 % error in the tones' sRGB decode fails every gooch case). Gouraud and flat are checked against the per-vertex / per-face mesh
reference, and apply_material on a PyVista actor against the same scene's pixels.
"""
import numpy as np
import pytest
import pyvista as pv

import pipeline
from pipeline.lighting import merl
from pipeline.reference import delta_e, render_reference
from pipeline.reference.mesh import render_interpolated
from pipeline.scene.camera import apply_camera
from pipeline.values.colors import srgb_to_linear
from tests._brdfs import asymmetric_table, difference_angle_table, lambert_table
from tests.conftest import interior

MEAN_BOUND, P99_BOUND = 0.05, 1.0

KEY = {"name": "key", "type": "directional", "direction": [-1, -1, -1]}
FILL = {"name": "fill", "type": "point", "position": [-2, 1, 2], "color": "lightyellow", "falloff": "inverse", "intensity": 2}
SPHERE = {"primitive": "sphere", "radius": 1, "resolution": 160}
CYLINDER = {"primitive": "cylinder", "radius": 0.7, "height": 2.2, "direction": [0, 1, 0], "capping": False, "resolution": 240}
PLANE = {"primitive": "plane", "size": 2.4, "resolution": 8}
NO_EDGES = {"silhouette": False, "crease": False}

CASES = {
    "gooch": (SPHERE, {"model": "gooch", "color": "tan"}, [KEY, FILL], {}),
    "gooch_highlight": (SPHERE, {"model": "gooch", "color": "indianred", "specular": 0.6, "shininess": 24, "blue": 0.55,
                                 "beta": 0.5}, [FILL, KEY], {}),
    "gooch_metal_axis": (CYLINDER, {"model": "gooch_metal", "color": "lightsteelblue", "axis": [0, 1, 0], "seed": 4}, [KEY], {}),
    "gooch_metal_curvature": (CYLINDER, {"model": "gooch_metal", "color": "gold", "axis": "curvature", "cool_warm": True},
                              [KEY], {}),
    # an ellipsoid's q = (k1 − k2)/(|k1| + |k2|) runs between 0 and 1: the curvature fade is partial
    "gooch_metal_ellipsoid": (SPHERE, {"model": "gooch_metal", "color": "gold", "axis": "curvature"}, [KEY],
                              {"transform": {"scale": [1.5, 1.0, 0.6], "rotate": [20, 30, 0]}}),
    "gooch_metal_sphere": (SPHERE, {"model": "gooch_metal", "color": "silver", "axis": [1, 1, 0]}, [KEY], {}),
    "gooch_metal_pole": (SPHERE, {"model": "gooch_metal", "color": "silver", "axis": [0, 0.6, 0.8], "seed": 2}, [KEY], {}),
    # red's linear value (0.033) lies between the encode and decode thresholds: the tones' encode
    "gooch_dark_channel": (SPHERE, {"model": "gooch", "color": [0.2, 0.6, 0.35]}, [KEY], {}),
    "gooch_linear_tones": (SPHERE, {"model": "gooch", "color": "darkviolet", "specular": 0.4, "tone_space": "linear"},
                           [KEY], {}),
    "gooch_metal_linear_tones": (CYLINDER, {"model": "gooch_metal", "color": "gold", "cool_warm": True,
                                            "tone_space": "linear"}, [KEY], {}),
    "ward_sphere": (SPHERE, {"model": "anisotropic", "color": "steelblue", "specular": 0.5, "ambient": 1.0}, [KEY, FILL],
                    {"ambient": {"intensity": 0.15}}),
    "ward_cylinder": (CYLINDER, {"model": "anisotropic", "color": "silver", "metal": True, "specular": 0.6,
                                 "tangent": "curvature", "roughness": [0.08, 0.4]}, [KEY], {}),
    "ward_plane_u": (PLANE, {"model": "anisotropic", "color": "slategray", "specular": 0.8, "tangent": "u",
                             "roughness": [0.3, 0.1]}, [{"type": "point", "position": [0.3, 0.4, 1.2]}],
                     {"transform": {"rotate": [-40, 0, 0]}}),
    # a metal's highlight takes each point's own colour (here mapped from data), not one colour
    "ward_metal_mapped": (SPHERE, {"model": "anisotropic", "metal": True, "specular": 0.7,
                                   "color": {"array": "elevation", "cmap": "viridis"}}, [KEY],
                          {"filters": [{"elevation": {"low": [0, -1, 0], "high": [0, 1, 0]}}]}),
    "measured_lambert": (SPHERE, {"model": "measured", "file": "tan.binary"}, [KEY, FILL], {}),
    "measured_angles": (SPHERE, {"model": "measured", "file": "angles.binary"}, [KEY], {}),
    "measured_asymmetric": (SPHERE, {"model": "measured", "file": "asymmetric.binary"}, [KEY, FILL], {}),
}


@pytest.fixture(scope="module")
def tables(tmp_path_factory):
    folder = tmp_path_factory.mktemp("brdfs")
    merl.write(folder / "tan.binary", lambert_table([0.82, 0.71, 0.55]))
    merl.write(folder / "angles.binary", difference_angle_table())
    merl.write(folder / "asymmetric.binary", asymmetric_table())
    return folder


def scene_dict(case, tables, interpolation="phong", size=(200, 160)):
    src, material, lights, extra = CASES[case]
    material = dict(material)
    if "file" in material:
        material["file"] = str(tables / material["file"])
    obj = {"source": src, "material": material, "edges": NO_EDGES, "interpolation": interpolation}
    obj.update({k: v for k, v in extra.items() if k in ("transform", "filters")})
    spec = {"render": {"size": list(size), "background": "black"},
            "camera": {"position": [0, 0.3, 4.8], "focal_point": [0, 0, 0]}, "lights": lights, "objects": [obj]}
    spec.update({k: v for k, v in extra.items() if k == "ambient"})
    return spec


@pytest.mark.parametrize("case", CASES)
def test_gpu_matches_the_float64_reference(case, tables):
    scene = pipeline.load(scene_dict(case, tables))
    gpu = scene.render()
    ref = render_reference(scene)
    mask = interior(ref.object_index >= 0)
    assert mask.sum() > 10000
    de = delta_e(gpu, ref.pixels)[mask]
    assert de.mean() <= MEAN_BOUND, f"mean dE {de.mean():.4f}"
    assert np.percentile(de, 99) <= P99_BOUND, f"p99 dE {np.percentile(de, 99):.3f}"


@pytest.mark.parametrize("interpolation", ["gouraud", "flat"])
@pytest.mark.parametrize("case", ["gooch_highlight", "gooch_metal_curvature", "gooch_metal_ellipsoid", "ward_sphere",
                                  "ward_plane_u", "measured_angles"])
def test_vertex_and_face_shading_match_the_mesh_reference(case, interpolation, tables):
    spec = scene_dict(case, tables, interpolation, size=(120, 96))
    spec["objects"][0]["source"] = dict(spec["objects"][0]["source"], resolution=24)
    scene = pipeline.load(spec)
    gpu = scene.render().astype(int)
    ref, raster = render_interpolated(scene)
    diff = np.abs(gpu - ref.astype(int)).max(axis=2)
    # Pixels whose centre lies on a shared triangle edge may go to either triangle: flat faces
    # then differ there. Measured: at most 3 such pixels; elsewhere at most 1 level (float32).
    assert (diff > 1).sum() <= (4 if interpolation == "flat" else 0)
    assert np.percentile(diff[raster.face >= 0], 99) <= 1


def test_a_table_of_c_over_pi_renders_as_lambert(tables):
    lambert = scene_dict("measured_lambert", tables)
    lambert["objects"][0]["material"] = {"model": "lambert", "color": [0.82, 0.71, 0.55], "ambient": 0}
    measured = pipeline.load(scene_dict("measured_lambert", tables)).render().astype(int)
    assert np.abs(measured - pipeline.load(lambert).render().astype(int)).max() <= 1


def test_gooch_uses_the_key_light_only_in_the_objects_order(tables):
    base = scene_dict("gooch", tables)
    key_first = pipeline.load(base).render()
    only_key = pipeline.load(dict(base, lights=[KEY])).render()
    assert np.array_equal(key_first, only_key)  # the fill light changes nothing
    fill_first = dict(base, objects=[dict(base["objects"][0], lights=["fill", "key"])])
    assert np.abs(pipeline.load(fill_first).render().astype(int) - key_first).max() > 40


@pytest.mark.parametrize("case", ["gooch_highlight", "gooch_metal_curvature", "ward_cylinder", "ward_plane_u", "measured_angles"])
def test_apply_material_on_a_pyvista_actor_gives_the_scenes_pixels(case, tables):
    spec = scene_dict(case, tables)
    scene = pipeline.load(spec)
    expected = scene.render()
    mesh = scene.objects[0].mesh.copy()
    mesh.point_data.pop("Tangent", None)  # apply_material computes its own from the actor's mesh
    pl = pv.Plotter(off_screen=True, window_size=spec["render"]["size"])
    pl.ren_win.SetMultiSamples(0)
    pl.set_background("black")
    mesh.set_active_scalars(None)  # the mesh carries curvature arrays: show none (they would become C_d)
    actor = pl.add_mesh(mesh)
    actor.prop.specular_color = "white"  # the file's C_s: what a material leaves out comes from the actor
    actor.prop.interpolation = "phong"
    material = spec["objects"][0]["material"]
    pipeline.apply_material(actor, material, renderer=pl, lights=spec["lights"], ambient=spec.get("ambient"),
                            edges=NO_EDGES)  # as the file (gooch outlines by default)
    apply_camera(pl, scene.camera())
    pl.ren_win.Render()
    got = pl.screenshot(return_img=True)
    pl.close()
    assert np.abs(got.astype(int) - expected.astype(int)).max() <= 1


def _rotation(rx: float, ry: float) -> np.ndarray:
    """The object transform's rotation ``rotate: [rx, ry, 0]`` (degrees; x first, then y)."""
    a, b = np.radians([rx, ry])
    x = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
    y = np.array([[np.cos(b), 0, np.sin(b)], [0, 1, 0], [-np.sin(b), 0, np.cos(b)]])
    return y @ x


@pytest.mark.parametrize("rotate", [(0, 0), (25, -15)])
def test_a_tangent_along_the_normal_falls_back_to_the_world_axis_least_aligned_with_it(rotate):
    """Ward's frame when ``t ∥ n``: ``t = n × a``, ``a`` the world axis least aligned with ``n``
    (x before y on a tie), whatever the camera. Computed by hand here and given as the tangent,
    it must draw the same picture, from a camera well off every axis; the frame turned by 90°
    must not (the lobe is 10× longer one way)."""
    r = _rotation(*rotate)
    n = r @ [0, 0, 1]
    a = np.eye(3)[np.argmin(np.abs(n))]  # the first on a tie
    t = np.cross(n, a) / np.linalg.norm(np.cross(n, a))
    camera = 3.2 * (n + 0.8 * t + 0.6 * np.cross(n, t))

    def render(tangent):
        obj = {"source": PLANE, "transform": {"rotate": [*rotate, 0]}, "edges": NO_EDGES,
               "material": {"model": "anisotropic", "color": "slategray", "specular": 0.8, "roughness": [0.05, 0.5],
                            "tangent": [float(c) for c in tangent]}}
        spec = {"render": {"size": [120, 96], "background": "black"},
                "camera": {"position": camera.tolist(), "focal_point": [0, 0, 0], "view_up": n.tolist()},
                "lights": [{"type": "directional", "direction": (camera - 2 * n * (camera @ n)).tolist()}], "objects": [obj]}
        return pipeline.load(spec).render().astype(int)

    fallback = render([0, 0, 1])  # the object frame's z: the plane's normal
    assert np.abs(fallback - render(r.T @ t)).max() <= 1
    assert np.abs(fallback - render(r.T @ np.cross(n, t))).max() > 40


@pytest.mark.parametrize("renderer", ["gpu", "reference"])
def test_the_back_of_a_one_sided_plane_lit_from_the_front_shows_wards_diffuse_part_only(renderer):
    """Seen from behind, a one-sided plane keeps its front normal: ``n·l > 0`` but ``n·v < 0``, so
    Ward's lobe is 0 and only ``k_d·C_d·(n·l)`` remains: lambert's picture, pixel for pixel."""

    def render(material):
        spec = {"render": {"size": [64, 48], "background": "black"},
                "camera": {"position": [0.4, 0.3, -3], "focal_point": [0, 0, 0]},
                "lights": [{"type": "directional", "direction": [0.2, 0.1, -1]}],
                "objects": [{"source": PLANE, "two_sided": False, "edges": NO_EDGES,
                             "material": {"color": "slategray", "ambient": 0, **material}}]}
        scene = pipeline.load(spec)
        return (scene.render() if renderer == "gpu" else render_reference(scene).pixels).astype(int)

    lambert = render({"model": "lambert"})
    assert (lambert.max(axis=2) > 60).mean() > 0.5  # the plane fills the view, lit
    ward = render({"model": "anisotropic", "specular": 0.9, "roughness": [0.3, 0.3]})
    assert np.abs(ward - lambert).max() <= 1


def test_wards_curvature_tangent_runs_round_a_cylinder():
    """``tangent: curvature`` is the direction of maximum curvature: round a cylinder, across its
    axis. Ward's lobe with ``t`` round and roughness ``[a, b]`` is the lobe with ``t`` along the
    axis and ``[b, a]`` (``b = n × t`` swaps with ``t``)."""
    def render(tangent, roughness):
        spec = scene_dict("ward_cylinder", None)
        spec["objects"][0]["material"] = dict(spec["objects"][0]["material"], tangent=tangent, roughness=roughness)
        return pipeline.load(spec).render().astype(int)

    round_ = render("curvature", [0.08, 0.4])
    assert np.abs(round_ - render([0, 1, 0], [0.4, 0.08])).max() <= 2
    assert np.abs(round_ - render([0, 1, 0], [0.08, 0.4])).max() > 40


def test_unmeasured_negative_entries_of_a_merl_file_count_as_zero(tmp_path):
    """MERL files mark unmeasured bins with −1: they are 0, not a negative reflectance that
    darkens another light's contribution. A table with −1 beyond θ_h's 30th bin renders as the
    same table with 0 there, under two lights whose half vectors fall on either side."""
    table = np.broadcast_to(srgb_to_linear([0.8, 0.8, 0.8]) / np.pi, (90, 90, 180, 3)).copy()
    negative = table.copy()
    negative[30:] = -1.0
    table[30:] = 0.0
    merl.write(tmp_path / "zero.binary", table)
    merl.write(tmp_path / "negative.binary", negative)

    def render(name, lights):
        spec = scene_dict("measured_lambert", tmp_path)
        spec["objects"][0]["material"] = {"model": "measured", "file": str(tmp_path / name)}
        return pipeline.load(dict(spec, lights=lights)).render().astype(int)

    both = render("zero.binary", [KEY, FILL])
    assert np.abs(both - render("zero.binary", [KEY])).max() > 20  # the second light shows
    assert np.abs(render("negative.binary", [KEY, FILL]) - both).max() <= 1


@pytest.mark.parametrize("what", ["parallel", "infinite viewer", "textured"])
def test_per_vertex_shading_matches_the_mesh_reference_in_less_usual_setups(what):
    """Gouraud under a parallel projection or with ``viewer: infinite`` (v is the view axis at
    every vertex), and a textured Gouraud blinn_phong with ambient and a highlight (the texel
    scales only the C_d part)."""
    obj = {"source": {"primitive": "sphere", "resolution": 24}, "interpolation": "gouraud", "edges": NO_EDGES,
           "material": {"model": "blinn_phong", "color": "steelblue", "ambient": 0.4, "specular": 0.5, "shininess": 12}}
    camera = {"position": [0.5, 0.8, 4.0], "focal_point": [0, 0, 0]}  # steelblue: the highlight stays below white
    if what == "parallel":
        camera |= {"projection": "parallel", "parallel_scale": 1.2}
    elif what == "infinite viewer":
        camera |= {"viewer": "infinite"}
    else:
        obj["filters"] = [{"texture_map": {"sphere": {"center": [0, 0, 0]}}}]
        obj["material"]["texture"] = {"checker": {"squares": [8, 4], "colors": ["darkred", "lightyellow"]}, "filter": "nearest"}
    scene = pipeline.load({"render": {"size": [120, 96], "background": "black"}, "camera": camera,
                           "ambient": {"intensity": 0.5}, "lights": [KEY], "objects": [obj]})
    gpu = scene.render().astype(int)
    ref, raster = render_interpolated(scene)
    diff = np.abs(gpu - ref.astype(int)).max(axis=2)[raster.face >= 0]
    assert np.percentile(diff, 99) <= 1 and diff.max() <= (255 if what == "textured" else 1)  # texel edges: either way
    assert (diff > 2).mean() < 0.01


def test_a_constant_tangent_turns_with_a_moved_actor():
    """``tangent: [x, y, z]`` is in the object's frame: an actor turned by its own matrix
    (``actor.orientation``) draws what the same mesh turned beforehand draws with the tangent
    turned by hand."""
    material = {"model": "anisotropic", "color": "slategray", "specular": 0.8, "roughness": [0.05, 0.5]}
    lights = [{"type": "directional", "direction": [-0.3, -0.2, -1]}]

    def render(mesh, tangent, orientation=None):
        pl = pv.Plotter(off_screen=True, window_size=(120, 96))
        pl.ren_win.SetMultiSamples(0)
        pl.set_background("black")
        actor = pl.add_mesh(mesh, smooth_shading=True)
        if orientation is not None:
            actor.orientation = orientation
        pipeline.apply_material(actor, dict(material, tangent=tangent), renderer=pl, lights=lights)
        pl.camera_position = [(0.4, -0.6, 3.0), (0, 0, 0), (0, 1, 0)]
        image = shot_of(pl)
        pl.close()
        return image

    plane = pv.Plane(i_size=2, j_size=2, i_resolution=4, j_resolution=4).triangulate()
    a = np.radians(35)
    turned = [np.cos(a), np.sin(a), 0.0]  # [1, 0, 0] turned 35° about z
    moved = render(plane, [1, 0, 0], orientation=(0, 0, 35))
    assert np.abs(moved - render(plane.rotate_z(35), turned)).max() <= 1
    assert np.abs(moved - render(plane.rotate_z(35), [1, 0, 0])).max() > 40


def shot_of(pl: pv.Plotter) -> np.ndarray:
    pl.ren_win.Render()
    return pl.screenshot(return_img=True).astype(int)
