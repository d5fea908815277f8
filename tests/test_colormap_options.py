"""Colour mapping as PyVista's ``add_mesh`` maps it: log_scale, above/below colours, categories,
annotations, and the scalar bar's options (docs/pipeline-file.md#colormap)."""
import numpy as np
import pytest
import pyvista as pv
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import pipeline
from pipeline import PipelineError
from pipeline.reference import delta_e, render_reference
from pipeline.reference.mesh import render_interpolated
from pipeline.values.colormap import ColorMap, fitted, map_scalars
from tests.conftest import interior

KEY = {"name": "key", "type": "directional", "direction": [-1, -1, -1]}
ABOVE, BELOW = "red", "blue"


def vtk_colors(cmap: ColorMap, s: np.ndarray, scalar_range) -> np.ndarray:
    """VTK's own lookup of ``s`` through ``cmap``'s table (8-bit, as its mapper stores colours)."""
    lut = cmap.lookup_table(scalar_range)
    lut.Build()
    return vtk_to_numpy(lut.MapScalars(numpy_to_vtk(s), 0, -1))[:, :3].astype(int)


@pytest.mark.parametrize("options", [
    {"log_scale": True, "above_color": ABOVE, "below_color": BELOW},
    {"log_scale": True},
    {"above_color": ABOVE, "below_color": BELOW},
    {"log_scale": True, "below_color": BELOW, "n_colors": 7},
])
def test_the_reference_lookup_is_vtks(options):
    """Values across, below (≤ 0 too) and above the range, ±∞ and NaN: the float64 lookup gives
    the 8-bit colours VTK's lookup table gives."""
    cmap = ColorMap(array="s", cmap="plasma", **{"n_colors": 5, **options})
    rng = np.random.default_rng(3)
    s = np.concatenate([10 ** rng.uniform(-3, 3, 400), rng.uniform(-5, 200, 400),
                        [0.0, -1.0, 0.1, 100.0, 100.0001, 0.0999, np.inf, -np.inf, np.nan]])
    ours = np.rint(map_scalars(cmap, s, (0.1, 100.0), "display") * 255).astype(int)
    assert (ours == vtk_colors(cmap, s, (0.1, 100.0))).all()


def test_categories_count_the_distinct_values_as_pyvista_does():
    mesh = pv.Plane(i_resolution=6, j_resolution=1).triangulate()
    values = np.floor((mesh.points[:, 0] + 0.5) * 5).astype(float)  # 0..5: six values
    values[0] = np.nan
    mesh.point_data["part"] = values
    pl = pv.Plotter(off_screen=True)
    actor = pl.add_mesh(mesh, scalars="part", categories=True)
    theirs = actor.mapper.lookup_table.n_values
    pl.close()
    assert fitted(ColorMap(array="part", categories=True), mesh).n_colors == theirs == 7


def scene_of(tmp_path, mesh: pv.PolyData, color: dict, color_space="linear", interpolation="phong", size=(200, 160)):
    path = tmp_path / "data.vtp"
    mesh.save(path)
    return {"render": {"size": list(size), "background": "black", "color_space": color_space},
            "camera": {"position": [0, 0.3, 4.8], "focal_point": [0, 0, 0]}, "lights": [KEY],
            "objects": [{"source": {"file": str(path)}, "interpolation": interpolation,
                         "material": {"model": "lambert", "ambient": 0, "color": color}}]}


def decades_sphere(resolution: int = 160) -> pv.PolyData:
    """A sphere whose ``s`` runs over six decades with y, up on screen (1e-3 .. 1e3), 0 on a cap at the bottom."""
    mesh = pv.Sphere(radius=1, theta_resolution=resolution, phi_resolution=resolution)
    y = mesh.points[:, 1]
    mesh.point_data["s"] = np.where(y < -0.9, 0.0, 10 ** (3 * y))
    return mesh


LOG = {"array": "s", "cmap": "viridis", "log_scale": True, "range": [0.01, 100], "n_colors": 12,
       "above_color": ABOVE, "below_color": BELOW}


def beyond_range_pixels(image: np.ndarray) -> tuple[int, int]:
    """How many pixels are lit red (above the range) and blue (below it)."""
    red = (image[..., 0] > 60) & (image[..., 1] < 10) & (image[..., 2] < 10)
    blue = (image[..., 2] > 60) & (image[..., 0] < 10) & (image[..., 1] < 10)
    return red.sum(), blue.sum()


