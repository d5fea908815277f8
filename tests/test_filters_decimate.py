"""``filters.decimate`` (welded, creases kept, normals recomputed, unreachable or costly targets
refused) against pymeshlab's own collapse and through the picture, and the tuned file's text
edits (``tune_yaml``)."""
from __future__ import annotations

import numpy as np
import pymeshlab
import pytest
import pyvista as pv
import yaml

import filters
import pipeline
from filters.decimate import MAX_SECONDS, WELD, decimate_seconds
from pipeline.analysis.tune_yaml import SetValue, edited
from pipeline.config import load_config
from pipeline.reference.metric import delta_e
from tests.conftest import interior, run_cli


def _boundary_points(mesh: pv.PolyData) -> np.ndarray:
    edges = mesh.extract_feature_edges(boundary_edges=True, feature_edges=False, manifold_edges=False, non_manifold_edges=False)
    return np.unique(np.round(np.asarray(edges.points), 9), axis=0)


def test_decimate_reaches_the_target_and_keeps_boundaries():
    plane = pv.Plane(i_resolution=40, j_resolution=40).triangulate()  # 3,200 faces, a square boundary
    out = filters.decimate(plane, faces=400)
    assert 300 <= out.n_cells <= 450 and plane.n_cells == 3200  # the input is untouched
    assert out.bounds == plane.bounds
    kept, before = _boundary_points(out), _boundary_points(plane)
    assert {tuple(p) for p in kept} <= {tuple(p) for p in before}  # boundary points stay on the boundary, unmoved
    assert len(kept) > 0.5 * len(before)


def test_decimate_keeps_creases_and_carries_point_arrays():
    cube = pv.Cube().triangulate().subdivide(4)  # 3,072 faces, twelve sharp edges
    cube.point_data["height"] = cube.points[:, 2]
    out = filters.decimate(cube, faces=500)
    assert 400 <= out.n_cells <= 550
    points = np.asarray(out.points)
    corners = {tuple(c) for c in np.array(np.meshgrid(*[[-0.5, 0.5]] * 3)).T.reshape(-1, 3)}
    assert corners <= {tuple(p) for p in np.round(points, 9)}
    assert np.abs(points).max(axis=1) == pytest.approx(0.5, abs=1e-6)  # every point still on a face: no edge cut
    assert np.allclose(out.point_data["height"], out.points[:, 2], atol=0.2)  # nearest old vertex's value


def seamed_sphere(n: int = 64, m: int = 32) -> pv.PolyData:
    """A unit latitude-longitude sphere as many files store one: its seam's points and each
    pole's points repeated (one per column), the poles' zero-area faces left out."""
    theta, phi = np.meshgrid(np.linspace(0, 2 * np.pi, n + 1), np.linspace(0, np.pi, m + 1))
    points = np.c_[(np.sin(phi) * np.cos(theta)).ravel(), (np.sin(phi) * np.sin(theta)).ravel(), np.cos(phi).ravel()]
    ids = np.arange((m + 1) * (n + 1)).reshape(m + 1, n + 1)
    a, b, c, d = ids[:-1, :-1].ravel(), ids[:-1, 1:].ravel(), ids[1:, 1:].ravel(), ids[1:, :-1].ravel()
    faces = np.r_[np.c_[a, d, c], np.c_[a, c, b]]
    p = points[faces]
    return pv.PolyData.from_regular_faces(points, faces[np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1) > 1e-12])


def test_a_seamed_sphere_keeps_its_shape():
    sphere = seamed_sphere()
    out = filters.decimate(sphere, faces=200)
    assert 150 <= out.n_cells <= 250
    assert out.volume == pytest.approx(sphere.volume, rel=0.05)  # not a sliver along the seam
    assert np.asarray(out.bounds) == pytest.approx([-1, 1, -1, 1, -1, 1], abs=0.05)


def test_decimate_is_as_close_as_pymeshlabs_own_collapse_of_the_welded_mesh():
    sphere = seamed_sphere()
    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(vertex_matrix=np.asarray(sphere.points, dtype=np.float64),
                               face_matrix=np.asarray(sphere.regular_faces, dtype=np.int32)))
    ms.meshing_merge_close_vertices(threshold=pymeshlab.PercentageValue(100 * WELD))
    ms.meshing_decimation_quadric_edge_collapse(targetfacenum=300)
    peer = ms.current_mesh()
    ours = filters.decimate(sphere, faces=300)
    assert abs(ours.n_cells - peer.face_number()) <= 0.1 * peer.face_number()
    off = lambda points: np.abs(np.linalg.norm(points, axis=1) - 1).max()  # noqa: E731
    assert off(np.asarray(ours.points)) <= 1.2 * off(peer.vertex_matrix()) + 1e-3


