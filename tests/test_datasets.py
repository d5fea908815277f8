"""Users' own data sets: every VTK format, grids and volumes, the data filters (docs/filters.md)."""
from pathlib import Path

import numpy as np
import pytest
import pyvista as pv
from pyvista import examples

import filters
import pipeline
from pipeline import PipelineError
from pipeline.files.png import read_png
from pipeline.reference import delta_e, render_reference
from tests.conftest import interior, run_cli


def render_file(path, **obj):
    scene = pipeline.load({"render": {"size": [160, 120], "background": "black"}, "objects": [{"source": {"file": str(path)}, **obj}]})
    return scene, scene.render()


def covered(image):
    return np.any(image != 0, axis=2).mean()


@pytest.mark.parametrize("name, make", [
    ("grid.vtu", lambda: examples.load_hexbeam()),
    ("grid.vts", lambda: pv.ImageData(dimensions=(6, 5, 4)).cast_to_structured_grid()),
    ("grid.vtr", lambda: pv.RectilinearGrid(np.linspace(0, 1, 5), np.linspace(0, 2, 4), np.array([0.0]))),
    ("blocks.vtm", lambda: pv.MultiBlock([pv.Sphere(center=(-1, 0, 0)), pv.Cube(center=(1, 0, 0)).cast_to_unstructured_grid()])),
    ("legacy.vtk", lambda: examples.load_hexbeam()),
])
def test_grid_formats_render_as_their_outer_surface(tmp_path, name, make):
    data = make()
    data.save(tmp_path / name)
    scene, image = render_file(tmp_path / name)
    expected = data.combine() if isinstance(data, pv.MultiBlock) else data
    expected = expected.extract_surface(algorithm="dataset_surface").triangulate()
    assert scene.objects[0].mesh.n_cells == expected.n_cells
    assert covered(image) > 0.01


def test_arrays_survive_filters_transform_and_flat_shading(tmp_path):
    grid = examples.load_hexbeam()
    grid.point_data["load"] = grid.points[:, 2].copy()
    grid.cell_data["element"] = np.arange(grid.n_cells, dtype=float)
    grid.save(tmp_path / "beam.vtu")
    for interpolation in ("phong", "flat"):
        scene, _ = render_file(tmp_path / "beam.vtu", interpolation=interpolation,
                               transform={"scale": [2, 1, 1], "rotate": [0, 30, 0]},
                               filters=[{"clean": {}}, {"normals": {"crease_angle": 30}}, {"smooth": {"iterations": 5}}],
                               material={"model": "lambert", "color": {"array": "load"}})
        mesh = scene.objects[0].mesh
        assert {"load", "Normals"} <= set(mesh.point_data.keys()) and "element" in mesh.cell_data
        assert np.nanmax(mesh.point_data["load"]) <= 5.0 + 1e-9 and np.nanmin(mesh.point_data["load"]) >= -1e-9


def test_triangle_strips_render_and_lines_or_points_say_what_to_do(tmp_path):
    tube = pv.Spline(np.c_[np.linspace(0, 1, 20), np.sin(np.linspace(0, 6, 20)), np.zeros(20)]).tube(radius=0.05)
    assert tube.n_strips > 0 and tube.GetPolys().GetNumberOfCells() == 0  # strips only
    tube.save(tmp_path / "tube.vtp")
    scene, image = render_file(tmp_path / "tube.vtp")
    assert scene.objects[0].mesh.is_all_triangles and covered(image) > 0.03
    pv.Spline(np.c_[np.linspace(0, 1, 9), np.zeros(9), np.zeros(9)]).save(tmp_path / "line.vtp")
    pv.PolyData(np.random.default_rng(0).random((30, 3))).save(tmp_path / "cloud.vtp")
    for name, kind, hint in (("line.vtp", "lines", "- tube: {}"), ("cloud.vtp", "points", "delaunay_2d()")):
        with pytest.raises(PipelineError) as info:
            render_file(tmp_path / name)
        assert f"objects[0].source: the mesh has only {kind}, and shadepipe shades surfaces" in str(info.value)
        assert hint in str(info.value)


def distance_volume(tmp_path, n=64):
    volume = pv.ImageData(dimensions=(n, n, n), spacing=(2 / (n - 1),) * 3, origin=(-1, -1, -1))
    volume.point_data["distance"] = np.linalg.norm(volume.points, axis=1)
    volume.save(tmp_path / "distance.vti")
    return tmp_path / "distance.vti"


