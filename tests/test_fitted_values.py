"""What a file leaves out, checked by value rather than by golden image: the fitted camera
(against vtkRenderer.ResetCamera on the same bounds, and by hand) and the default colormap
range (the array's own min/max, before flat shading averages it), with the pixels it gives."""
import math

import numpy as np
import pytest
import pyvista as pv
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow

import pipeline

SPHERE = {"primitive": "sphere", "radius": 1, "resolution": 48}


def scene(size=(200, 160), camera=None, objects=None):
    objects = objects or [{"source": SPHERE, "transform": {"translate": [0.5, -0.25, 2]}}]
    return pipeline.load({"render": {"size": list(size)}, "camera": camera or {}, "objects": objects})


def vtk_reset(bounds, aspect_size, view_angle=30.0):
    ren = vtkRenderer()
    ren.GetActiveCamera().SetViewAngle(view_angle)
    ren.SetViewport(0, 0, 1, 1)
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(*aspect_size)
    win.AddRenderer(ren)
    ren.ResetCamera(*bounds)
    cam = ren.GetActiveCamera()
    return np.array(cam.GetPosition()), np.array(cam.GetFocalPoint()), cam.GetParallelScale()


@pytest.mark.parametrize("size", [(200, 160), (120, 240)], ids=["landscape", "portrait"])
def test_the_fitted_camera_is_vtks_reset_camera(size):
    """Focal point at the centre of the bounds, on +z at radius / sin(half angle) (narrowed for
    portrait), as vtkRenderer.ResetCamera places it. Measured: equal to 1e-12."""
    s = scene(size)
    bounds = s.bounds()
    cam = s.camera()
    position, focal, _ = vtk_reset(bounds, size)
    centre = bounds.reshape(3, 2).mean(axis=1)
    np.testing.assert_allclose(cam.focal_point, centre, atol=1e-12)
    np.testing.assert_allclose(cam.focal_point, focal, atol=1e-12)
    np.testing.assert_allclose(cam.position, position, rtol=1e-12, atol=1e-12)
    radius = 0.5 * np.linalg.norm(bounds[1::2] - bounds[::2])
    half = math.radians(15) if size[0] >= size[1] else math.atan(math.tan(math.radians(15)) * size[0] / size[1])
    assert cam.position[2] - centre[2] == pytest.approx(radius / math.sin(half), rel=1e-12)
    np.testing.assert_allclose(cam.position[:2], centre[:2], atol=1e-12)


@pytest.mark.parametrize("size", [(200, 160), (120, 240)], ids=["landscape", "portrait"])
def test_the_fitted_parallel_scale_fits_the_bounding_sphere(size):
    """parallel_scale = the bounding sphere's radius, divided by the aspect ratio when portrait
    (so the sphere fits across); zoom and view_angle divide as vtkCamera.Zoom does."""
    s = scene(size, {"projection": "parallel", "zoom": 2.0})
    bounds = s.bounds()
    radius = 0.5 * np.linalg.norm(bounds[1::2] - bounds[::2])
    expected = radius / min(size[0] / size[1], 1.0) / 2.0
    assert s.camera().parallel_scale == pytest.approx(expected, rel=1e-12)
    assert s.camera().view_angle == pytest.approx(15.0)


def test_an_iso_view_looks_along_the_diagonal():
    s = scene(camera={"view": "iso"})
    cam = s.camera()
    towards = (cam.position - cam.focal_point) / np.linalg.norm(cam.position - cam.focal_point)
    np.testing.assert_allclose(towards, np.ones(3) / math.sqrt(3), atol=1e-12)


@pytest.mark.parametrize("interpolation", ["phong", "flat"])
def test_the_default_colormap_range_is_the_arrays_min_and_max(interpolation):
    """No range: (min, max) of the array on the mesh, before flat's per-face averaging narrows
    it (a sphere's elevation from y = −1 to 1: 0.00028 and 0.99972 at its extreme vertices). The topmost
    and bottommost drawn pixels are then the colormap's last and first entries (unlit, display)."""
    obj = {"source": SPHERE, "filters": [{"elevation": {"low": [0, -1, 0], "high": [0, 1, 0]}}],
           "interpolation": interpolation,
           "material": {"model": "unlit", "color": {"array": "elevation", "cmap": "viridis", "n_colors": 8}}}
    s = pipeline.load({"render": {"size": [160, 160], "color_space": "display", "background": "black"},
                       "objects": [obj]})
    values = np.asarray(pipeline.load({"objects": [dict(obj, interpolation="phong")]}).objects[0].mesh.point_data["elevation"])
    assert s.objects[0].scalar_range == pytest.approx((values.min(), values.max()), abs=0)
    assert s.objects[0].scalar_range == pytest.approx((0.0, 1.0), abs=1e-3)  # the sphere's extreme y: ±0.99944
    img = s.render().astype(int)
    rows = np.nonzero(img.max(axis=(1, 2)) > 0)[0]
    table = np.asarray(pv.LookupTable("viridis", n_values=8).values[:, :3], dtype=int)  # VTK's 8-bit entries
    top, bottom = img[rows[0] + 1], img[rows[-1] - 1]
    top_drawn, bottom_drawn = top[top.max(axis=1) > 0], bottom[bottom.max(axis=1) > 0]
    assert np.abs(top_drawn - table[-1]).max() <= 1 and np.abs(bottom_drawn - table[0]).max() <= 1
