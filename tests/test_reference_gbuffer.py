"""The float G-buffer reference: mesh files and data sets shaded in float64 from their own meshes."""
import json
import subprocess
import sys

import numpy as np
import pytest
import pyvista as pv

import pipeline
from pipeline.analysis import compare
from pipeline.config import load_config
from pipeline.reference import delta_e, raycast, render_reference
from pipeline.reference.gbuffer import render_gbuffer
from pipeline.reference.mesh import rasterize
from tests.conftest import REFERENCE_MEAN, REFERENCE_P99, cli_env, interior, run_cli

SIZE = (200, 160)
LIGHTS = [{"type": "directional", "direction": [-1, -1, -1]},
          {"type": "point", "position": [2, 1, 3], "intensity": 0.5, "falloff": "inverse"}]
#: G-buffer positions and unit normals against float64 ray-triangle hits at the pixel centres
#: (world units; objects of size 1, camera 4.5 away, a pixel spans ~0.016 there). Measured max:
#: plane 5.2e-7 / 0 (~2 float32 ulp of the camera distance); 24-segment sphere 1.4e-5 / 1.3e-5, on a
#: face seen at 66° (~1e-3 pixel: the rasteriser's sub-pixel vertex snapping slides the sample
#: along the face; 60 segments: 2.0e-6). Bounds 3× the worst measured.
TOLERANCES = {"plane": (1.5e-6, 1e-6), "sphere": (4e-5, 4e-5)}


def _scene(source: dict, material: dict, camera=None, lights=LIGHTS, **obj) -> pipeline.Scene:
    return pipeline.load({
        "render": {"size": list(SIZE), "background": "black"},
        "camera": camera or {"position": [0, 0, 4.5], "focal_point": [0, 0, 0]},
        "lights": lights,
        "objects": [{"source": source, "material": material, **obj}],
    })


@pytest.fixture(scope="module")
def ball(tmp_path_factory):
    """A fine sphere mesh as a PLY file (its vertex normals are recomputed when loaded)."""
    path = tmp_path_factory.mktemp("mesh") / "ball.ply"
    pv.Sphere(radius=1, theta_resolution=120, phi_resolution=120).save(path)
    return path


def _mesh_hits(scene):
    """Float64 ray-triangle hits through the pixel centres: points, interpolated unit normals, pixels hit from the front."""
    obj = scene.objects[0]
    points, triangles = np.asarray(obj.mesh.points, dtype=np.float64), obj.mesh.regular_faces
    r = rasterize(points, triangles, scene.camera(SIZE), *SIZE)
    corners = triangles[np.maximum(r.face, 0)]
    p = np.einsum("hwk,hwkc->hwc", r.bary, points[corners])
    n = np.einsum("hwk,hwkc->hwc", r.bary, np.asarray(obj.mesh.point_data["Normals"], dtype=np.float64)[corners])
    n /= np.maximum(np.linalg.norm(n, axis=-1, keepdims=True), 1e-300)
    return p, n, (r.face >= 0) & r.front  # a ray on an edge can slip between two faces in float64: not a front hit


@pytest.mark.parametrize("shape", ["plane", "sphere"])
def test_positions_and_normals_are_the_mesh_surface_to_float32(tmp_path, shape):
    if shape == "plane":
        path = tmp_path / "plane.ply"
        pv.Plane(i_size=2, j_size=2, i_resolution=7, j_resolution=5).save(path)
        scene = _scene({"file": str(path)}, {"model": "lambert"}, camera={"position": [0.5, -3.0, 2.5], "focal_point": [0, 0, 0]})
    else:  # coarse: the float64 ray-triangle test holds rays × triangles in memory
        path = tmp_path / "ball.ply"
        pv.Sphere(radius=1, theta_resolution=24, phi_resolution=24).save(path)
        scene = _scene({"file": str(path)}, {"model": "lambert"})
    gb = render_gbuffer(scene, scene.objects, SIZE)
    p, n, hit = _mesh_hits(scene)
    both = hit & (gb.object_index == 0)
    assert both.sum() > 0.95 * hit.sum() > 5000
    if shape == "plane":  # the analytic plane z = 0, exact normal +z
        origins, dirs = raycast.camera_rays(scene.camera(SIZE), *SIZE)
        p = (origins - (origins[:, 2] / dirs[:, 2])[:, None] * dirs).reshape(p.shape)
        n = np.broadcast_to([0.0, 0.0, 1.0], n.shape)
    position_error = np.linalg.norm(gb.points - p, axis=-1)[both]
    normal_error = np.linalg.norm(gb.normals - n, axis=-1)[both]
    position_tol, normal_tol = TOLERANCES[shape]
    assert position_error.max() < position_tol, position_error.max()
    assert normal_error.max() < normal_tol, normal_error.max()
    assert (gb.object_index[interior(~hit, 2)] == -1).all()  # nothing drawn away from the mesh


