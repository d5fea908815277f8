"""The conventions of docs/README.md and docs/models.md, one pixel at a time, against values computed here by hand.

A 4x4 plane facing the camera (normal +z), seen head-on; the centre pixel of a 65x65 image
lies exactly on the origin. Colour 0.6 (sRGB) everywhere. Nothing here uses shadepipe's own
colour or lighting code: the expected values come from the IEC 61966-2-1 formulas and the
models' equations written out below.
"""
import copy
import math

import numpy as np
import pytest

import pipeline


def decode(c):
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def encode(c):
    c = min(max(c, 0.0), 1.0)
    return round(255 * (12.92 * c if c <= 0.0031308 else 1.055 * c ** (1 / 2.4) - 0.055))


CD = decode(0.6)
BASE = {
    "render": {"size": [65, 65], "background": "black"},
    "camera": {"position": [0, 0, 5], "focal_point": [0, 0, 0], "view_angle": 30},
    "objects": [{"source": {"primitive": "plane", "size": 4, "resolution": 1},
                 "material": {"model": "lambert", "color": [0.6, 0.6, 0.6], "ambient": 0}}],
}


def centre(lights, material=None, **scene):
    spec = copy.deepcopy(BASE)
    spec["lights"] = lights
    if material:
        spec["objects"][0]["material"] = material
    spec.update(scene)
    return pipeline.load(spec).render()[32, 32].astype(int)


def check(pixel, expected):
    assert np.abs(pixel - expected).max() <= 1, (pixel.tolist(), expected)


S = math.sqrt(0.5)


@pytest.mark.parametrize("direction, cosine", [([0, 0, -1], 1.0), ([0, 0, 1], 0.0), ([1, 0, -1], S), ([0, -1, -math.sqrt(3)], math.sqrt(3) / 2)])
def test_direction_is_the_way_light_travels(direction, cosine):
    check(centre([{"type": "directional", "direction": direction}]), encode(CD * cosine))


@pytest.mark.parametrize("falloff, attenuation", [("none", 1.0), ("inverse", 1 / 2), ("inverse_square", 1 / 4)])
def test_point_falloff(falloff, attenuation):
    check(centre([{"type": "point", "position": [0, 0, 2], "falloff": falloff}]), encode(CD * attenuation))


@pytest.mark.parametrize("angle, cone, exponent", [(0, 30, 1), (20, 30, 2), (20, 30, 7.5), (20, 15, 1), (29.5, 30, 1)])
def test_spot_cone_and_exponent(angle, cone, exponent):
    a = math.radians(angle)  # the axis tilted by `angle` away from the point (0, 0, 0)
    light = {"type": "spot", "position": [0, 0, 2], "direction": [math.sin(a), 0, -math.cos(a)], "cone_angle": cone, "exponent": exponent}
    spot = math.cos(a) ** exponent if angle <= cone else 0.0
    check(centre([light]), encode(CD * spot))


def test_negative_light_subtracts_and_only_the_sum_is_clamped():
    down = {"type": "directional", "direction": [0, 0, -1]}
    check(centre([dict(down, intensity=2), dict(down, intensity=-1.5)]), encode(CD * 0.5))
    check(centre([dict(down, intensity=-1.5), dict(down, intensity=2)]), encode(CD * 0.5))
    check(centre([dict(down, intensity=3), dict(down, intensity=-2.9)]), encode(CD * 0.1))  # 3·C_d > 1 before the subtraction


def test_phong_and_blinn_phong_lobes():
    l = np.array([-1, 0, 1]) * S  # towards the light, 45° from the normal
    n, v = np.array([0, 0, 1.0]), np.array([0, 0, 1.0])
    r = 2 * (l @ n) * n - l
    h = (l + v) / np.linalg.norm(l + v)
    lights = [{"type": "directional", "direction": [1, 0, -1]}]
    for model, lobe in (("phong", r @ v), ("blinn_phong", n @ h)):
        material = {"model": model, "color": [0.6, 0.6, 0.6], "ambient": 0, "specular": 0.25, "shininess": 10}
        check(centre(lights, material), encode(CD * S + 0.25 * lobe ** 10))
    metal = {"model": "blinn_phong", "color": [0.6, 0.2, 0.2], "ambient": 0, "diffuse": 0, "specular": 1, "shininess": 10, "metal": True}
    got = centre(lights, metal)
    check(got, [encode(decode(c) * (n @ h) ** 10) for c in (0.6, 0.2, 0.2)])


