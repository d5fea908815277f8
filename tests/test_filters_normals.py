import os
import sys

import numpy as np
import pytest
import pyvista as pv
from vtkmodules.vtkFiltersCore import vtkTriangleMeshPointNormals

import filters
from filters import _vtk
from filters.normals import WEIGHTINGS, weighted_vertex_normals
from tests._meshes import NUT, angle_error, random_sphere

CUBE = filters.clean(pv.Cube())  # 8 shared corners, 12 triangles


@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_cube_split_at_30_degrees(weighting):
    out = filters.normals(CUBE, 30, weighting)
    n = out.point_data["Normals"]
    assert out.n_points == 24 and out.n_cells == 12 and n.dtype == np.float32
    assert out.point_data.active_normals_name == "Normals"
    assert np.array_equal(np.sort(np.abs(n), axis=1), np.tile([0, 0, 1], (24, 1)))
    # each normal points out of the face its copy belongs to
    faces, points = _vtk.faces(out), out.points
    face_normal = np.cross(points[faces[:, 1]] - points[faces[:, 0]], points[faces[:, 2]] - points[faces[:, 0]])
    assert np.array_equal(n[faces], np.repeat(face_normal[:, None], 3, axis=1) / np.abs(face_normal).max(1)[:, None, None])
    assert int(out.field_data["fallback_normals"][0]) == 0


@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_cube_not_split_at_180_degrees(weighting):
    out = filters.normals(CUBE, 180, weighting)
    assert out.n_points == 8
    assert np.all((out.point_data["Normals"] * out.points).sum(1) > 0.5)  # outward, roughly diagonal


def test_cube_angle_weighting_is_the_exact_diagonal():
    # each corner sees a right angle of each of its three faces, however they are triangulated
    out = filters.normals(CUBE, 180, "angle")
    assert np.allclose(out.point_data["Normals"], np.sign(out.points) / np.sqrt(3), atol=1e-7)


@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_icosahedron(weighting):
    ico = pv.Icosahedron()
    # the normals of neighbouring faces are 41.81° apart
    smooth = filters.normals(ico, 45, weighting)
    assert smooth.n_points == 12
    assert angle_error(smooth.point_data["Normals"], smooth.points).max() < 1e-5
    split = filters.normals(ico, 30, weighting)
    assert split.n_points == 60  # every edge is a crease: five copies of each vertex
    n = split.point_data["Normals"][_vtk.faces(split)]
    centre = split.points[_vtk.faces(split)].mean(axis=1)
    for k in range(3):
        assert angle_error(n[:, k], centre).max() < 1e-4


def test_nut_splits_exactly_at_its_machined_edges():
    nut = pv.read(NUT)
    out = filters.normals(nut, 30)
    assert (nut.n_points, out.n_points) == (523, 767)
    edges = nut.extract_feature_edges(30, boundary_edges=False, non_manifold_edges=False, manifold_edges=False)
    unique, copies = np.unique(out.points, axis=0, return_counts=True)
    assert {tuple(p) for p in unique[copies > 1]} == {tuple(p) for p in edges.points}
    assert np.bincount(copies).tolist() == [0, 327, 164, 16, 16]
    # on the flat faces of the nut every vertex copy has the face's own normal
    faces = _vtk.faces(out)
    p = out.points.astype(float)
    face_normal = np.cross(p[faces[:, 1]] - p[faces[:, 0]], p[faces[:, 2]] - p[faces[:, 0]])
    error = angle_error(out.point_data["Normals"][faces].reshape(-1, 3), np.repeat(face_normal, 3, axis=0))
    assert (error.reshape(-1, 3).max(1) < 1e-3).sum() == 776  # the next-best face is 6° off
    assert error.max() < 12.2  # within a smooth group, faces stay close to the vertex normal
    assert filters.normals(nut, 180).n_points == 523


def test_weightings_on_an_irregular_sphere():
    mesh = random_sphere(2000)
    error = {w: angle_error(filters.normals(mesh, 180, w).point_data["Normals"], mesh.points).mean() for w in WEIGHTINGS}
    assert error["angle"] < 0.9 * error["uniform"]
    assert error["max"] < 0.01 * error["angle"]  # Max (1999) is exact for points on a sphere
    assert error["area"] > error["uniform"]


def test_area_weighting_matches_vtk_triangle_mesh_point_normals():
    mesh = random_sphere(3000, seed=1)
    reference = vtkTriangleMeshPointNormals()
    reference.SetInputData(mesh)
    reference.Update()
    expected = pv.wrap(reference.GetOutput()).point_data["Normals"]
    assert np.abs(filters.normals(mesh, 180, "area").point_data["Normals"] - expected).max() < 1e-6


@pytest.mark.parametrize("weighting", ["area", "angle", "max"])
def test_blocks_and_point_precision_do_not_change_the_result(weighting, monkeypatch):
    mesh = random_sphere(500, seed=2)
    faces = _vtk.faces(mesh)
    points = np.asarray(mesh.points, dtype=np.float64)
    whole = weighted_vertex_normals(points, faces, weighting)
    monkeypatch.setattr(sys.modules["filters.normals"], "NORMALS_BLOCK", 7)
    assert np.abs(weighted_vertex_normals(points, faces, weighting) - whole).max() < 4e-7  # float32 partial sums
    # float32 points are a slightly different mesh: float32 rounding of each coordinate
    assert np.abs(weighted_vertex_normals(points.astype(np.float32), faces, weighting) - whole).max() < 1e-5