@pytest.mark.parametrize("model", ["phong", "lambert"])
def test_mesh_file_sphere_against_its_gbuffer_reference(tmp_path, ball, model):
    """The GPU shades the same interpolated normals in float32: measured mean, p99 and max 0.0 for
    both (every pixel equal; with the camera of :func:`_scene`: mean 5e-5, max 0.66 for phong).
    Bounds: mean 0.01 (5× tighter than the primitives'), max 1."""
    material = {"model": model, "color": "tan"} | ({"specular": 0.5} if model == "phong" else {})
    (tmp_path / "scene.yaml").write_text(json.dumps({
        "render": {"size": list(SIZE), "background": "black"}, "lights": LIGHTS,
        "objects": [{"name": "ball", "source": {"file": str(ball)}, "material": material}]}))
    variant, de_map = compare.compare_variant(load_config(tmp_path / "scene.yaml"), None, None)
    [obj] = variant.objects
    assert obj.reference == "gbuffer" and "not part of the figure" in obj.reference_note
    assert obj.pixels > 5000
    assert obj.mean < 0.01 and obj.max < 1.0, (obj.mean, obj.max)


def _scaled_normals(render):
    def wrong(*args):
        gb = render(*args)
        gb.normals *= 0.9  # a mistake a G-buffer could make: normals not unit length
        return gb
    return wrong


@pytest.mark.parametrize("mistake", ["normals scaled by 0.9", "light direction off by 8°"])
def test_a_wrong_reference_fails_the_comparison(monkeypatch, ball, mistake):
    """The bounds above catch real mistakes: measured mean 2.3 (scaled normals) and 3.0 (the key
    light turned 8°), 45× and 60× REFERENCE_MEAN; the test asks for 10×."""
    material = {"model": "phong", "color": "tan", "specular": 0.5}
    scene = _scene({"file": str(ball)}, material)
    image = scene.render()
    if mistake.startswith("normals"):
        monkeypatch.setattr(raycast, "render_gbuffer", _scaled_normals(raycast.render_gbuffer))
        wrong = scene
    else:  # (-1, -1, -1) turned 8° about x
        c, s = np.cos(np.radians(8)), np.sin(np.radians(8))
        turned = {"type": "directional", "direction": [-1, -c + s, -s - c]}
        wrong = _scene({"file": str(ball)}, material, lights=[turned] + LIGHTS[1:])
    ref = render_reference(wrong)
    de = delta_e(image, ref.pixels)[interior(ref.object_index >= 0)]
    assert de.mean() > 10 * REFERENCE_MEAN


def test_mixed_scene_primitive_exact_mesh_from_gbuffer_nearer_wins(ball):
    """A mesh sphere in front of part of an exact one: each object's ΔE is measured where the
    reference says it is in front, so a depth mix-up would show as large errors on the overlap.
    Measured mean / p99: exact 0.019 / 0.71 (a 160-segment tessellation), mesh 0.0001 / 0.0."""
    scene = pipeline.load({
        "render": {"size": list(SIZE), "background": "black"},
        "camera": {"position": [0, 0, 5], "focal_point": [0, 0, 0]}, "lights": LIGHTS,
        "objects": [
            {"name": "exact", "source": {"primitive": "sphere", "radius": 1, "resolution": 160},
             "material": {"model": "blinn_phong", "color": "tan", "specular": 0.4}},
            {"name": "mesh", "source": {"file": str(ball)}, "transform": {"scale": [0.6, 0.6, 0.6], "translate": [0.7, 0.2, 1.0]},
             "material": {"model": "phong", "color": "steelblue", "specular": 0.5}},
        ]})
    ref = render_reference(scene)
    assert ref.methods == ["exact", "gbuffer"]
    de = delta_e(scene.render(), ref.pixels)
    for k in (0, 1):
        mask = interior(ref.object_index == k)
        assert mask.sum() > 2000 and de[mask].mean() < REFERENCE_MEAN and np.percentile(de[mask], 99) < REFERENCE_P99
    # the mesh covers part of the exact sphere: there the reference shows the mesh
    behind = np.isfinite(raycast.intersect(scene.objects[0], *raycast.camera_rays(scene.camera(SIZE), *SIZE))[0]).reshape(SIZE[::-1])
    assert (behind & (ref.object_index == 1)).sum() > 1000