def test_log_scale_with_above_and_below_matches_the_reference(tmp_path):
    """Phong: measured mean 0.02, p99 0. Bounds as for the models: 0.05 / 1.0."""
    scene = pipeline.load(scene_of(tmp_path, decades_sphere(), LOG))
    gpu = scene.render()
    ref = render_reference(scene)
    mask = interior(ref.object_index >= 0)
    de = delta_e(gpu, ref.pixels)[mask]
    assert de.mean() <= 0.05 and np.percentile(de, 99) <= 1.0, (de.mean(), np.percentile(de, 99))
    assert min(beyond_range_pixels(gpu)) > 100  # both beyond-range colours are on screen, lit


def test_log_scale_with_above_and_below_maps_at_the_vertices_for_gouraud(tmp_path):
    scene = pipeline.load(scene_of(tmp_path, decades_sphere(48), LOG, interpolation="gouraud"))  # the reference rasterises each face
    gpu = scene.render().astype(int)
    ref, _ = render_interpolated(scene)
    assert (np.abs(gpu - ref.astype(int)).max(axis=2) > 1).sum() == 0
    assert min(beyond_range_pixels(gpu)) > 100


def pyvista_peer(scene, mesh: pv.PolyData, interpolation: str, **add_mesh) -> np.ndarray:
    """``mesh`` through plain ``add_mesh`` in the scene's own plotter (its camera and VTK lights)."""
    pl = scene.plotter()
    pl.clear_actors()
    pl.add_mesh(mesh, smooth_shading=True, show_scalar_bar=False, ambient=0, diffuse=1, specular=0,
                interpolate_before_map=interpolation == "phong", **add_mesh)
    pl.ren_win.Render()
    image = pl.screenshot(return_img=True).astype(int)
    pl.close()
    return image


@pytest.mark.parametrize("interpolation", ["phong", "gouraud"])
def test_log_scale_above_below_match_pyvistas_add_mesh(tmp_path, interpolation):
    """display mode, lambert under one directional light: PyVista's own ``add_mesh(log_scale=True,
    above_color=..., below_color=..., clim=...)`` under VTK's lighting. Measured 0 levels at the 99th
    percentile (phong: 0 everywhere; gouraud: 1, at most 2 at 6 pixels: VTK lights per fragment, ours per
    vertex). Bound 1 at the 99th percentile."""
    mesh = decades_sphere()
    scene = pipeline.load(scene_of(tmp_path, mesh, LOG, "display", interpolation))
    ours = scene.render().astype(int)
    theirs = pyvista_peer(scene, scene.objects[0].mesh, interpolation, scalars="s", cmap="viridis", log_scale=True,
                          clim=[0.01, 100], n_colors=12, above_color=ABOVE, below_color=BELOW)
    assert np.unique(ours.reshape(-1, 3), axis=0).shape[0] > 50
    assert np.percentile(np.abs(ours - theirs).max(axis=2), 99) <= 1


def test_categories_match_pyvistas_add_mesh(tmp_path):
    """Gouraud, display mode: measured 1 level at the 99th percentile, at most 2 (14 pixels). Bound 1."""
    mesh = pv.Sphere(radius=1, theta_resolution=120, phi_resolution=120)
    mesh.point_data["part"] = np.floor((mesh.points[:, 2] + 1) * 2.5)  # 0..5
    color = {"array": "part", "cmap": "tab10", "categories": True}
    scene = pipeline.load(scene_of(tmp_path, mesh, color, "display", "gouraud"))
    assert scene.objects[0].color_map.n_colors == 6
    ours = scene.render().astype(int)
    theirs = pyvista_peer(scene, scene.objects[0].mesh, "gouraud", scalars="part", cmap="tab10", categories=True)
    assert np.percentile(np.abs(ours - theirs).max(axis=2), 99) <= 1


