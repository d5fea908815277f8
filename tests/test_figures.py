"""Figures people make: named views with azimuth, elevation and zoom; transparent backgrounds."""
import numpy as np
import pytest
import pyvista as pv

import pipeline
from pipeline import PipelineError
from pipeline.files.png import read_png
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


def test_infinite_viewer_uses_one_view_direction_and_compare_shows_its_error(tmp_path):
    """Phong highlights move with v: an infinite viewer matches its own reference exactly as the
    local one does, differs from the local truth, and the two agree for parallel projection."""
    from pipeline.reference import delta_e, render_reference
    from tests.conftest import REFERENCE_MEAN, REFERENCE_P99, interior

    def spec(viewer, projection="perspective"):
        return {"render": {"size": [160, 120], "background": "black"},
                "camera": {"position": [0, 0, 3.2], "focal_point": [0, 0, 0], "viewer": viewer, "projection": projection},
                "lights": [{"type": "directional", "direction": [-0.4, -0.3, -1]}],
                "objects": [{"source": {"primitive": "sphere", "radius": 1, "resolution": 160},
                             "material": {"model": "phong", "color": "steelblue", "specular": 0.8, "shininess": 40}}]}

    infinite = pipeline.load(spec("infinite"))
    gpu = infinite.render()
    own = render_reference(infinite)
    mask = interior(own.object_index >= 0)
    de = delta_e(gpu, own.pixels)[mask]
    assert de.mean() <= REFERENCE_MEAN and np.percentile(de, 99) <= REFERENCE_P99
    truth = render_reference(infinite, viewer="local")
    assert delta_e(gpu, truth.pixels)[mask].mean() > 0.3  # measured 0.58 (p99 12.5): the highlight moves
    parallel = [pipeline.load(spec(v, "parallel")).render() for v in ("local", "infinite")]
    assert np.array_equal(*parallel)
    (tmp_path / "scene.yaml").write_text(__import__("yaml").safe_dump(spec("infinite")))
    assert run_cli("compare", tmp_path / "scene.yaml", "-o", tmp_path).returncode == 0
    report = __import__("json").loads((tmp_path / "report.json").read_text())
    assert report["variants"][0]["objects"][0]["mean"] > 0.3
