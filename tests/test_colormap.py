"""Colour by data: the lookup, the pixels it gives, and its errors (docs/pipeline-file.md#colormap)."""
import numpy as np
import pytest
import pyvista as pv

import pipeline
from pipeline import PipelineError
from pipeline.reference import delta_e, render_reference
from pipeline.reference.mesh import render_interpolated
from pipeline.values.colormap import ColorMap, map_scalars
from tests.conftest import interior

KEY = {"name": "key", "type": "directional", "direction": [-1, -1, -1]}



def assert_four_plasma_bands(image: np.ndarray) -> None:
    """A 200-pixel-wide image whose x range [-0.5, 0.5] shows plasma's 4 entries in equal
    bands: band k covers columns 50k..50k+49 (two columns of margin each side)."""
    entries = pv.LookupTable("plasma", n_values=4).values[:, :3]
    for k in range(4):
        band = image[:, 50 * k + 2: 50 * k + 48].reshape(-1, 3)
        assert (band == entries[k]).all(), f"band {k}: {np.unique(band, axis=0)} vs {entries[k]}"

def decode(c):
    """IEC 61966-2-1, written out."""
    c = np.asarray(c, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def encode(c):
    c = np.asarray(c, dtype=np.float64)
    return np.where(c <= 0.0031308, 12.92 * c, 1.055 * c ** (1 / 2.4) - 0.055)


def test_lookup_is_the_floor_entry_clamped_and_nan_gray():
    cmap = ColorMap(array="s", cmap="viridis", n_colors=4)
    entries = pv.LookupTable("viridis", n_values=4).values[:, :3] / 255.0
    s = np.array([0.0, 0.2499, 0.25, 0.74, 0.99, 1.0, -3.0, 7.0, np.nan])
    expected_index = [0, 0, 1, 2, 3, 3, 0, 3]
    got = map_scalars(cmap, s, (0.0, 1.0), "linear")
    np.testing.assert_allclose(got[:8], decode(entries[expected_index]), rtol=1e-12)
    np.testing.assert_allclose(got[8], decode(np.rint(np.array(pv.Color("gray").float_rgb) * 255) / 255), rtol=1e-12)
    np.testing.assert_allclose(map_scalars(cmap, s, (0.0, 1.0), "display")[:8], entries[expected_index], rtol=1e-12)


def test_unlit_bands_come_out_as_the_colormaps_entries():
    """A plane coloured by x in 4 bands, unlit: each band is exactly its 8-bit entry on screen."""
    spec = {"render": {"size": [200, 100], "background": "black"},
            "camera": {"position": [0, 0, 2], "focal_point": [0, 0, 0], "projection": "parallel", "parallel_scale": 0.25},
            "objects": [{"source": {"primitive": "plane", "size": 1, "resolution": 40},
                         "filters": [{"elevation": {"low": [-0.5, 0, 0], "high": [0.5, 0, 0]}}],
                         "material": {"model": "unlit", "color": {"array": "elevation", "cmap": "plasma", "n_colors": 4}}}]}
    assert_four_plasma_bands(pipeline.load(spec).render())


def sphere_by_z(model, interpolation="phong", resolution=160, **material):
    return {"render": {"size": [200, 160], "background": "black"},
            "camera": {"position": [0, 0.3, 4.8], "focal_point": [0, 0, 0]}, "lights": [KEY],
            "objects": [{"source": {"primitive": "sphere", "radius": 1, "resolution": resolution},
                         "interpolation": interpolation, "edges": {"silhouette": False, "crease": False},
                         "filters": [{"elevation": {"low": [0, 0, -1], "high": [0, 0, 1]}}],
                         "material": {"model": model, "color": {"array": "elevation", "cmap": "viridis"}, **material}}]}


@pytest.mark.parametrize("model, material", [
    ("lambert", {"ambient": 0}),
    ("blinn_phong", {"specular": 0.7, "shininess": 30, "metal": True}),  # the metal highlight follows the colormap
    ("gooch", {"specular": 0.4}),
    ("unlit", {}),
])
def test_sphere_coloured_by_z_matches_the_reference(model, material):
    """Measured: mean 0.006–0.011, p99 0.27–0.43. Bounds 0.05 / 1.0 as for the models."""
    scene = pipeline.load(sphere_by_z(model, **material))
    gpu = scene.render()
    ref = render_reference(scene)
    mask = interior(ref.object_index >= 0)
    de = delta_e(gpu, ref.pixels)[mask]
    assert de.mean() <= 0.05 and np.percentile(de, 99) <= 1.0, (de.mean(), np.percentile(de, 99))


@pytest.mark.parametrize("interpolation", ["gouraud", "flat"])
def test_gouraud_maps_at_vertices_and_flat_per_face(interpolation):
    scene = pipeline.load(sphere_by_z("blinn_phong", interpolation, resolution=24, specular=0.5))
    gpu = scene.render().astype(int)
    ref, raster = render_interpolated(scene)
    diff = np.abs(gpu - ref.astype(int)).max(axis=2)
    assert (diff > 1).sum() <= (4 if interpolation == "flat" else 0)  # flat: pixels on shared edges


@pytest.mark.parametrize("interpolation", ["phong", "flat"])
def test_cell_arrays_give_one_colour_per_face(tmp_path, interpolation):
    """Four quads (eight triangles) with cell values 0..3 in 4 bands, unlit: four exact entries."""
    mesh = pv.Plane(i_size=1, j_size=0.5, i_resolution=4, j_resolution=1).triangulate()
    mesh.point_data.clear()
    mesh.cell_data["part"] = np.floor((mesh.cell_centers().points[:, 0] + 0.5) * 4)
    mesh.save(tmp_path / "parts.vtp")
    spec = {"render": {"size": [200, 100], "background": "black"},
            "camera": {"position": [0, 0, 2], "focal_point": [0, 0, 0], "projection": "parallel", "parallel_scale": 0.25},
            "objects": [{"source": {"file": str(tmp_path / "parts.vtp")}, "interpolation": interpolation,
                         "material": {"model": "unlit", "color": {"array": "part", "cmap": "plasma", "n_colors": 4}}}]}
    assert_four_plasma_bands(pipeline.load(spec).render())


def test_missing_and_unusable_arrays_are_input_errors(tmp_path):
    mesh = pv.Sphere()
    mesh.point_data["temperature"] = np.linspace(0, 1, mesh.n_points)
    mesh.point_data["flat"] = np.full(mesh.n_points, 3.0)
    mesh.point_data["empty"] = np.full(mesh.n_points, np.nan)
    mesh.point_data["velocity"] = np.ones((mesh.n_points, 3))
    mesh.cell_data["part"] = np.arange(mesh.n_cells, dtype=float)
    path = tmp_path / "data.vtp"
    mesh.save(path)

    def problem(color, **obj):
        with pytest.raises(PipelineError) as info:
            pipeline.load({"objects": [{"source": {"file": str(path)}, "material": {"model": "lambert", "color": color}, **obj}]})
        return str(info.value.problems[0])

    found = problem({"array": "pressure"})
    assert "objects[0].material.color.array: the mesh has no point or cell array 'pressure'" in found
    assert "temperature" in found and "velocity" in found and "part" in found
    assert "component 1 does not exist" in problem({"array": "temperature", "component": 1})
    assert "'empty' has no finite values" in problem({"array": "empty"})
    assert "'flat' is 3 everywhere: give range: [lo, hi]" in problem({"array": "flat"})
    assert "cell array (one colour per face): use interpolation flat or phong" in problem({"array": "part"}, interpolation="gouraud")
    assert "unknown colormap 'virdis'" in problem({"array": "temperature", "cmap": "virdis"})
    assert "range must be two finite numbers lo < hi" in problem({"array": "temperature", "range": [1, 0]})
    pipeline.load({"objects": [{"source": {"file": str(path)}, "material": {"model": "lambert", "color": {"array": "flat", "range": [0, 5]}}}]})


def test_scalar_bar_shows_the_unlit_colormap():
    plain = sphere_by_z("lambert")
    barred = sphere_by_z("lambert")
    barred["objects"][0]["material"]["color"]["scalar_bar"] = {"title": "height"}
    a, b = pipeline.load(plain).render(), pipeline.load(barred).render()
    changed = np.any(a != b, axis=2)
    assert changed[-40:].mean() > 0.05 and not changed[:60].any()  # a bar along the bottom, nothing else moved
    entries = {tuple(e) for e in pv.LookupTable("viridis", n_values=256).values[:, :3]}
    bar = {tuple(p) for p in b[-40:].reshape(-1, 3)}
    assert len(bar & entries) > 40  # the bar is drawn in the colormap's own (unlit) entries


@pytest.mark.parametrize("interpolation", ["phong", "gouraud"])
def test_apply_material_keeps_the_actors_scalar_colours(interpolation):
    """display mode, lambert under a headlight: VTK's own lighting of the same coloured actor, to one level."""
    mesh = pv.Sphere(theta_resolution=60, phi_resolution=60)
    mesh.point_data["z"] = mesh.points[:, 2]

    def shot(apply: bool):
        pl = pv.Plotter(off_screen=True, window_size=(160, 120), lighting="none")
        pl.add_light(pv.Light(light_type="headlight"))
        pl.ren_win.SetMultiSamples(0)
        pl.set_background("black")
        actor = pl.add_mesh(mesh, scalars="z", cmap="viridis", smooth_shading=True, show_scalar_bar=False,
                            interpolate_before_map=interpolation == "phong")
        if apply:
            pipeline.apply_material(actor, {"model": "lambert", "ambient": 0}, renderer=pl, color_space="display",
                                    interpolation=interpolation)
        pl.ren_win.Render()
        image = pl.screenshot(return_img=True)
        pl.close()
        return image.astype(int)

    theirs, ours = shot(False), shot(True)
    assert np.any(theirs > 40)  # lit and coloured
    diff = np.abs(ours - theirs).max(axis=2)
    # Measured: phong 0 levels; gouraud 1 (VTK lights per fragment even for GOURAUD; ours per
    # vertex, which on this 60-segment sphere under diffuse light differs by rounding only). Bound 1 and 3.
    assert diff.max() <= (1 if interpolation == "phong" else 3)


def test_colouring_by_a_vectors_component_maps_that_component_as_pyvista_does(tmp_path):
    """``component: 1`` maps the vectors' y (x is large and constant here, so the magnitude or x
    would map otherwise): pixels as PyVista's own ``add_mesh(scalars=..., component=1)``."""
    plane = pv.Plane(i_size=2, j_size=2, i_resolution=8, j_resolution=8).triangulate()
    y = np.asarray(plane.points)[:, 1]
    plane.point_data["flow"] = np.column_stack([np.full_like(y, 5.0), y, np.zeros_like(y)])
    plane.save(tmp_path / "flow.vtp")
    scene = pipeline.load({
        "render": {"size": [80, 80], "background": "black", "color_space": "display"},
        "camera": {"position": [0, 0, 4], "focal_point": [0, 0, 0], "view_up": [0, 1, 0]},
        "objects": [{"source": {"file": str(tmp_path / "flow.vtp")}, "interpolation": "gouraud",
                     "material": {"model": "unlit", "color": {"array": "flow", "component": 1, "cmap": "viridis"}}}]})
    ours = scene.render().astype(int)
    pl = scene.plotter()
    pl.clear_actors()
    pl.add_mesh(plane, scalars="flow", component=1, cmap="viridis", lighting=False, show_scalar_bar=False)
    theirs = pl.screenshot(return_img=True).astype(int)
    pl.close()
    assert np.unique(ours.reshape(-1, 3), axis=0).shape[0] > 20  # y varies: many colours
    assert np.percentile(np.abs(ours - theirs).max(axis=2), 99) <= 1