SHIPPED = Path(examples.__file__).parent  # the data files inside the pyvista package


@pytest.mark.parametrize("name", ["rectilinear.vtk", "uniform.vtk", "channels.vti"])
def test_every_grid_renders_as_its_outer_surface_with_its_arrays(name):
    """pyvista's own files (a rectilinear grid with the cell array 'Random Data', image volumes),
    shown as PyVista's add_mesh shows them: the outer surface, point and cell arrays kept."""
    data = pv.read(SHIPPED / name)
    assert isinstance(data, (pv.RectilinearGrid, pv.ImageData)) and all(d > 1 for d in data.dimensions)
    scene, image = render_file(SHIPPED / name)
    mesh, peer = scene.objects[0].mesh, data.extract_surface(algorithm="dataset_surface").triangulate()
    assert mesh.n_cells == peer.n_cells
    assert set(data.point_data.keys()) <= set(mesh.point_data.keys()) and set(data.cell_data.keys()) <= set(mesh.cell_data.keys())
    np.testing.assert_allclose(mesh.bounds, data.bounds, rtol=1e-6, atol=1e-6 * np.ptp(data.bounds))
    assert covered(image) > 0.05


def test_a_grid_coloured_by_a_missing_array_lists_point_and_cell_arrays():
    with pytest.raises(PipelineError) as info:
        render_file(SHIPPED / "rectilinear.vtk", material={"model": "lambert", "color": {"array": "pressure"}})
    assert ("objects[0].material.color.array: the mesh has no point or cell array 'pressure'; "
            "it has point arrays: none; cell arrays: Random Data") in str(info.value)


def dark_share(image):
    """The share of the object's pixels (those not the background, the corner's colour) darker than
    10 levels of 255, and the share of the picture the object covers."""
    seen = np.any(image != image[0, 0], axis=2)
    return (image.max(axis=2) < 10)[seen].mean(), seen.mean()


def left_handed_grid() -> pv.StructuredGrid:
    """A structured grid indexed left-handed, so its outer faces wind inwards."""
    x, y, z = np.meshgrid(np.linspace(1, -1, 10), np.linspace(-1, 1, 10), np.linspace(0, 1, 5), indexing="ij")
    return pv.StructuredGrid(x * (1 + z), y, z)


@pytest.mark.parametrize("name, make, steps", [
    ("wavelet.vti", pv.Wavelet, "[{contour: {array: RTData, values: [100, 200]}}]"),  # open sheets, seen from both sides
    ("inward.vts", left_handed_grid, "[]"),
])
def test_surfaces_are_lit_on_both_sides_from_the_cli(tmp_path, name, make, steps):
    """No black regions by default, as VTK's renderer lights them; ``two_sided: false`` keeps the
    one-sided look (its dark back faces show the check can fail)."""
    make().save(tmp_path / name)
    shares = {}
    for two_sided in (None, False):
        extra = "" if two_sided is None else "\n    two_sided: false"
        (tmp_path / "scene.yaml").write_text(
            f"render: {{size: [200, 160], background: [0.3, 0.3, 0.3]}}\nobjects:\n  - source: {{file: {name}}}\n"
            f"    filters: {steps}{extra}\n    material: {{model: blinn_phong, color: tan}}\n")
        out = tmp_path / f"{two_sided}.png"
        done = run_cli("render", "scene.yaml", "-o", str(out), cwd=tmp_path)
        assert done.returncode == 0 and done.stderr == "", done.stderr
        shares[two_sided] = dark_share(read_png(out)[..., :3])
    (dark, seen), (one_sided_dark, _) = shares[None], shares[False]
    assert seen > 0.1 and dark < 0.02 and one_sided_dark > 0.3, shares


