import numpy as np
import pytest
import pyvista as pv

import filters


def messy() -> pv.PolyData:
    points = np.array(
        [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [1, 0, 0], [0.5, 0.5, 0], [9, 9, 9], [2, 2, 2]], float
    )
    faces = np.hstack(
        [
            [3, 0, 1, 2],
            [3, 0, 2, 3],
            [3, 0, 4, 2],  # point 4 duplicates point 1: after merging, a repeat of face 0
            [4, 0, 1, 2, 3],  # a quad: two triangles, (0, 1, 3) and (1, 2, 3)
            [3, 0, 2, 5],  # point 5 lies on the diagonal 0-2: collinear
            [3, 2, 1, 0],  # face 0 in the opposite orientation
            [3, 0, 1, 7],
        ]
    )
    mesh = pv.PolyData(points, faces)  # point 6 is unreferenced
    mesh.point_data["id"] = np.arange(8)
    mesh.cell_data["cell"] = np.arange(7)
    return mesh


def counts(mesh: pv.PolyData) -> dict[str, int]:
    return {name: int(mesh.field_data[name][0]) for name in mesh.field_data.keys() if name.startswith("removed_")}


def test_duplicates_and_degenerate_faces_removed_with_counts():
    out = filters.clean(messy())
    assert counts(out) == {
        "removed_lines_and_vertices": 0,
        "removed_duplicate_points": 1,
        "removed_degenerate_faces": 1,
        "removed_duplicate_faces": 2,
        "removed_unreferenced_points": 2,
    }
    assert out.n_points == 5 and out.n_cells == 5 and out.is_all_triangles
    assert out.point_data["id"].tolist() == [0, 1, 2, 3, 7]  # the first of merged points is kept
    assert out.cell_data["cell"].tolist() == [0, 1, 3, 3, 6]
    assert np.array_equal(out.points, messy().points[[0, 1, 2, 3, 7]])


def test_polygons_are_triangulated_and_seams_merged():
    out = filters.clean(pv.Cube(clean=False))  # 6 quads over 24 points, 3 at each corner
    assert (out.n_points, out.n_cells) == (8, 12) and out.is_all_triangles
    assert counts(out)["removed_duplicate_points"] == 16


def test_lines_and_vertices_dropped_and_counted():
    mesh = pv.PolyData(np.eye(3), faces=[3, 0, 1, 2], lines=[2, 0, 1], verts=[1, 2])
    out = filters.clean(mesh)
    assert out.n_cells == 1 and out.n_lines == 0 and out.n_verts == 0
    assert counts(out)["removed_lines_and_vertices"] == 2


def test_tolerance_is_absolute():
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1e-4, 0, 0], [1, 0, 0.3]])
    mesh = pv.PolyData(points, [3, 0, 1, 2, 3, 3, 4, 2])
    assert filters.clean(mesh, tolerance=0.0).n_points == 5
    out = filters.clean(mesh, tolerance=1e-3)
    assert out.n_points == 4 and counts(out)["removed_duplicate_points"] == 1
    # a face thinner than the tolerance is degenerate too
    sliver = pv.PolyData(np.array([[0, 0, 0], [1, 0, 0], [0.5, 5e-4, 0]]), [3, 0, 1, 2])
    assert filters.clean(sliver).n_cells == 1
    assert filters.clean(sliver, tolerance=1e-3).n_cells == 0


def test_non_finite_points_raise_with_count():
    mesh = pv.Sphere()
    points = mesh.points.copy()
    points[[3, 10], 1] = np.nan
    points[20, 0] = np.inf
    mesh.points = points
    with pytest.raises(ValueError, match=r"^3 of 842 points have non-finite"):
        filters.clean(mesh)


@pytest.mark.parametrize("tolerance", [-1.0, float("nan")])
def test_bad_tolerance(tolerance):
    with pytest.raises(ValueError, match="tolerance"):
        filters.clean(pv.Sphere(), tolerance=tolerance)


def test_input_not_mutated_and_field_data_kept():
    mesh = messy()
    mesh.field_data["source"] = ["nut.ply"]
    before = (mesh.points.copy(), mesh.faces.copy(), mesh.point_data["id"].copy())
    out = filters.clean(mesh)
    assert np.array_equal(mesh.points, before[0]) and np.array_equal(mesh.faces, before[1])
    assert np.array_equal(mesh.point_data["id"], before[2]) and "removed_duplicate_points" not in mesh.field_data
    assert out.field_data["source"][0] == "nut.ply"


def test_clean_mesh_untouched():
    sphere = pv.Sphere()
    out = filters.clean(sphere)
    assert np.array_equal(out.points, sphere.points) and np.array_equal(out.faces, sphere.faces)
    assert sum(counts(out).values()) == 0
    assert out.point_data.active_normals_name == "Normals"


def test_a_tolerance_that_merges_everything_gives_an_empty_mesh():
    out = filters.clean(pv.Sphere(radius=0.5), tolerance=1.6)
    assert out.n_cells == 0 and counts(out)["removed_degenerate_faces"] > 0


def test_repeated_faces_found_alike_for_any_point_count():
    """The first of each vertex set is kept, whichever way the keys are formed: packed into
    one int64 (fewer than 2**21 points) or sorted as two keys (more)."""
    from filters.clean import duplicate_faces

    rng = np.random.default_rng(7)
    faces = rng.integers(0, 40, (500, 3))
    faces = np.vstack([faces, faces[rng.integers(0, 500, 200)][:, rng.permutation(3)]])
    first = {}
    expected = [first.setdefault(tuple(sorted(f)), i) != i for i, f in enumerate(faces.tolist())]
    assert duplicate_faces(faces).tolist() == expected
    assert duplicate_faces(faces + 3_000_000).tolist() == expected
    assert not duplicate_faces(np.array([[0, 1, 2], [0, 1, 3], [3, 2, 1]])).any()


def test_clean_merging_points_leaves_no_stale_normals():
    """The cube primitive's faces have their own corners and normals; clean merges the corners,
    and a merged corner must not keep one face's normal: every visible face is lit as its own
    normal says, ``max(n·l, 0)`` by hand (white lambert, one light, sRGB-encoded)."""
    import pipeline

    light = np.array([-1.0, -2.0, -1.5])
    spec = {"render": {"size": [96, 96], "background": "black"}, "camera": {"position": [2, 1.5, 2.5], "focal_point": [0, 0, 0]},
            "lights": [{"type": "directional", "direction": light.tolist()}],
            "objects": [{"source": {"primitive": "cube"}, "filters": [{"clean": {}}], "edges": {"silhouette": False, "crease": False},
                         "material": {"model": "lambert", "color": "white", "ambient": 0}}]}
    image = pipeline.load(spec).render().reshape(-1, 3).astype(int)
    shown = image[image.max(axis=1) > 0]
    l = -light / np.linalg.norm(light)
    for n in np.eye(3):  # the +x, +y and +z faces face the camera
        linear = max(float(n @ l), 0.0)
        code = round(255 * (12.92 * linear if linear <= 0.0031308 else 1.055 * linear ** (1 / 2.4) - 0.055))
        share = (np.abs(shown - code).max(axis=1) <= 1).mean()
        assert share > 0.2, f"face {n}: {share:.0%} of the cube's pixels at {code}"
