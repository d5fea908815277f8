"""Figures people make: named views with azimuth, elevation and zoom; transparent backgrounds."""
import numpy as np
import pytest
import pyvista as pv

import pipeline
from pipeline import PipelineError
from pipeline.png import read_png
from tests.conftest import run_cli

CUBE = [{"source": {"primitive": "cube", "size": 1}, "transform": {"scale": [2, 1, 0.5]}}]


@pytest.mark.parametrize("view, method, negative", [
    ("iso", "view_isometric", False), ("xy", "view_xy", False), ("-xy", "view_xy", True), ("xz", "view_xz", False),
    ("-xz", "view_xz", True), ("yz", "view_yz", False), ("-yz", "view_yz", True), ("zy", "view_zy", False),
])
def test_named_views_look_as_pyvistas(view, method, negative):
    camera = pipeline.load({"camera": {"view": view}, "objects": CUBE}).camera()
    pl = pv.Plotter(off_screen=True)
    pl.add_mesh(pv.Cube(x_length=2, y_length=1, z_length=0.5))
    getattr(pl, method)(**({"negative": True} if negative else {}))
    theirs = np.subtract(pl.camera.position, pl.camera.focal_point)
    ours = camera.position - camera.focal_point
    np.testing.assert_allclose(ours / np.linalg.norm(ours), theirs / np.linalg.norm(theirs), atol=1e-12)
    np.testing.assert_allclose(np.cross(camera.view_up, ours), np.cross(pl.camera.up, ours), atol=1e-9)  # same up, in the view plane
    pl.close()


def test_azimuth_elevation_zoom_are_vtks():
    base = pipeline.load({"objects": CUBE}).camera()
    turned = pipeline.load({"camera": {"azimuth": 30, "elevation": 20, "zoom": 1.6}, "objects": CUBE}).camera()
    pl = pv.Plotter(off_screen=True)
    cam = pl.camera
    cam.position, cam.focal_point, cam.up = base.position, base.focal_point, base.view_up
    cam.Azimuth(30)
    cam.Elevation(20)
    cam.OrthogonalizeViewUp()
    cam.Zoom(1.6)
    np.testing.assert_allclose(turned.position, cam.position, atol=1e-9)
    np.testing.assert_allclose(turned.view_up, cam.up, atol=1e-9)
    assert turned.view_angle == pytest.approx(cam.view_angle)
    assert np.linalg.norm(turned.position - turned.focal_point) == pytest.approx(np.linalg.norm(base.position - base.focal_point))
    pl.close()


def test_view_and_position_together_is_an_input_error():
    with pytest.raises(PipelineError, match="camera: give either view or position/view_up, not both"):
        pipeline.load({"camera": {"view": "xy", "position": [0, 0, 5]}, "objects": CUBE})


def test_transparent_background_writes_rgba(tmp_path):
    scene = tmp_path / "scene.yaml"
    scene.write_text("render: {size: [80, 60], background: transparent}\nobjects:\n  - source: {primitive: sphere}\n"
                     "    material: {model: lambert, color: tan}\n")
    assert run_cli("render", scene, "-o", tmp_path / "out.png").returncode == 0
    image = read_png(tmp_path / "out.png")
    assert image.shape == (60, 80, 4)
    assert (image[0, 0] == 0).all() and image[30, 40, 3] == 255  # a clear corner, an opaque sphere
    opaque = pipeline.load({"render": {"size": [80, 60], "background": "black"},
                            "objects": [{"source": {"primitive": "sphere"}, "material": {"model": "lambert", "color": "tan"}}]}).render()
    assert np.array_equal(image[..., :3], opaque) and set(np.unique(image[..., 3])) <= {0, 255}