def test_no_highlight_from_behind_the_surface():
    material = {"model": "phong", "color": [0.6, 0.6, 0.6], "ambient": 0, "specular": 1, "shininess": 1}
    check(centre([{"type": "directional", "direction": [0, 0.2, 1]}], material), 0)


def test_ambient_term():
    material = {"model": "lambert", "color": [0.6, 0.6, 0.6], "ambient": 0.5}
    check(centre([], material, ambient={"color": [0.5, 0.5, 0.5], "intensity": 2}), encode(0.5 * CD * decode(0.5) * 2))


def test_display_colour_space_shades_encoded_values():
    spec_cs = {"size": [65, 65], "background": "black", "color_space": "display"}
    check(centre([{"type": "directional", "direction": [1, 0, -1]}], render=spec_cs), round(255 * 0.6 * S))


def test_parallel_scale_is_half_the_viewport_height():
    spec = {"render": {"size": [100, 100], "background": "black"},
            "camera": {"position": [0, 0, 5], "focal_point": [0, 0, 0], "projection": "parallel", "parallel_scale": 2.0},
            "objects": [{"source": {"primitive": "sphere", "radius": 1, "resolution": 128}, "material": {"model": "unlit"}}]}
    img = pipeline.load(spec).render()
    assert abs(np.any(img > 0, axis=2)[50].sum() - 50) <= 1  # radius 1 of half-height 2 = a quarter of 100 px, twice


@pytest.mark.parametrize("rotate", [[90, 90, 0], [0, 90, 90]])
def test_rotation_order_is_x_then_y_then_z(rotate):
    """A box long in x: x then y (or y then z) turns it long in z; the reverse order would
    leave it long in y."""
    spec = {"objects": [{"source": {"primitive": "cube"}, "transform": {"scale": [2, 1, 1], "rotate": rotate}}]}
    b = np.asarray(pipeline.load(spec).objects[0].mesh.bounds).reshape(3, 2)
    assert np.allclose(np.ptp(b, axis=1), [1, 1, 2], atol=1e-6)


@pytest.mark.parametrize("light_color, material_color", [([1.0, 0.5, 0.2], [0.6, 0.6, 0.6]), ([0.3, 0.9, 0.6], [0.9, 0.4, 0.7])])
def test_coloured_light_on_a_coloured_surface_multiplies_in_linear(light_color, material_color):
    """Both colours are decoded before they multiply (E · k_d · C_d · n·l, n·l = 1 head-on);
    a light colour left encoded gives up to 45 levels more (measured with that mistake made)."""
    material = {"model": "lambert", "color": material_color, "ambient": 0}
    got = centre([{"type": "directional", "direction": [0, 0, -1], "color": light_color}], material)
    expected = [encode(decode(l) * decode(m)) for l, m in zip(light_color, material_color)]
    assert np.abs(got.astype(int) - expected).max() <= 1, (got, expected)
    blinn = {"model": "blinn_phong", "color": material_color, "ambient": 0, "specular": 0.5, "shininess": 8,
             "specular_color": [0.8, 0.8, 0.8]}
    got = centre([{"type": "directional", "direction": [0, 0, -1], "color": light_color, "intensity": 0.5}], blinn)
    # n·h = 1 at the centre: E · (k_d C_d + k_s C_s), E = 0.5 · decode(light colour)
    expected = [encode(0.5 * decode(l) * (decode(m) + 0.5 * decode(0.8))) for l, m in zip(light_color, material_color)]
    assert np.abs(got.astype(int) - expected).max() <= 1, (got, expected)
