"""The hostile value reproducers: tracebacks, runaway memory and silent flat images from values
a user may write. Each ends in exit 2 with a located line, or renders an image that shows the
object."""
from __future__ import annotations

import resource
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import pyvista as pv

import pipeline
from tests.conftest import cli_env

#: The hostile runs' address-space cap.
MEMORY_CAP = 3 * 2**30


def _cap() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP, MEMORY_CAP))


def render_capped(scene: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pipeline.cli", "render", str(scene), "-o", str(scene.with_suffix(".png"))],
                          capture_output=True, text=True, timeout=120, preexec_fn=_cap, env=cli_env())


@pytest.mark.parametrize("source, message", [
    # 4096 aborted in VTK (std::bad_alloc) under the cap; 2048 renders
    ("{primitive: sphere, resolution: 4096}", "objects[0].source.resolution: must be <= 2048, got 4096"),
    ("{primitive: torus, resolution: 2048}", "objects[0].source.resolution: must be <= 1448, got 2048"),
    ("{primitive: plane, resolution: 4096}", "objects[0].source.resolution: must be <= 2048, got 4096"),
])
def test_primitive_resolutions_are_bounded(tmp_path, source, message):
    scene = tmp_path / "s.yaml"
    scene.write_text(f"objects:\n  - source: {source}\n")
    with pytest.raises(pipeline.PipelineError) as error:
        pipeline.load(scene)
    assert [str(p) for p in error.value.problems] == [f"{scene}:2 {message}"]


def test_an_object_too_big_for_the_memory_left_is_a_located_error(tmp_path):
    """A 2048 sphere shaded flat (8.4M exploded triangles) under the cap: NumPy's MemoryError or
    VTK's abort before; now refused up front with what it needs and what is left."""
    scene = tmp_path / "s.yaml"
    scene.write_text("render: {size: [40, 30]}\nobjects:\n  - source: {primitive: sphere, resolution: 2048}\n"
                     "    interpolation: flat\n")
    result = render_capped(scene)
    assert result.returncode == 2, result.stderr
    assert result.stderr.startswith(f"{scene}:3 objects[0].source: shading its 8380416 triangles (flat) needs about ")
    assert "MiB left: use a coarser mesh or resolution" in result.stderr
    assert not scene.with_suffix(".png").exists()


@pytest.mark.parametrize("step, message", [
    ("{smooth: {pass_band: 1e-300}}", "objects[0].filters[0].smooth.pass_band: must be >= 1e-12, got 1e-300"),
    ("{smooth: {iterations: 10000}}", "objects[0].filters[0].smooth: 10000 iterations of 998002 points are more "
                                      "than 1e+09 point-iterations (about 40 s); use fewer iterations or a coarser mesh"),
])
def test_smooth_refuses_what_makes_nan_or_runs_for_minutes(tmp_path, step, message):
    scene = tmp_path / "s.yaml"
    scene.write_text(f"objects:\n  - source: {{primitive: sphere, resolution: 1000}}\n    filters: [{step}]\n")
    with pytest.raises(pipeline.PipelineError) as error:
        pipeline.load(scene)
    assert [str(p) for p in error.value.problems] == [f"{scene}:3 {message}"]


def test_smooth_that_makes_points_nan_is_an_error_not_a_traceback():
    """The schema's 1e-12 keeps files away from it; the filter refuses NaN points itself."""
    import filters

    with pytest.raises(ValueError, match=r"smoothing made 842 of 842 points non-finite \(NaN\); pass_band 1e-300 is too small"):
        filters.smooth(pv.Sphere(theta_resolution=30, phi_resolution=30), pass_band=1e-300)


@pytest.mark.parametrize("scale, ok", [(1e-20, False), (1e-14, True)])
def test_a_mesh_too_small_for_float32_is_refused(tmp_path, scale, ok):
    """Measured: a unit sphere at 1e-20 still rendered, at 1e-25 it was an empty frame; 1e-15 is the bound."""
    mesh = pv.Sphere()
    mesh.points *= scale
    mesh.save(tmp_path / "tiny.ply")
    scene = tmp_path / "s.yaml"
    scene.write_text("render: {size: [40, 30]}\nobjects:\n  - source: {file: tiny.ply}\n")
    if ok:
        assert len(np.unique(pipeline.load(scene).render().reshape(-1, 3), axis=0)) > 1
        return
    with pytest.raises(pipeline.PipelineError) as error:
        pipeline.load(scene)
    assert [str(p) for p in error.value.problems] == [
        f"{scene}:3 objects[0].source: the mesh is {scale:.3g} across; at least 1e-15 is drawn (scale it up, e.g. transform: {{scale: ...}})"]


