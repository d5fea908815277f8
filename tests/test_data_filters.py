"""The data filters with PyVista's names (docs/filters.md): each, run from a pipeline file, gives the
surface PyVista's own filter gives on the same data (same points, same faces), and refuses what it
cannot do with a located message that lists the data's arrays."""
import re
from pathlib import Path

import numpy as np
import pytest
import pyvista as pv
from pyvista import examples

import filters
import pipeline
from filters.constants import TUBE_RADIUS
from filters.glyph import GEOMETRY
from pipeline import PipelineError
from tests.conftest import run_cli

SHIPPED = Path(examples.__file__).parent  # the data files inside the pyvista package


def wavelet() -> pv.ImageData:
    """VTK's wavelet source, 13³ points, with its gradient as a vector field."""
    return pv.Wavelet(extent=(-6, 6, -6, 6, -6, 6)).compute_derivative(scalars="RTData", gradient="gradient")


def shown(data: pv.DataSet) -> pv.PolyData:
    """What a scene shows of a PyVista result: its outer surface, as triangles."""
    surface = data if isinstance(data, pv.PolyData) else data.extract_surface(algorithm="dataset_surface")
    return surface.triangulate()


def tubes(lines: pv.PolyData, radius: float, n_sides: int = 20, capping: bool = True) -> pv.PolyData:
    """PyVista's tubes around lines joined into polylines first (so no cap at every segment)."""
    return lines.strip(join=True, max_length=lines.n_cells + 1).tube(radius=radius, n_sides=n_sides,
                                                                      capping=capping).triangulate()


EXTENSIONS = {pv.PolyData: "vtp", pv.ImageData: "vti", pv.UnstructuredGrid: "vtu", pv.StructuredGrid: "vts"}


def scene_mesh(tmp_path: Path, data: pv.DataSet | Path, steps: list) -> pv.PolyData:
    """The mesh a pipeline file of ``data`` (saved, or a file) and ``steps`` shades; a last
    ``normals`` step that never splits keeps the surface's points as the filters left them."""
    if isinstance(data, pv.DataSet):
        path = tmp_path / f"data.{EXTENSIONS[type(data)]}"
        data.save(path)
        data = path
    scene = pipeline.load({"render": {"size": [40, 30]}, "objects": [{"source": {"file": str(data)}, "filters": [*steps, {"normals": {"crease_angle": 180}}]}]})
    return scene.objects[0].mesh


def assert_same_surface(mesh: pv.PolyData, peer: pv.PolyData) -> None:
    assert (mesh.n_points, mesh.n_cells) == (peer.n_points, peer.n_cells)
    np.testing.assert_allclose(mesh.points, peer.points, rtol=0, atol=1e-6 * peer.length)
    np.testing.assert_array_equal(mesh.regular_faces, peer.regular_faces)