def test_degenerate_faces_and_unreferenced_points_get_a_normal():
    points = np.array([[0, 0, 0], [0, 1, 0], [0, 1, 1], [0, 0, 1], [0, 2, 0], [5, 5, 5]], float)
    faces = [3, 0, 1, 2, 3, 0, 2, 3, 3, 0, 1, 4]  # a square in x = 0, a collinear face, point 5 unused
    out = filters.normals(pv.PolyData(points, faces), 30, "angle")
    n = out.point_data["Normals"]
    assert not np.isnan(n).any()
    # the collinear face's three copies take the square's normal; the unused point the fallback
    assert int(out.field_data["fallback_normals"][0]) == 4
    assert np.array_equal(n[out.points[:, 0] == 0], np.tile([1, 0, 0], (7, 1)))
    assert np.array_equal(n[5], [0, 0, 1])


def test_existing_normals_are_recomputed_and_point_data_follows_the_copies():
    mesh = CUBE.copy()
    mesh.point_data["id"] = np.arange(8)
    mesh.point_data.set_array(np.tile([1.0, 0.0, 0.0], (8, 1)), "N")
    mesh.point_data.active_normals_name = "N"
    for crease in (30, 180):
        out = filters.normals(mesh, crease)
        assert "N" not in out.point_data
        ids = out.point_data["id"]
        assert np.array_equal(out.points, mesh.points[ids])
        assert np.array_equal(out.point_data["Normals"], filters.normals(CUBE, crease).point_data["Normals"])


def test_input_not_mutated():
    nut = pv.read(NUT)
    nut.point_data["Normals"] = np.tile(np.float32([0, 0, 1]), (nut.n_points, 1))
    before = (nut.points.copy(), nut.faces.copy(), nut.point_data["Normals"].copy())
    filters.normals(nut, 30, "max")
    assert np.array_equal(nut.points, before[0]) and np.array_equal(nut.faces, before[1])
    assert np.array_equal(nut.point_data["Normals"], before[2]) and nut.n_points == 523


def test_quads_are_triangulated():
    out = filters.normals(pv.Plane(i_resolution=3, j_resolution=2), 30)
    assert out.n_cells == 12 and out.is_all_triangles
    assert np.array_equal(out.point_data["Normals"], np.tile(np.float32([0, 0, 1]), (12, 1)))


def test_bad_arguments():
    with pytest.raises(ValueError, match="uniform, area, angle, max; got 'cosine'"):
        filters.normals(CUBE, weighting="cosine")
    for crease in (-1, 180.5):
        with pytest.raises(ValueError, match=r"crease_angle must be in \[0, 180\]"):
            filters.normals(CUBE, crease)
    nan = CUBE.copy()
    nan.points[0] = np.nan
    with pytest.raises(ValueError, match="1 of 8 points have non-finite"):
        filters.normals(nan)
    with pytest.raises(ValueError, match="at least one polygon"):
        filters.normals(pv.PolyData(np.eye(3)))


@pytest.mark.parametrize("weighting", ["area", "angle", "max"])
def test_normals_do_not_depend_on_scale_or_position(weighting):
    mesh = random_sphere(300, seed=3)
    faces = _vtk.faces(mesh)
    unit = weighted_vertex_normals(np.asarray(mesh.points, dtype=np.float64), faces, weighting)
    for scale, offset in ((1e-30, 0.0), (1e30, 0.0), (1e-6, 1e3)):  # µm-sized, a km from the origin
        scaled = weighted_vertex_normals(np.asarray(mesh.points, dtype=np.float64) * scale + offset, faces, weighting)
        assert np.abs(scaled - unit).max() < 1e-5


@pytest.mark.parametrize("weighting, mode", [("uniform", "Simple Average"), ("area", "By Area"), ("angle", "By Angle"), ("max", "As defined by N. Max")])
def test_weightings_match_pymeshlab(weighting, mode):
    """Peer check: without splitting, each weighting gives pymeshlab's compute_normal_per_vertex."""
    import pymeshlab

    for mesh in (random_sphere(3000, seed=3), pv.read(os.path.join(os.path.dirname(pymeshlab.__file__), "tests", "sample_meshes", "bunny.obj"))):
        mesh = filters.clean(mesh)
        ours = filters.normals(mesh, crease_angle=180, weighting=weighting)
        ms = pymeshlab.MeshSet()
        ms.add_mesh(pymeshlab.Mesh(np.asarray(mesh.points, dtype=np.float64), mesh.regular_faces))
        ms.compute_normal_per_vertex(weightmode=mode)
        theirs = ms.current_mesh().vertex_normal_matrix()
        assert ours.n_points == mesh.n_points
        assert angle_error(ours.point_data["Normals"], theirs).max() < 0.01


def test_crease_angle_180_splits_nothing_even_at_a_non_manifold_edge():
    """Three fins on one edge (an edge of three faces): 180° means no creases, so no point is
    split there; 30° splits the shared edge's points."""
    points = np.array([[0, 0, 0], [0, 0, 1], [1, 0, 0], [-1, 0, 0], [0, 1, 0]], dtype=float)
    fins = pv.PolyData(points, np.array([3, 0, 1, 2, 3, 0, 1, 3, 3, 0, 1, 4]))
    assert filters.normals(fins, crease_angle=180).n_points == fins.n_points
    assert filters.normals(fins, crease_angle=30).n_points > fins.n_points
