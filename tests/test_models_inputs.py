"""What the new models ask of their inputs: key lights, tangent fields, MERL files, edges."""
import textwrap

import numpy as np
import pytest
import pyvista as pv

import filters
import pipeline
from pipeline import PipelineError
from pipeline.lighting import merl
from tests._brdfs import lambert_table
from tests.conftest import run_cli


def problems(spec) -> list[str]:
    with pytest.raises(PipelineError) as info:
        pipeline.load(spec)
    return [str(p) for p in info.value.problems]


def sphere(material, **obj):
    return {"lights": [{"name": "key", "type": "directional", "direction": [0, 0, -1]}],
            "objects": [{"source": {"primitive": "sphere"}, "material": material, **obj}]}


def test_gooch_without_a_light_is_an_input_error():
    no_lights = dict(sphere({"model": "gooch"}), lights=[])
    assert problems(no_lights) == [
        "<dict> objects[0].material.model: gooch shades from a key light (the first linked light), and no light reaches this object"]
    unlinked = sphere({"model": "gooch_metal"}, lights=[])
    assert problems(unlinked)[0].startswith("<dict> objects[0].lights: gooch_metal shades from a key light")


def test_a_tangent_from_texture_coordinates_needs_them():
    found = problems(sphere({"model": "anisotropic", "tangent": "u"}))
    assert len(found) == 1 and found[0].startswith("<dict> objects[0].material.tangent: tangent 'u' needs texture coordinates")
    assert "point arrays: Normals" in found[0] and "give a vector or curvature instead" in found[0]


@pytest.mark.parametrize("damage, expected", [
    (lambda b: b[:-8], "is not a MERL BRDF file: 34992004 bytes, expected 34992012"),
    (lambda b: b[:1000], "is not a MERL BRDF file: 1000 bytes"),
    (lambda b: np.array([90, 90, 90], "<i4").tobytes() + b[12:], "dimensions 90 90 90, expected 90 90 180"),
    (lambda b: b[:12] + np.full(1, np.nan).tobytes() + b[20:], "holds non-finite values"),
])
def test_bad_merl_files_are_input_errors_naming_the_file(tmp_path, damage, expected):
    good = tmp_path / "good.binary"
    merl.write(good, lambert_table([0.5, 0.5, 0.5]))
    bad = tmp_path / "bad.binary"
    bad.write_bytes(damage(good.read_bytes()))
    scene = tmp_path / "scene.yaml"
    scene.write_text(textwrap.dedent("""\
        objects:
          - source: {primitive: sphere}
            material:
              model: measured
              file: bad.binary
        """))
    result = run_cli("render", scene, "-o", tmp_path / "out.png")
    assert result.returncode == 2 and not (tmp_path / "out.png").exists()
    assert f"{scene}:5 objects[0].material.file: {bad}" in result.stderr and expected in result.stderr
    assert "Traceback" not in result.stderr


def test_gooch_draws_edges_unless_told_otherwise():
    scene = pipeline.load(sphere({"model": "gooch"}))
    assert scene.objects[0].config.edges.silhouette and scene.objects[0].config.edges.crease
    off = pipeline.load(sphere({"model": "gooch"}, edges={"silhouette": False}))
    assert not off.objects[0].config.edges.silhouette and off.objects[0].config.edges.crease
    assert not pipeline.load(sphere({"model": "phong"})).objects[0].config.edges.silhouette


def test_apply_material_errors():
    pl = pv.Plotter(off_screen=True, window_size=(32, 32))
    actor = pl.add_mesh(pv.Sphere())
    with pytest.raises(PipelineError, match="apply_material lights: gooch shades from a key light"):
        pipeline.apply_material(actor, {"model": "gooch"}, lights=[])
    with pytest.raises(PipelineError, match=r"material.tangent: tangent 'v' needs texture coordinates"):
        pipeline.apply_material(actor, {"model": "anisotropic", "tangent": "v"}, renderer=pl)
    pl.close()


def test_transform_maps_tangents_by_the_matrix_and_normals_by_its_inverse_transpose():
    plane = pv.Plane(i_resolution=1, j_resolution=1).triangulate()
    diagonal = np.tile(np.float32([1, 1, 0]) / np.sqrt(2), (plane.n_points, 1))
    plane.point_data["Tangent"] = diagonal
    plane.point_data["Normals"] = np.tile(np.float32([0, 0, 1]), (plane.n_points, 1))
    m = np.diag([4.0, 1.0, 1.0, 1.0])
    m[:3, :3] = np.array([[4.0, 0, 0], [0, 1, 0], [0, 0, 1]]) @ np.array([[1, 0, 0], [0, 0.6, -0.8], [0, 0.8, 0.6]])
    out = filters.transform(plane, m)
    t = m[:3, :3] @ [1, 1, 0]
    np.testing.assert_allclose(out.point_data["Tangent"][0], t / np.linalg.norm(t), atol=1e-6)
    n = np.linalg.inv(m[:3, :3]).T @ [0, 0, 1]
    np.testing.assert_allclose(out.point_data["Normals"][0], n / np.linalg.norm(n), atol=1e-6)
    assert abs(np.dot(out.point_data["Tangent"][0], out.point_data["Normals"][0])) < 1e-6  # still tangent