def test_a_transform_that_shrinks_a_mesh_below_the_bound_is_located_at_the_transform():
    with pytest.raises(pipeline.PipelineError) as error:
        pipeline.load({"objects": [{"source": {"primitive": "sphere", "radius": 1e-10},
                                    "transform": {"scale": [1e-6, 1e-6, 1e-6]}}]})
    assert [str(p) for p in error.value.problems] == [
        "<dict> objects[0].transform: the mesh is 2e-16 across; at least 1e-15 is drawn (scale it up, e.g. transform: {scale: ...})"]


def test_a_structured_grid_with_every_default_shows_light_blue_on_white(tmp_path):
    """The reported 6x6x6 grid: a white object on white, head-on, before; the default material
    colour is now PyVista's #add8e6 (the background stays white and the -z camera)."""
    pv.ImageData(dimensions=(6, 6, 6)).cast_to_structured_grid().save(tmp_path / "g.vts")
    scene = tmp_path / "s.yaml"
    scene.write_text("render: {size: [40, 30]}\nobjects:\n  - source: {file: g.vts}\n")
    image = pipeline.load(scene).render().astype(int)
    assert (image[0, 0] == 255).all()  # the background
    face = image[15, 20]  # the face seen head-on, lit by the headlight at normal incidence
    assert face[2] > face[0] + 20 and face[2] > 200, face  # blue, not white: #add8e6 is (173, 216, 230)


def test_a_blackbody_of_1e46_kelvin_is_a_located_error():
    """Was a traceback (colour-science overflowed); the other value reproducers
    (``algae`` without cmocean, ``-o`` of a 300-byte name) are kept in test_cli_environment."""
    with pytest.raises(pipeline.PipelineError) as error:
        pipeline.load({"lights": [{"type": "directional", "direction": [0, 0, -1], "color": {"temperature": 1e46}}],
                       "objects": [{"source": {"primitive": "sphere"}}]})
    assert [str(p) for p in error.value.problems] == [
        "<dict> lights[0].color: temperature must be between 1000 and 40000 K, got 1e+46"]


def test_a_frame_the_fitted_objects_do_not_cover_is_an_error(tmp_path):
    """Found by the fuzzer: one point of a grid moved to x = 72 stretched the fitted view until
    the rest was thinner than a pixel at 48x36, and the frame came out background only."""
    thin = pv.Plane(i_resolution=1, j_resolution=1).triangulate()
    thin.points[0] = [1e4, 0, 0]  # a sliver 1e4 long and about 1e-4 tall on screen
    thin.save(tmp_path / "thin.vtp")
    scene = tmp_path / "s.yaml"
    scene.write_text("render: {size: [48, 36]}\nobjects:\n  - source: {file: thin.vtp}\n")
    with pytest.raises(pipeline.PipelineError) as error:
        pipeline.load(scene).render()
    assert [str(p) for p in error.value.problems] == [
        f"{scene}:2 objects: nothing covers a pixel of the 48x36 frame: the fitted camera frames the objects' bounds, "
        "and at that size they are too thin to be seen; render larger, or give camera.position"]
    scene.write_text("render: {size: [48, 36]}\ncamera: {position: [0, 0, 3], focal_point: [0, 0, 0]}\n"
                     "objects:\n  - source: {file: thin.vtp}\n")
    assert pipeline.load(scene).render().shape == (36, 48, 3)  # a camera given: the user's frame, drawn as asked


def test_under_a_texture_the_default_colour_is_white():
    """docs/README.md#textures: C_d = texel × color, color defaulting to white; the light blue default is for
    materials without a texture. (Mistake checked: without the validator the pixels differ.)"""
    def render(material):
        return pipeline.load({"render": {"size": [32, 24]}, "objects": [{"source": {"primitive": "plane"},
                              "material": {"model": "lambert", "texture": {"checker": {"squares": [2, 2]}}, **material}}]}).render()

    assert np.array_equal(render({}), render({"color": "white"}))
    assert not np.array_equal(render({}), render({"color": "#add8e6"}))