def test_a_decimated_cylinder_is_shaded_like_the_cylinder():
    """The cylinder primitive repeats its rim points for caps and side; decimated, it must still be
    lit as a cylinder (no black and white streaks from the old corners' normals)."""
    def scene(steps):
        return {"render": {"size": [160, 120], "background": "black"}, "camera": {"position": [2, 1.5, 2.5], "focal_point": [0, 0, 0]},
                "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
                "objects": [{"source": {"primitive": "cylinder"}, "filters": steps,
                             "material": {"model": "blinn_phong", "color": "tan"}}]}
    assert "Normals" not in filters.decimate(pv.Cylinder().triangulate(), 200).point_data  # merged: stale
    plain = pipeline.load(scene([])).render()
    decimated = pipeline.load(scene([{"decimate": {"faces": 200}}])).render()
    inside = interior(plain.max(axis=2) > 0, 3) & interior(decimated.max(axis=2) > 0, 3)
    de = delta_e(plain, decimated)[inside]
    assert inside.sum() > 3000 and np.median(de) < 1.0 and np.percentile(de, 95) < 5.0, (np.median(de), np.percentile(de, 95))


def test_a_target_it_cannot_honour_is_one_located_line(tmp_path):
    """A plane keeps its boundary: 10 faces out of 3,200 cannot be reached."""
    (tmp_path / "s.yaml").write_text("render: {size: [40, 30]}\nobjects:\n  - source: {primitive: plane, resolution: 40}\n"
                                     "    filters:\n      - decimate: {faces: 10}\n")
    result = run_cli("validate", tmp_path / "s.yaml")
    assert result.returncode == 2 and len(result.stderr.splitlines()) == 1, result.stderr
    line = result.stderr.strip()
    assert line.startswith(f"{tmp_path / 's.yaml'}:5 objects[0].filters[0].decimate: decimate reached "), line
    reached = int(line.split("decimate reached ")[1].split()[0])
    assert 15 < reached < 3200 and f"ask for at least {reached} faces" in line


def test_a_decimate_past_its_cost_bound_is_refused_before_the_work(tmp_path):
    """2M faces to 1,000 ran past a minute, for ``validate`` too: now refused from the config
    itself, before the sphere is built."""
    assert decimate_seconds(200_000, 1000) <= MAX_SECONDS
    with pytest.raises(ValueError, match="takes about"):
        decimate_seconds(2 * 1024 * 1022, 1000)
    with pytest.raises(ValueError, match="takes about"):  # few collapses, but 2M faces to weld, crease and copy
        decimate_seconds(2 * 1024 * 1022, 2 * 1024 * 1022 - 10_000)
    text = "render: {size: [40, 30]}\nobjects:\n  - source: {primitive: sphere, resolution: 1024}\n" \
           "    filters: [{decimate: {faces: 1000}}]\n"
    (tmp_path / "s.yaml").write_text(text)
    with pytest.raises(pipeline.PipelineError, match="decimating 2093056 faces to 1000 takes about"):
        load_config(tmp_path / "s.yaml")  # the config alone: no mesh is built
    result = run_cli("validate", tmp_path / "s.yaml")
    assert result.returncode == 2, result.stderr
    assert result.stderr.strip().startswith(f"{tmp_path / 's.yaml'}:4 objects[0].filters[0].decimate: decimating 2093056 faces "
                                            "to 1000 takes about "), result.stderr


TEXT = """\
# the user's comment
render: {size: [80, 60]}   # theirs
objects:
  - name: a
    source:
      primitive: sphere
      resolution: 64
    filters:
      - clean: {}
      - normals: {crease_angle: 30}
  - {name: b, source: {primitive: cube}}
"""


def test_edits_keep_the_users_text_and_comment_each_change():
    out = edited(TEXT, [
        SetValue(("objects", 0, "name"), "ball", "p95 0.5"),
        SetValue(("objects", 0, "interpolation"), "gouraud", "p95 0.6"),
        SetValue(("objects", 0, "source"), {"file": "a.vtp"}, "p95 0.7"),
        SetValue(("objects", 1, "interpolation"), "flat", "p95 0.8"),
        SetValue(("render", "spectral"), {"bands": 24}, "worst 0.9"),
    ])
    assert yaml.safe_load(out) == {
        "render": {"size": [80, 60], "spectral": {"bands": 24}},
        "objects": [{"name": "ball", "source": {"file": "a.vtp"}, "interpolation": "gouraud",
                     "filters": [{"clean": {}}, {"normals": {"crease_angle": 30}}]},
                    {"name": "b", "source": {"primitive": "cube"}, "interpolation": "flat"}]}
    lines = out.splitlines()
    assert lines[0] == "# the user's comment"
    assert "  - name: ball  # tune: p95 0.5" in lines
    assert "    source:" in lines and "      {file: a.vtp}  # tune: p95 0.7" in lines  # a block value made one flow line
    assert "    interpolation: gouraud  # tune: p95 0.6" in lines
    assert "# tune: worst 0.9" in out and "# theirs" in out  # a line with a comment gets the note above it
