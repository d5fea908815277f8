"""Flat, Gouraud and Phong as three real interpolations (Gouraud 1971, Phong 1975)."""
import numpy as np
import pytest
from scipy import ndimage

import pipeline
from pipeline.reference import delta_e, render_reference
from pipeline.reference.mesh import render_interpolated
from tests.conftest import interior

LIGHTS = [{"type": "directional", "direction": [-1, -1, -1]}, {"type": "point", "position": [1.5, 1, 2.5], "intensity": 0.4}]
BLINN = {"model": "blinn_phong", "color": "tan", "ambient": 1.0, "specular": 0.7, "shininess": 40}


def coarse_sphere(interpolation, space="perspective", resolution=12, **extra):
    return pipeline.load({
        "render": {"size": [200, 150], "background": "black"},
        "camera": {"position": [0, 0, 4.5], "focal_point": [0, 0, 0]},
        "ambient": {"intensity": 0.1},
        "lights": LIGHTS,
        "objects": [{"source": {"primitive": "sphere", "radius": 1, "resolution": resolution},
                     "interpolation": interpolation, "interpolation_space": space, "material": BLINN, **extra}],
    })


def test_gouraud_and_phong_differ_and_errors_order_phong_gouraud_flat():
    images = {i: coarse_sphere(i).render() for i in ("flat", "gouraud", "phong")}
    exact = render_reference(coarse_sphere("phong"))
    # compare where both the 12-segment polygon and the exact sphere cover the pixel
    poly = interior(np.any(images["phong"] != 0, axis=2))
    mask = poly & interior(exact.object_index >= 0)
    assert delta_e(images["gouraud"], images["phong"])[mask].mean() > 1.0
    error = {i: delta_e(img, exact.pixels)[mask].mean() for i, img in images.items()}
    assert error["phong"] < error["gouraud"] < error["flat"], error


@pytest.mark.parametrize("interpolation", ["gouraud", "flat"])
@pytest.mark.parametrize("space", ["perspective", "screen"])
@pytest.mark.parametrize("two_sided", [False, True])
def test_vertex_and_face_shading_match_their_float64_reference(interpolation, space, two_sided):
    scene = coarse_sphere(interpolation, space, two_sided=two_sided)
    gpu = scene.render()
    ref, raster = render_interpolated(scene)
    mask = interior(raster.face >= 0, 1)
    de = delta_e(gpu, ref)[mask]
    assert de.mean() <= 0.1 and np.percentile(de, 99) <= 1.0, (de.mean(), np.percentile(de, 99))


def test_flat_is_constant_within_each_face():
    scene = coarse_sphere("flat")
    gpu = scene.render()
    _, raster = render_interpolated(scene)
    faces_checked = 0
    for face in np.unique(raster.face[raster.face >= 0]):
        inside = ndimage.binary_erosion(raster.face == face)
        if inside.sum() >= 20:
            assert len(np.unique(gpu[inside], axis=0)) == 1, f"face {face} is not one colour"
            faces_checked += 1
    assert faces_checked > 40


def test_screen_space_interpolation_shows_the_depth_distortion():
    """A big tilted quad (two triangles) under a point light, lit per vertex: screen-space and
    perspective-correct Gouraud differ, and each matches its own reference."""
    def quad(space):
        return pipeline.load({
            "render": {"size": [160, 120], "background": "black"},
            "camera": {"position": [0, -2.5, 0.7], "focal_point": [0, 0, 0], "view_up": [0, 0, 1], "view_angle": 50},
            "lights": [{"type": "point", "position": [-1.4, -1.4, 0.4], "falloff": "inverse_square", "intensity": 0.5}],
            "objects": [{"source": {"primitive": "plane", "size": 3, "resolution": 1}, "interpolation": "gouraud",
                         "interpolation_space": space, "material": {"model": "lambert", "ambient": 0}}],
        })

    perspective, screen = quad("perspective"), quad("screen")
    img_p, img_s = perspective.render(), screen.render()
    ref_p, raster = render_interpolated(perspective)
    ref_s, _ = render_interpolated(screen)
    mask = interior(raster.face >= 0, 1)
    assert delta_e(img_p, img_s)[mask].mean() > 2.0
    assert delta_e(img_p, ref_p)[mask].mean() <= 0.1
    assert delta_e(img_s, ref_s)[mask].mean() <= 0.1