def test_mapping_errors_are_located(tmp_path):
    def problem(color, mesh=None):
        with pytest.raises(PipelineError) as info:
            pipeline.load(scene_of(tmp_path, mesh if mesh is not None else decades_sphere(), color))
        return str(info.value.problems[0])

    assert "objects[0].material.color.range: log_scale maps log10 of the values: the range must be positive" in problem(
        {"array": "s", "log_scale": True, "range": [0, 10]})
    assert "log_scale needs a positive range: give range: [lo, hi] with lo > 0" in problem({"array": "s", "log_scale": True})
    assert "give n_colors or categories" in problem({"array": "s", "categories": True, "n_colors": 8})
    assert "scalar_bar.fmt: fmt must be a printf format of one number" in problem(
        {"array": "s", "scalar_bar": {"fmt": "%s"}})
    assert "scalar_bar.position: position is [x, y], fractions of the window" in problem(
        {"array": "s", "scalar_bar": {"position": [0.5, 2]}})


PLAIN_LOG = {"array": "s", "log_scale": True, "range": [0.01, 100]}  # no red or blue on the sphere


def bar_masks(tmp_path, bar: dict, size=(400, 300)) -> tuple[np.ndarray, np.ndarray]:
    """The scalar bar's title pixels and its tick label pixels, drawn in two colours."""
    spec = scene_of(tmp_path, decades_sphere(), {**PLAIN_LOG, "scalar_bar": bar}, size=size)
    spec["render"]["background"] = "white"
    pl = pipeline.load(spec).plotter()
    actor = next(iter(pl.scalar_bars.values()))
    actor.GetTitleTextProperty().SetColor(1, 0, 0)
    actor.GetLabelTextProperty().SetColor(0, 0, 1)
    pl.ren_win.Render()
    image = pl.screenshot(return_img=True).astype(int)
    pl.close()
    r, g, b = image[..., 0], image[..., 1], image[..., 2]
    return (r > 150) & (g < 100) & (b < 100), (b > 150) & (r < 100) & (g < 100)


def box(mask: np.ndarray) -> np.ndarray:
    """Rows and columns covered by ``mask``'s bounding box, as a mask."""
    ys, xs = np.nonzero(mask)
    out = np.zeros_like(mask)
    out[ys.min():ys.max() + 1, xs.min():xs.max() + 1] = True
    return out


@pytest.mark.parametrize("bar, size", [
    ({"title": "height"}, (400, 300)),
    ({"title": "Temperature (K)", "fmt": "%.1f", "n_labels": 3}, (800, 200)),
    ({"title": "height", "vertical": True, "position": [0.75, 0.2]}, (400, 300)),
    ({"title": "height", "vertical": True, "position": [0.7, 0.1], "width": 0.1, "height": 0.8}, (200, 150)),
])
def test_the_bars_title_never_overlaps_its_labels(tmp_path, bar, size):
    """PyVista's default bar draws its title into the labels' top rows (3 rows at 400x300)."""
    title, labels = bar_masks(tmp_path, bar, size)
    assert title.sum() > 20 and labels.sum() > 20
    assert not (box(title) & box(labels)).any()


def test_bar_options_move_and_label_it(tmp_path):
    _, right = bar_masks(tmp_path, {"vertical": True, "position": [0.8, 0.2]})
    _, bottom = bar_masks(tmp_path, {"position": [0.3, 0.02], "n_labels": 2})
    _, none = bar_masks(tmp_path, {"n_labels": 0})
    assert np.nonzero(right)[1].min() > 300 and np.nonzero(bottom)[0].min() > 240 and not none.any()


def test_annotations_are_written_on_the_bar(tmp_path):
    spec = scene_of(tmp_path, decades_sphere(), {**LOG, "annotations": {1: "one", 10: "ten"}, "scalar_bar": True},
                    size=(400, 300))
    pl = pipeline.load(spec).plotter()
    actor = next(iter(pl.scalar_bars.values()))
    lut = actor.GetLookupTable()
    pl.close()
    assert [lut.GetAnnotation(i) for i in range(lut.GetNumberOfAnnotatedValues())] == ["one", "ten"]
    plain = pipeline.load(scene_of(tmp_path, decades_sphere(), {**LOG, "scalar_bar": True}, size=(400, 300))).render()
    annotated = pipeline.load(spec).render()
    assert (plain != annotated).any(axis=2)[200:].sum() > 10  # leaders and labels at the bar (measured 27 pixels)