def test_colour_by_data_on_meshes(tmp_path):
    """A point array interpolated across faces and a cell array one colour per face, through
    viridis, in one scene (one G-buffer). Measured: every interior pixel equal (mean, max 0.0);
    each alone, with the camera farther, mean 1e-5 and 2e-5, no pixel above 1."""
    mesh = pv.Sphere(radius=0.6, theta_resolution=80, phi_resolution=80)
    mesh.point_data["value"] = mesh.points[:, 0] + mesh.points[:, 1] ** 2
    mesh.save(tmp_path / "point.vtp")
    mesh.clear_data()
    mesh.cell_data["value"] = np.arange(mesh.n_cells) % 7
    mesh.save(tmp_path / "cell.vtp")
    material = {"model": "phong", "color": {"array": "value", "cmap": "viridis"}, "specular": 0.3}
    scene = pipeline.load({
        "render": {"size": list(SIZE), "background": "black"}, "lights": LIGHTS,
        "camera": {"position": [0, 0, 4.5], "focal_point": [0, 0, 0]},
        "objects": [{"source": {"file": str(tmp_path / f"{where}.vtp")}, "material": material,
                     "transform": {"translate": [x, 0, 0]}} for where, x in (("point", -0.7), ("cell", 0.7))]})
    ref = render_reference(scene)
    de = delta_e(scene.render(), ref.pixels)
    for k in (0, 1):
        mask = interior(ref.object_index == k)
        assert mask.sum() > 3000 and de[mask].mean() < REFERENCE_MEAN and de[mask].max() < REFERENCE_P99, (k, de[mask].mean())


def test_mesh_only_scene_through_the_cli(tmp_path, ball):
    (tmp_path / "mesh.yaml").write_text(f"render: {{size: [120, 90]}}\nobjects:\n  - name: ball\n    source: {{file: {ball}}}\n")
    result = run_cli("compare", tmp_path / "mesh.yaml", "-o", tmp_path)
    assert result.returncode == 0, result.stderr
    [variant] = json.loads((tmp_path / "report.json").read_text())["variants"]
    [obj] = variant["objects"]
    assert obj["label"] == "ball" and obj["reference"] == "gbuffer" and obj["pixels"] > 1000
    assert "tessellation's error is not part of the figure" in obj["reference_note"]
    assert "gbuffer: the object's own mesh" in result.stdout


def test_rendering_does_not_load_the_reference():
    code = ("import sys, pipeline\n"
            "pipeline.load({'render': {'size': [40, 30]}, 'objects': [{'source': {'primitive': 'sphere'}}]}).render()\n"
            "print(sorted(m for m in sys.modules if m.startswith('pipeline.reference')))\n")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=cli_env(), timeout=120)
    assert result.returncode == 0 and result.stdout.strip() == "[]", result.stdout + result.stderr


def test_which_objects_are_exact():
    """Primitives are ray-cast unless a filter reshaped them or their direction field is known only on the mesh."""
    def obj(**extra):
        return {"source": {"primitive": "sphere", "resolution": 16}, **extra}
    scene = pipeline.load({"lights": LIGHTS, "objects": [
        obj(), obj(filters=[{"smooth": {"iterations": 5}}]),
        obj(material={"model": "anisotropic", "tangent": [1, 0, 0]}), obj(material={"model": "anisotropic", "tangent": "curvature"})]})
    assert [raycast.has_exact(o) for o in scene.objects] == [True, False, True, False]


def test_two_meshes_in_parallel_projection(ball):
    """Depth between two G-buffer objects is the GL's; rays are parallel. Measured: mean and max 0.0
    for both (before the meshes were drawn as one actor, the front one read the other's values:
    mean 6.7)."""
    scene = pipeline.load({
        "render": {"size": list(SIZE), "background": "black"},
        "camera": {"position": [0, 0, 5], "focal_point": [0, 0, 0], "projection": "parallel", "parallel_scale": 1.6},
        "lights": LIGHTS,
        "objects": [{"source": {"file": str(ball)}, "material": {"model": "blinn_phong", "color": "tan"}},
                    {"source": {"file": str(ball)}, "transform": {"scale": [0.5, 0.5, 0.5], "translate": [0.6, 0.3, 1]},
                     "material": {"model": "lambert", "color": "steelblue"}}]})
    ref = render_reference(scene)
    assert ref.methods == ["gbuffer", "gbuffer"]
    de = delta_e(scene.render(), ref.pixels)
    for k in (0, 1):
        mask = interior(ref.object_index == k)
        assert mask.sum() > 1500 and de[mask].mean() < 0.01 and de[mask].max() < 1.0