def test_contoured_distance_field_is_the_exact_sphere(tmp_path):
    """Measured at 64³: mean 0.18, p99 0.89 (the marching-cubes facets against the exact sphere).
    Bounds mean 1, p99 4: the facets' error shrinks only with the grid."""
    common = {"render": {"size": [200, 160], "background": "black"}, "camera": {"position": [0, 0.4, 3.2], "focal_point": [0, 0, 0]},
              "lights": [{"type": "directional", "direction": [-1, -1, -1]}, {"type": "point", "position": [-2, 1, 2], "intensity": 0.6}]}
    material = {"model": "blinn_phong", "color": "tan", "specular": 0.4, "shininess": 24}
    contoured = pipeline.load({**common, "objects": [{"source": {"file": str(distance_volume(tmp_path))}, "material": material,
                                                       "filters": [{"contour": {"array": "distance", "values": [0.8]}}]}]})
    exact = pipeline.load({**common, "objects": [{"source": {"primitive": "sphere", "radius": 0.8}, "material": material}]})
    ref = render_reference(exact)
    mask = interior(ref.object_index >= 0, margin=3)
    de = delta_e(contoured.render(), ref.pixels)[mask]
    assert de.mean() <= 1.0 and np.percentile(de, 99) <= 4.0, (de.mean(), np.percentile(de, 99))


def test_contour_faces_point_towards_increasing_values():
    volume = pv.ImageData(dimensions=(24, 24, 24), spacing=(2 / 23,) * 3, origin=(-1, -1, -1))
    volume.point_data["distance"] = np.linalg.norm(volume.points, axis=1)
    volume.point_data["inverted"] = -volume.point_data["distance"]
    for name, value, outward in (("distance", 0.6, True), ("inverted", -0.6, False)):
        surface = filters.contour(volume, name, [value])
        normals = surface.compute_normals(auto_orient_normals=False, consistent_normals=False, cell_normals=True, point_normals=False)
        facing = np.einsum("ij,ij->i", normals.cell_data["Normals"], surface.cell_centers().points)
        assert (facing > 0).all() if outward else (facing < 0).all()
        reference = volume.contour([value], scalars=name, method="contour")
        assert surface.n_cells == reference.triangulate().n_cells  # VTK's contour, reoriented only
    with pytest.raises(ValueError, match=r"no isosurface of 'distance' at \[5.0\]: its values span"):
        filters.contour(volume, "distance", [5.0])
    with pytest.raises(ValueError, match="no point or cell array 'pressure'; the data has point arrays: distance, inverted; cell arrays: none"):
        filters.contour(volume, "pressure", [0.5])


def test_threshold_elevation_smooth_extract_surface_match_the_vtk_calls_they_wrap():
    plane = pv.Plane(i_resolution=10, j_resolution=10).triangulate()
    raised = filters.elevation(plane, low=(-0.5, 0, 0), high=(0.5, 0, 0))
    np.testing.assert_allclose(raised.point_data["elevation"], plane.points[:, 0] + 0.5, atol=1e-7)  # known answer
    vtk_elev = plane.elevation(low_point=(-0.5, 0, 0), high_point=(0.5, 0, 0), scalar_range=(0, 1))
    np.testing.assert_array_equal(raised.point_data["elevation"], vtk_elev.point_data["Elevation"])
    kept = filters.threshold(raised, "elevation", (0.0, 0.5))
    assert kept.n_cells == raised.threshold((0.0, 0.5), scalars="elevation", all_scalars=True).n_cells == 100
    with pytest.raises(ValueError, match="no cell of the data has 'elevation' in"):
        filters.threshold(raised, "elevation", (2, 3))
    bumpy = pv.Sphere(theta_resolution=30, phi_resolution=30)
    bumpy.points = bumpy.points * (1 + 0.05 * np.random.default_rng(1).standard_normal((bumpy.n_points, 1)))
    smoothed = filters.smooth(bumpy, iterations=15, pass_band=0.1)
    np.testing.assert_array_equal(smoothed.points, bumpy.smooth_taubin(n_iter=15, pass_band=0.1, normalize_coordinates=True).points)
    radius = np.linalg.norm(smoothed.points, axis=1)
    assert radius.std() < 0.5 * np.linalg.norm(bumpy.points, axis=1).std()
    beam = examples.load_hexbeam()
    assert filters.extract_surface(beam).n_cells == beam.extract_surface(algorithm="dataset_surface").n_cells


def test_threshold_of_a_volume_then_its_surface(tmp_path):
    scene, image = render_file(distance_volume(tmp_path, 16), filters=[{"threshold": {"array": "distance", "range": [0, 0.7]}}],
                               material={"model": "lambert", "color": {"array": "distance"}})
    mesh = scene.objects[0].mesh
    assert isinstance(mesh, pv.PolyData) and np.linalg.norm(mesh.points, axis=1).max() <= 0.7 + 2 / 15 * np.sqrt(3)
    assert covered(image) > 0.02