SPHERE = SHIPPED / "sphere.ply"
NUT = SHIPPED / "nut.ply"
BOX = [-3.0, 2.0, -4.0, 1.0, -2.0, 5.0]
# (data, the pipeline file's filter steps, PyVista's own calls on the same data)
PEERS = {
    "clip plane": (wavelet, [{"clip": {"plane": {"normal": [1, 1, 0], "origin": [1, 0, 0]}}}],
                   lambda d: d.clip(normal=(1, 1, 0), origin=(1, 0, 0))),
    "clip box, inside": (wavelet, [{"clip": {"box": {"bounds": BOX}, "invert": False}}],
                         lambda d: d.clip_box(BOX, invert=False)),
    "clip box, crinkled": (wavelet, [{"clip": {"box": {"bounds": BOX}, "crinkle": True}}],
                           lambda d: d.clip_box(BOX, crinkle=True)),
    "clip scalar": (lambda: pv.read(SHIPPED / "uniform.vtk"), [{"clip": {"scalar": {"scalars": "Spatial Point Data", "value": 400}}}],
                    lambda d: d.clip_scalar(scalars="Spatial Point Data", value=400)),
    "slice of a volume": (wavelet, [{"slice": {"normal": "z", "origin": [0, 0, 1.5]}}], lambda d: d.slice(normal="z", origin=(0, 0, 1.5))),
    "warp_by_scalar": (wavelet, [{"warp_by_scalar": {"scalars": "RTData", "factor": 0.02}}],
                       lambda d: d.warp_by_scalar(scalars="RTData", factor=0.02)),
    "warp_by_scalar along a normal": (examples.load_hexbeam, [{"warp_by_scalar": {"scalars": "sample_point_scalars",
                                                                                  "factor": 0.01, "normal": [1, 0, 0]}}],
                                      lambda d: d.warp_by_scalar(scalars="sample_point_scalars", factor=0.01, normal=(1, 0, 0))),
    "warp_by_vector": (examples.load_sphere_vectors, [{"warp_by_vector": {"vectors": "vectors", "factor": 0.3}}],
                       lambda d: d.warp_by_vector(vectors="vectors", factor=0.3)),
    "glyph": (examples.load_sphere_vectors, [{"glyph": {"orient": "vectors", "scale": "vectors", "factor": 0.1}}],
              lambda d: d.glyph(geom=GEOMETRY["arrow"](), orient="vectors", scale="vectors", factor=0.1)),
    "glyph spheres, merged": (wavelet, [{"glyph": {"geom": "sphere", "scale": "RTData", "factor": 0.004, "tolerance": 0.1}}],
                              lambda d: d.glyph(geom=GEOMETRY["sphere"](), orient=False, scale="RTData", factor=0.004, tolerance=0.1)),
    "glyph cones": (wavelet, [{"glyph": {"geom": "cone", "orient": "gradient", "factor": 0.5, "tolerance": 0.2}}],
                    lambda d: d.glyph(geom=GEOMETRY["cone"](), orient="gradient", scale=False, factor=0.5, tolerance=0.2)),
    "streamlines from a line": (wavelet, [{"streamlines": {"vectors": "gradient", "pointa": [-4, -4, 1], "pointb": [4, -4, 1],
                                                           "n_points": 4, "radius": 0.05}}],
                                lambda d: tubes(d.streamlines("gradient", pointa=(-4, -4, 1), pointb=(4, -4, 1), n_points=4), 0.05)),
    "streamlines from points, forward": (wavelet, [{"streamlines": {"vectors": "gradient", "points": [[1, 2, 3], [-2, 0, 1]],
                                                                    "integration_direction": "forward", "max_length": 8,
                                                                    "n_sides": 8}}],
                                         lambda d: tubes(d.streamlines_from_source(pv.PolyData([[1.0, 2, 3], [-2, 0, 1]]), "gradient",
                                                                                   integration_direction="forward", max_length=8),
                                                         TUBE_RADIUS * d.length, n_sides=8)),
    "connectivity, largest": (wavelet, [{"threshold": {"array": "RTData", "range": [0, 130]}},
                                        {"connectivity": {"extraction_mode": "largest"}}],
                              lambda d: d.threshold((0, 130), scalars="RTData", all_scalars=True).connectivity("largest")),
    "tube": (lambda: pv.read(NUT).slice(normal="z"), [{"tube": {"radius": 0.4, "n_sides": 6, "capping": False}}],
             lambda d: tubes(d, 0.4, n_sides=6, capping=False)),
    "subdivide, loop": (SPHERE, [{"subdivide": {"nsub": 1, "subfilter": "loop"}}], lambda d: d.subdivide(1, subfilter="loop")),
    "subdivide, butterfly": (NUT, [{"subdivide": {"nsub": 2, "subfilter": "butterfly"}}], lambda d: d.subdivide(2, subfilter="butterfly")),
    "fill_holes": (SHIPPED / "airplane.ply", [{"fill_holes": {"hole_size": 100}}], lambda d: d.fill_holes(100)),
    "feature_edges": (NUT, [{"feature_edges": {"feature_angle": 40}}],
                      lambda d: tubes(d.extract_feature_edges(40), TUBE_RADIUS * d.length)),
    "feature_edges, every edge": (SPHERE, [{"feature_edges": {"feature_edges": False, "radius": 1, "n_sides": 3}}],
                                  lambda d: tubes(d.extract_feature_edges(feature_edges=False), 1, n_sides=3)),
}


@pytest.mark.parametrize("name", PEERS)
def test_each_filter_gives_pyvistas_surface(tmp_path, name):
    make, steps, peer_of = PEERS[name]
    data = pv.read(make) if isinstance(make, Path) else make()
    source = make if isinstance(make, Path) else data
    mesh, peer = scene_mesh(tmp_path, source, steps), shown(peer_of(data))
    assert_same_surface(mesh, peer)
    before = shown(data)  # the filter changed what is shown
    assert mesh.n_points != before.n_points or mesh.n_cells != before.n_cells or not np.allclose(mesh.points, before.points)