def test_explode_faces_carries_arrays_at_each_faces_centroid():
    mesh = pv.Plane(i_resolution=2, j_resolution=1).triangulate()
    mesh.point_data["height"] = np.arange(mesh.n_points, dtype=float)
    mesh.point_data["Tangent"] = np.tile(np.float32([0, 1, 0]), (mesh.n_points, 1))
    mesh.cell_data["part"] = np.arange(mesh.n_cells)
    out = filters.explode_faces(mesh)
    faces = mesh.regular_faces
    expected = np.repeat(mesh.point_data["height"][faces].mean(axis=1), 3)
    np.testing.assert_allclose(out.point_data["height"], expected)
    np.testing.assert_allclose(out.point_data["Tangent"], np.tile([0, 1, 0], (3 * len(faces), 1)))
    assert np.array_equal(out.cell_data["part"], np.arange(mesh.n_cells))


def test_explode_faces_keeps_a_direction_fields_length_and_renormalises_curvature_directions():
    """The Tangent's length is a weight (gooch_metal's curvature fade): a face takes the field's
    mean, length and all; curvature directions are unit by definition."""
    mesh = pv.Plane(i_resolution=1, j_resolution=1).triangulate()
    weights = np.array([0.2, 0.4, 0.6, 0.8])
    mesh.point_data["Tangent"] = (np.tile([0.0, 1.0, 0.0], (4, 1)) * weights[:, None]).astype(np.float32)
    mesh.point_data["curvature_min"] = np.tile(np.float32([0.0, 0.5, 0.0]), (4, 1))
    out = filters.explode_faces(mesh)
    expected = weights[mesh.regular_faces].mean(axis=1)  # by hand: the corners' mean weight
    np.testing.assert_allclose(np.linalg.norm(out.point_data["Tangent"][::3], axis=1), expected, rtol=1e-6)
    np.testing.assert_allclose(np.linalg.norm(out.point_data["curvature_min"], axis=1), 1.0, rtol=1e-6)


def test_texture_tangents_follow_u_and_v():
    plane = filters.transform(pv.Plane(i_resolution=3, j_resolution=2).triangulate(), np.diag([2.0, 1.0, 1.0, 1.0]))
    np.testing.assert_allclose(filters.texture_tangents(plane, "u").point_data["Tangent"], np.tile([1, 0, 0], (plane.n_points, 1)), atol=1e-6)
    np.testing.assert_allclose(filters.texture_tangents(plane, "v").point_data["Tangent"], np.tile([0, 1, 0], (plane.n_points, 1)), atol=1e-6)


def test_a_measured_file_that_is_a_device_or_a_symlink_loop_is_an_input_error(tmp_path):
    (tmp_path / "loop1").symlink_to(tmp_path / "loop2")
    (tmp_path / "loop2").symlink_to(tmp_path / "loop1")
    for name, expected in (("/dev/zero", "/dev/zero is not a regular file"), ("loop1", "cannot read measured BRDF file")):
        scene = tmp_path / "scene.yaml"
        scene.write_text(f"objects:\n  - source: {{primitive: sphere}}\n    material: {{model: measured, file: {name}}}\n")
        result = run_cli("render", scene, "-o", tmp_path / "out.png")
        assert result.returncode == 2 and "Traceback" not in result.stderr
        assert f"{scene}:3 objects[0].material.file: " in result.stderr and expected in result.stderr


def test_texture_tangents_follow_u_where_the_texture_is_mirrored():
    """u = 1 − x: u grows towards −x, so the tangent is −x (a mirrored face's sign corrected)."""
    plane = pv.Plane(i_resolution=2, j_resolution=2).triangulate()
    points = np.asarray(plane.points)
    plane.active_texture_coordinates = np.column_stack([1 - points[:, 0], points[:, 1]]).astype(np.float32)
    np.testing.assert_allclose(filters.texture_tangents(plane, "u").point_data["Tangent"],
                               np.tile([-1, 0, 0], (plane.n_points, 1)), atol=1e-6)


def test_texture_derivatives_ignore_a_face_whose_uv_is_degenerate():
    """Two faces of u = x, v = y (dp/du = x̂ exactly) and a third on their edge whose three uv
    lie on a line: the shared corners keep dp/du = (1, 0, 0), not a mean shrunk by a face
    that gives none."""
    points = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, -1, 0.5]], dtype=float)
    mesh = pv.PolyData(points, np.array([3, 0, 1, 2, 3, 0, 2, 3, 3, 0, 4, 1]))
    uv = points[:, :2].copy()
    uv[4] = [0.5, 0.0]  # on the line from (0, 0) to (1, 0): zero area in uv
    mesh.active_texture_coordinates = uv.astype(np.float32)
    out = filters.texture_derivatives(mesh)
    np.testing.assert_allclose(out.point_data["dPdu"][[0, 1]], [[1, 0, 0], [1, 0, 0]], atol=1e-6)
