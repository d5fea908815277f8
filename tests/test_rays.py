"""The reference's camera rays, as VTK casts them, by hand: a parallel view is ``2 · parallel_scale``
tall and ``aspect`` times as wide, rays through pixel centres, and projecting a point on a
pixel's ray lands on that pixel."""
import numpy as np
import pytest

import pipeline
from pipeline.reference.rays import camera_rays, project_points


def camera(projection: str, size=(160, 90)):
    extra = {"projection": "parallel", "parallel_scale": 1.5} if projection == "parallel" else {"view_angle": 40}
    scene = pipeline.load({"render": {"size": list(size)}, "objects": [{"source": {"primitive": "sphere"}}],
                           "camera": {"position": [0, 0, 6], "focal_point": [0, 0, 0], "view_up": [0, 1, 0], **extra}})
    return scene.camera(size)


def test_a_parallel_views_rays_span_its_scale_and_aspect_through_pixel_centres():
    origins, dirs = camera_rays(camera("parallel"), 160, 90)
    corner = origins.reshape(90, 160, 3)
    half_w, half_h = 1.5 * 160 / 90, 1.5  # parallel_scale is half the height; the width follows the aspect
    np.testing.assert_allclose(corner[0, 0, :2], [-half_w * (1 - 1 / 160), half_h * (1 - 1 / 90)], atol=1e-12)
    np.testing.assert_allclose(corner[-1, -1, :2], [half_w * (1 - 1 / 160), -half_h * (1 - 1 / 90)], atol=1e-12)
    np.testing.assert_allclose(dirs, np.tile([0, 0, -1], (len(dirs), 1)), atol=1e-12)


@pytest.mark.parametrize("projection", ["parallel", "perspective"])
def test_a_point_on_a_pixels_ray_projects_back_onto_that_pixel(projection):
    cam = camera(projection)
    origins, dirs = camera_rays(cam, 160, 90)
    pixels = [(0, 0), (159, 89), (37, 61), (80, 45)]  # (column, row), row 0 at the top
    index = [row * 160 + col for col, row in pixels]
    points = origins[index] + 4.0 * dirs[index]
    np.testing.assert_allclose(project_points(cam, 160, 90, points), pixels, atol=1e-9)
