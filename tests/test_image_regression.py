"""Image regression: every example in configs/ and a set of API scenes against pytest-pyvista's
image cache (tests/image_cache/, PNG), in addition to the reference comparisons elsewhere.

Images are small (240 px wide) and multisampling is off, so a run is deterministic on one
machine. PNG hashes are not portable across machines, so pixels are compared with pytest-pyvista's
error (``pyvista.compare_images``: vtkImageDifference's thresholded error, which ignores
differences of one 8-bit level). Measured here at 240 px: identical renders 0.0; ±1 level of
noise on every pixel 0.0; a 3 % change of light intensity 3.5–86; a 3 % change of k_d with a
25 % change of shininess 18–94; the image shifted by one pixel 73–360. Bound ERROR = 2.0
(fails every one of those changes), warning at 0.5.

Regenerate after an intended change of what the images show:
``python3 -m pytest tests/test_image_regression.py --reset_image_cache`` (and look at them).
"""
from pathlib import Path

import numpy as np
import pytest
import pyvista as pv

import pipeline
from tests.conftest import CONFIGS

WIDTH = 240
ERROR, WARNING = 2.0, 0.5


@pytest.fixture
def cache(verify_image_cache):
    verify_image_cache.error_value = ERROR
    verify_image_cache.warning_value = WARNING
    return verify_image_cache


def small(size) -> tuple[int, int]:
    w, h = size
    return WIDTH, round(WIDTH * h / w)


@pytest.mark.parametrize("config", CONFIGS, ids=lambda p: p.stem)
def test_example(config: Path, cache):
    cache.test_name = f"test_config_{config.stem}"  # the cached image: config_<name>.png
    scene = pipeline.load(config)
    pl = scene.plotter(size=small(scene.config.render.size))
    assert pl.ren_win.GetMultiSamples() == 0
    pl.show()


def api_plotter(size=(WIDTH, 160), lighting=None) -> pv.Plotter:
    pl = pv.Plotter(off_screen=True, window_size=size, lighting=lighting)
    pl.ren_win.SetMultiSamples(0)
    pl.set_background("#202428")
    return pl


def test_api_three_interpolations(cache):
    """pipeline.add_mesh: one Blinn-Phong torus flat, Gouraud and Phong, under the light kit."""
    pl = api_plotter(lighting="light kit")
    torus = pv.ParametricTorus(ringradius=0.6, crosssectionradius=0.28, u_res=24, v_res=16, w_res=16)
    for x, interpolation in zip((-1.7, 0.0, 1.7), ("flat", "gouraud", "phong")):
        pipeline.add_mesh(pl, torus.rotate_x(60).translate((x, 0, 0)), {"model": "blinn_phong", "color": "tan",
                          "specular": 0.6, "shininess": 40}, interpolation=interpolation)
    pl.camera_position = [(0, 0, 7), (0, 0, 0), (0, 1, 0)]
    pl.show()


def test_api_models_side_by_side(cache):
    """Gooch, Gooch metal and Ward actors in one plotter, lit by one moved scene light."""
    pl = api_plotter()
    light = pv.Light(position=(1, 1, 1), light_type="scene light")
    pl.add_light(light)
    sphere = pv.Sphere(radius=0.7, theta_resolution=64, phi_resolution=64)
    cylinder = pv.Cylinder(radius=0.5, height=1.4, direction=(0, 1, 0), resolution=96, capping=False)
    pipeline.add_mesh(pl, sphere.translate((-1.7, 0, 0)), {"model": "gooch", "color": "tan"})
    pipeline.add_mesh(pl, cylinder, {"model": "gooch_metal", "color": "lightsteelblue", "axis": [0, 1, 0]})
    pipeline.add_mesh(pl, sphere.translate((1.7, 0, 0)), {"model": "anisotropic", "color": "steelblue",
                      "specular": 0.6, "roughness": [0.08, 0.4], "tangent": [0, 1, 0]})
    pl.camera_position = [(0, 0.3, 7), (0, 0, 0), (0, 1, 0)]
    light.position = (-1, 2, 2)  # moved after the materials were applied: still counts
    pl.show()


def test_api_scene_plotter_annotated(cache):
    """Scene.plotter() of an example, with a user's mesh, text and a scalar bar added."""
    scene = pipeline.load(CONFIGS[0].parent / "lambert_sphere.yaml")
    pl = scene.plotter(size=small(scene.config.render.size))
    cone = pv.Cone(center=(1.6, 0, 0), radius=0.4, height=0.9, resolution=48)
    cone["x"] = cone.points[:, 0]
    pl.add_mesh(cone, scalars="x", smooth_shading=True, scalar_bar_args={"title": "x", "vertical": True})
    pl.add_text("user text", position="upper_left", font_size=8, color="black")
    pl.show()


def test_api_with_camera_distortion(cache):
    """shadepipe's replacements beside PyVista's camera distortion (both keyed by feature)."""
    pl = api_plotter(lighting="light kit")
    plane = pv.Plane(i_size=3, j_size=2, i_resolution=30, j_resolution=20)
    pipeline.add_mesh(pl, plane, {"model": "phong", "color": "lightsteelblue", "specular": 0.5}, show_edges=False)
    pipeline.add_mesh(pl, pv.Sphere(radius=0.5, center=(0, 0, 0.5)), {"model": "gooch", "color": "indianred"})
    pl.camera_position = [(0, -3, 3), (0, 0, 0), (0, 0, 1)]
    pl.enable_camera_distortion((0.35, 0.1, 0.0, 0.0))
    pl.show()


def test_cached_images_stay_small():
    cache = Path(__file__).parent / "image_cache"
    sizes = [p.stat().st_size for p in cache.glob("*.png")]
    assert len(sizes) >= len(CONFIGS) + 4
    assert sum(sizes) < 2_000_000 and max(sizes) < 300_000, (sum(sizes), max(sizes))
    assert np.all(np.array(sizes) > 0)


def test_readme_opens_with_the_gallery_after_the_set_up_commands():
    root = Path(__file__).resolve().parents[1]
    lines = (root / "README.md").read_text().splitlines()
    fence = [i for i, line in enumerate(lines) if line.startswith("```")]
    assert lines[fence[0] + 1].startswith("python3 -m pip install . && shadepipe render")
    after = [line for line in lines[fence[1] + 1:] if line.strip()]
    assert after[0].startswith("![") and "(benchmarks/gallery.png)" in after[0]
    sheet = root / "benchmarks" / "gallery.png"
    assert 10_000 < sheet.stat().st_size < 300_000