def test_data_conversions_average_as_pyvista_does(tmp_path):
    beam = examples.load_hexbeam()
    mesh = scene_mesh(tmp_path, beam, [{"cell_data_to_point_data": {}}])
    peer = shown(beam.cell_data_to_point_data())
    assert "sample_cell_scalars" not in mesh.cell_data
    np.testing.assert_allclose(mesh.point_data["sample_cell_scalars"], peer.point_data["sample_cell_scalars"])
    assert np.unique(mesh.point_data["sample_cell_scalars"]).size > np.unique(beam.cell_data["sample_cell_scalars"]).size
    mesh = scene_mesh(tmp_path, beam, [{"point_data_to_cell_data": {"pass_point_data": True}}])
    peer = shown(beam.point_data_to_cell_data(pass_point_data=True))
    np.testing.assert_allclose(mesh.cell_data["sample_point_scalars"], peer.cell_data["sample_point_scalars"])
    assert "sample_point_scalars" in mesh.point_data


def test_connectivity_labels_every_region_largest_first(tmp_path):
    steps = [{"threshold": {"array": "RTData", "range": [0, 130]}}, {"connectivity": {}}]
    mesh = scene_mesh(tmp_path, wavelet(), steps)
    regions = np.bincount(np.asarray(mesh.cell_data["RegionId"]))
    peer = wavelet().threshold((0, 130), scalars="RTData", all_scalars=True).connectivity()
    np.testing.assert_array_equal(regions, np.bincount(shown(peer).cell_data["RegionId"]))
    assert len(regions) > 1 and np.all(np.diff(regions) <= 0)


def distance_to_segments(points: np.ndarray, lines: pv.PolyData) -> np.ndarray:
    """Each point's distance to the nearest segment of ``lines``."""
    a, b = lines.points[lines.lines.reshape(-1, 3)[:, 1]], lines.points[lines.lines.reshape(-1, 3)[:, 2]]
    ab = b - a
    t = np.clip(np.einsum("pij,ij->pi", points[:, None] - a, ab) / np.einsum("ij,ij->i", ab, ab), 0, 1)
    return np.linalg.norm(points[:, None] - (a + t[..., None] * ab), axis=2).min(axis=1)


def test_a_surfaces_slice_is_a_tube_of_the_default_radius_around_pyvistas_cut(tmp_path):
    data = pv.read(SPHERE)
    mesh = scene_mesh(tmp_path, SPHERE, [{"slice": {"normal": "z", "origin": [0, 0, 0.1]}}])
    cut = data.slice(normal="z", origin=(0, 0, 0.1))
    assert cut.n_lines > 0 and cut.n_cells == cut.n_lines  # PyVista's slice of a surface: lines
    radius = TUBE_RADIUS * data.length
    distance = distance_to_segments(np.asarray(mesh.points, dtype=np.float64), cut)
    np.testing.assert_allclose(distance, radius, rtol=0.03)  # on the tube (joints bend it a little)
    assert mesh.is_all_triangles and mesh.n_cells == tubes(cut, radius).n_cells


def test_moved_points_get_normals_of_their_new_shape(tmp_path):
    """warp_by_vector moves the file's sphere: the normals it brought would shade the old sphere."""
    data = examples.load_sphere_vectors()
    data.save(tmp_path / "s.vtp")
    scene = pipeline.load({"objects": [{"source": {"file": str(tmp_path / "s.vtp")},
                                        "filters": [{"warp_by_vector": {"vectors": "vectors", "factor": 3}}]}]})
    mesh = scene.objects[0].mesh
    warped = data.warp_by_vector(vectors="vectors", factor=3)
    np.testing.assert_allclose(mesh.point_data["Normals"], filters.normals(warped).point_data["Normals"], atol=1e-5)
    turned = np.einsum("ij,ij->i", filters.normals(warped, crease_angle=180).point_data["Normals"], data.point_data["Normals"])
    assert turned.min() < 0.9  # the field moved the points enough to turn the faces


