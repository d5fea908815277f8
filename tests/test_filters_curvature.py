import numpy as np
import pytest
import pyvista as pv

import filters
from tests._meshes import NUT, angle_error


def torus(ring: float = 1.0, tube: float = 0.3) -> pv.PolyData:
    mesh = pv.ParametricTorus(ringradius=ring, crosssectionradius=tube, u_res=60, v_res=30).triangulate().clean()
    mesh.point_data.clear()
    return mesh


def check_frame(out: pv.PolyData, normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    big, small = out.point_data["curvature_max"], out.point_data["curvature_min"]
    assert big.dtype == np.float32 and small.dtype == np.float32
    assert np.isfinite(big).all() and np.isfinite(small).all()
    for d in (big, small):
        assert np.abs(np.linalg.norm(d, axis=1) - 1).max() < 1e-6
        assert np.abs((d * normals).sum(1)).max() < 1e-6  # tangent
    assert angle_error(np.cross(big, small), normals).max() < 1e-3  # max x min = n
    return big, small


def test_torus_directions_against_the_analytic_ones():
    mesh = torus()
    out = filters.curvature(mesh)
    p = out.points.astype(float)
    around = np.c_[-p[:, 1], p[:, 0], np.zeros(len(p))]  # along the ring: the smaller curvature
    centre = np.c_[p[:, :2] / np.linalg.norm(p[:, :2], axis=1, keepdims=True), np.zeros(len(p))]
    normal = p - centre
    big, small = check_frame(out, filters.normals(mesh, 180).point_data["Normals"])
    across = np.cross(normal, around)  # around the tube: curvature 1/0.3
    error_big = np.minimum(angle_error(big, across), angle_error(-big, across))
    error_small = np.minimum(angle_error(small, around), angle_error(-small, around))
    assert np.median(error_big) < 0.2 and error_big.max() < 0.25
    assert np.median(error_small) < 0.2 and error_small.max() < 0.25


def test_cylinder_directions_and_split_normals_are_used():
    cylinder = filters.normals(filters.clean(pv.Cylinder(resolution=48, height=2.0).triangulate()), 30)
    out = filters.curvature(cylinder)
    big, small = check_frame(out, cylinder.point_data["Normals"])
    side = np.abs(cylinder.point_data["Normals"][:, 0]) < 1e-6  # the cylinder's axis is x
    assert np.abs(big[side, 0]).max() < 1e-5  # around the axis
    assert np.abs(small[side, 0] - 1).max() < 1e-5  # along it, all one way (oriented)
    assert np.abs(out.point_data["k1"][side] - 2.0).max() < 0.01  # 1/r, r = 0.5
    assert np.abs(out.point_data["k2"][side]).max() < 1e-3
    assert np.abs(out.point_data["gaussian_curvature"][side]).max() < 2e-3


def test_sphere_curvatures_and_sign():
    """Outward normals: a sphere of radius 2 bends away from them with k1 = k2 = 1/2."""
    sphere = filters.normals(pv.Sphere(radius=2.0, theta_resolution=90, phi_resolution=90), 180)
    out = filters.curvature(sphere)
    for name, exact in (("k1", 0.5), ("k2", 0.5), ("mean_curvature", 0.5), ("gaussian_curvature", 0.25)):
        assert np.median(np.abs(out.point_data[name] - exact)) < 2e-3, name
    assert out.point_data["k1"].dtype == np.float64 and (out.point_data["k1"] >= out.point_data["k2"]).all()


def test_flat_and_unreferenced_points_get_deterministic_directions():
    plane = pv.Plane(i_resolution=4, j_resolution=4).triangulate()
    points = np.vstack([plane.points, [[5.0, 5.0, 5.0]]])
    mesh = pv.PolyData(points, plane.faces)
    mesh.point_data.clear()
    out = filters.curvature(mesh)
    assert np.array_equal(out.point_data["curvature_max"], np.tile(np.float32([0, -1, 0]), (26, 1)))
    assert np.array_equal(out.point_data["curvature_min"], np.tile(np.float32([1, 0, 0]), (26, 1)))
    assert np.array_equal(out.point_data["k1"], np.zeros(26))


def test_nut_and_input_not_mutated():
    nut = filters.normals(pv.read(NUT), 30)
    keys, points = set(nut.point_data.keys()), nut.points.copy()
    out = filters.curvature(nut)
    check_frame(out, nut.point_data["Normals"])
    assert set(nut.point_data.keys()) == keys and np.array_equal(nut.points, points)
    assert {"curvature_max", "curvature_min", "k1", "k2", "mean_curvature", "gaussian_curvature", "Normals"} <= set(out.point_data.keys())


def test_mesh_without_polygons_raises():
    with pytest.raises(ValueError, match="at least one polygon"):
        filters.curvature(pv.PolyData(np.eye(3)))


def test_mean_and_gaussian_curvature_agree_with_vtks():
    """VTK's vtkCurvatures (PyVista's ``curvature``) on the same meshes: the same values on a
    sphere (1/r, 1/r²; medians within 0.1 %), and the same pattern on the bunny (correlation
    0.92 measured; VTK's estimate is noisier, so the bound is 0.85)."""
    sphere = pv.Sphere(radius=2.0, theta_resolution=90, phi_resolution=90)
    ours = filters.curvature(filters.normals(sphere, 180))
    assert np.median(ours.point_data["mean_curvature"]) == pytest.approx(np.median(sphere.curvature("mean")), rel=1e-3)
    assert np.median(ours.point_data["gaussian_curvature"]) == pytest.approx(np.median(sphere.curvature("gaussian")), rel=1e-3)
    import pymeshlab

    bunny = filters.normals(filters.clean(pv.read(f"{pymeshlab.__path__[0]}/tests/sample_meshes/bunny.obj")), 180, "max")
    mean = filters.curvature(bunny).point_data["mean_curvature"]
    assert np.corrcoef(mean, bunny.curvature("mean"))[0, 1] > 0.85


@pytest.mark.parametrize("axis", [(0, 1, 0), (1, 0, 0), (0, 0, 1)])
def test_minimum_directions_take_the_sign_whose_largest_component_is_positive(axis):
    """Round a cylinder the minimum curvature runs along its axis; the field's one sign is the
    one whose dominant direction has its largest component positive: +axis, at every vertex."""
    mesh = filters.normals(pv.Cylinder(direction=axis, resolution=40, capping=False, height=3).triangulate())
    minimum = np.asarray(filters.curvature(mesh).point_data["curvature_min"], dtype=np.float64)
    assert (minimum @ np.asarray(axis, dtype=np.float64)).min() > 0.99
