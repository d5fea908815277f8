import numpy as np
import pytest
import pyvista as pv

import filters
from filters import _vtk
from tests._meshes import angle_error


def unit_sphere() -> pv.PolyData:
    sphere = pv.Sphere(radius=1.0, theta_resolution=24, phi_resolution=24)
    sphere.point_data["Normals"] = (sphere.points / np.linalg.norm(sphere.points, axis=1, keepdims=True)).astype(np.float32)
    return sphere


def test_rotation_and_translation_move_points_and_turn_normals():
    c, s = np.cos(0.3), np.sin(0.3)
    matrix = np.array([[c, -s, 0, 1], [s, c, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]])
    sphere = unit_sphere()
    out = filters.transform(sphere, matrix)
    assert np.allclose(out.points, sphere.points @ matrix[:3, :3].T + [1, 2, 3], atol=1e-6)
    assert np.allclose(out.point_data["Normals"], sphere.point_data["Normals"] @ matrix[:3, :3].T, atol=1e-6)


def test_non_uniform_scale_uses_the_inverse_transpose():
    # the unit sphere scaled by (2, 1, 1) is the ellipsoid x²/4 + y² + z² = 1, normal ∝ (x/4, y, z)
    out = filters.transform(unit_sphere(), np.diag([2.0, 1.0, 1.0, 1.0]))
    n = out.point_data["Normals"]
    assert n.dtype == np.float32 and np.allclose(np.linalg.norm(n, axis=1), 1, atol=1e-6)
    assert angle_error(n, out.points * [0.25, 1, 1]).max() < 1e-4
    naive = angle_error(unit_sphere().point_data["Normals"] * [2, 1, 1], out.points * [0.25, 1, 1])
    assert naive.max() > 10  # transforming normals like points would be this wrong


def test_mirror_keeps_face_normals_outward():
    sphere = unit_sphere()
    out = filters.transform(sphere, np.diag([-1.0, 1.0, 1.0, 1.0]))
    faces, p = _vtk.faces(out), out.points
    face_normal = np.cross(p[faces[:, 1]] - p[faces[:, 0]], p[faces[:, 2]] - p[faces[:, 0]])
    assert np.all((face_normal * p[faces].mean(1)).sum(1) > 0)
    assert np.allclose(out.point_data["Normals"], sphere.point_data["Normals"] * [-1, 1, 1])
    recomputed = filters.normals(out, 180).point_data["Normals"]
    assert np.all((recomputed * out.point_data["Normals"]).sum(1) > 0.99)


def test_singular_and_bad_matrices_raise():
    with pytest.raises(ValueError, match="singular"):
        filters.transform(unit_sphere(), np.diag([1.0, 0.0, 1.0, 1.0]))
    with pytest.raises(ValueError, match="finite 4x4"):
        filters.transform(unit_sphere(), np.eye(3))
    bad = np.eye(4)
    bad[0, 3] = np.nan
    with pytest.raises(ValueError, match="finite 4x4"):
        filters.transform(unit_sphere(), bad)


def test_input_not_mutated():
    sphere = unit_sphere()
    before = (sphere.points.copy(), sphere.faces.copy(), sphere.point_data["Normals"].copy())
    filters.transform(sphere, np.diag([-2.0, 1.0, 3.0, 1.0]))
    assert np.array_equal(sphere.points, before[0]) and np.array_equal(sphere.faces, before[1])
    assert np.array_equal(sphere.point_data["Normals"], before[2])


def test_a_nearly_singular_large_matrix_is_refused_relative_to_its_size():
    """|det| <= 1e-12 · (largest entry)³ is singular: diag(1000, 1000, 5e-10) flattens the mesh
    to 5e-10 of its size (det 5e-4, below 1e-12 · 1000³ = 1e-3)."""
    with pytest.raises(ValueError, match="singular"):
        filters.transform(pv.Sphere(), np.diag([1000.0, 1000.0, 5e-10, 1.0]))
    filters.transform(pv.Sphere(), np.diag([1000.0, 1000.0, 5e-6, 1.0]))  # det 5: not singular