ERRORS = [
    ("warp_by_scalar: {scalars: pressure}", "no point array 'pressure'; the data has point arrays: RTData, gradient; "
     "cell arrays: none"),
    ("warp_by_vector: {vectors: RTData}", "'RTData' has 1 component, and 3 are needed; the data has point arrays: "
     "RTData, gradient; cell arrays: none"),
    ("glyph: {orient: RTData}", "'RTData' has 1 component, and 3 are needed"),
    ("streamlines: {vectors: speed, pointa: [0, 0, 0], pointb: [1, 1, 1]}", "no point array 'speed'; the data has"),
    ("clip: {plane: {normal: x, origin: [7, 0, 0]}, invert: false}",
     "clipping by the plane x through (7, 0, 0) keeps no cell of the data (bounds x -6..6, y -6..6, z -6..6; "
     "point arrays: RTData, gradient; cell arrays: none); flip invert to keep the other side"),
    ("clip: {scalar: {scalars: RTData, value: 1000}, invert: false}", "clipping by 'RTData' above 1000 keeps no cell"),
    ("slice: {normal: [0, 0, 1], origin: [0, 0, 9]}", "the plane (0, 0, 1) through (0, 0, 9) misses the data "
     "(bounds x -6..6, y -6..6, z -6..6; point arrays: RTData, gradient; cell arrays: none)"),
    ("streamlines: {vectors: gradient, points: [[50, 50, 50]]}", "no streamline: no seed lies in the data"),
    ("cell_data_to_point_data: {}", "the data has no cell array to convert (point arrays: RTData, gradient; "
     "cell arrays: none)"),
]


@pytest.mark.parametrize("step, message", ERRORS, ids=[e[0].split(":")[0] + str(i) for i, e in enumerate(ERRORS)])
def test_a_refused_filter_is_located_in_the_file(tmp_path, step, message):
    wavelet().save(tmp_path / "w.vti")
    (tmp_path / "s.yaml").write_text(f"objects:\n  - source: {{file: w.vti}}\n    filters:\n      - extract_surface: {{}}\n"
                                     f"      - {step}\n")
    with pytest.raises(PipelineError) as info:
        pipeline.load(tmp_path / "s.yaml")
    name = step.split(":")[0]
    assert str(info.value).startswith(f"{tmp_path / 's.yaml'}:5 objects[0].filters[1].{name}: {message}")


def test_the_command_says_where_in_one_line(tmp_path):
    examples.load_hexbeam().save(tmp_path / "beam.vtu")
    (tmp_path / "s.yaml").write_text("objects:\n  - source: {file: beam.vtu}\n    filters:\n"
                                     "      - warp_by_scalar: {scalars: sample_cell_scalars}\n")
    done = run_cli("render", "s.yaml", "-o", str(tmp_path / "out.png"), cwd=tmp_path)
    assert done.returncode == 2 and not (tmp_path / "out.png").exists()
    assert done.stderr.strip().splitlines() == [
        "s.yaml:4 objects[0].filters[0].warp_by_scalar: 'sample_cell_scalars' is a cell array and a point "
        "array is needed (a cell_data_to_point_data step before makes one); the data has point arrays: "
        "sample_point_scalars, VTKorigID; cell arrays: sample_cell_scalars"]


@pytest.mark.parametrize("step, message", [
    ({"clip": {"plane": {}, "box": {"bounds": BOX}}}, "give exactly one cut: plane, box or scalar"),
    ({"clip": {"box": {"bounds": [1, 0, 0, 1, 0, 1]}}}, "each min <= its max"),
    ({"streamlines": {"vectors": "gradient"}}, "give starting points: points, or pointa and pointb"),
    ({"glyph": {"geom": "teapot"}}, "'arrow', 'sphere' or 'cone'"),
    ({"subdivide": {"nsub": 0}}, "subdivide.nsub: must be >= 1"),
])
def test_bad_parameters_are_refused_at_load(step, message):
    with pytest.raises(PipelineError, match=message):
        pipeline.load({"objects": [{"source": {"primitive": "sphere"}, "filters": [step]}]})


def test_a_surface_without_lines_or_feature_edges_says_so(tmp_path):
    for step, message in (({"tube": {}}, "objects[0].filters[0].tube: the data has no lines to draw as tubes"),
                          ({"feature_edges": {}}, "objects[0].filters[0].feature_edges: the surface has no such edge")):
        with pytest.raises(PipelineError, match=re.escape(message)):
            pipeline.load({"objects": [{"source": {"primitive": "sphere"}, "filters": [step]}]})


def test_a_file_of_lines_is_shaded_with_its_tubes_own_normals(tmp_path):
    lines = pv.read(NUT).slice(normal="z")
    lines.save(tmp_path / "lines.vtp")
    scene = pipeline.load({"objects": [{"source": {"file": str(tmp_path / "lines.vtp")}, "filters": [{"tube": {}}]}]})
    mesh = scene.objects[0].mesh
    peer = lines.strip(join=True, max_length=lines.n_cells + 1).tube(radius=TUBE_RADIUS * lines.length).triangulate()
    assert mesh.n_points == peer.n_points  # smooth round tubes: no crease split them
    np.testing.assert_allclose(mesh.point_data["Normals"], peer.point_data["TubeNormals"], atol=1e-6)
