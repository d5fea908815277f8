"""The data filters with PyVista's names (docs/filters.md): each, run from a pipeline file, gives the
surface PyVista's own filter gives on the same data (same points, same faces), and refuses what it
cannot do with a located message that lists the data's arrays."""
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
    "fill_holes": (SPHERE, [{"clip": {"plane": {"normal": "z", "origin": [0, 0, 0.3]}}}, {"fill_holes": {"hole_size": 1}}],
                   lambda d: d.clip(normal="z", origin=(0, 0, 0.3)).fill_holes(1)),
    "feature_edges": (NUT, [{"feature_edges": {"feature_angle": 40}}],
                      lambda d: tubes(d.extract_feature_edges(40, manifold_edges=False), TUBE_RADIUS * d.length)),
}


@pytest.mark.parametrize("name", PEERS)
def test_each_filter_gives_pyvistas_surface(tmp_path, name):
    make, steps, peer_of = PEERS[name]
    data = pv.read(make) if isinstance(make, Path) else make()
    source = make if isinstance(make, Path) else data
    mesh = scene_mesh(tmp_path, source, steps)
    assert_same_surface(mesh, shown(peer_of(data)))
