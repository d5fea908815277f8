"""Numerical stability at the extremes: grazing light, huge and zero exponents, a light on the
surface, tiny and huge scenes. The output is never NaN-driven garbage and still matches the
float64 reference."""
import numpy as np
import pytest

import pipeline
from pipeline.reference import delta_e, render_reference
from tests.conftest import REFERENCE_MEAN, REFERENCE_P99, interior


def scene(material, lights, scale=1.0, size=(120, 90)):
    return pipeline.load({
        "render": {"size": list(size), "background": "black"},
        "camera": {"position": [0, 0, 4.5 * scale], "focal_point": [0, 0, 0]},
        "ambient": {"intensity": 0.1},
        "lights": lights,
        "objects": [{"source": {"primitive": "sphere", "radius": scale, "resolution": 160}, "material": material}],
    })


def assert_matches_reference(s, mean=REFERENCE_MEAN, p99=REFERENCE_P99):
    gpu = s.render()
    ref = render_reference(s)
    hit = ref.object_index >= 0
    assert np.isfinite(ref.shaded[hit]).all()
    de = delta_e(gpu, ref.pixels)[interior(hit)]
    assert de.mean() <= mean and np.percentile(de, 99) <= p99, (de.mean(), np.percentile(de, 99))
    return gpu


BLINN = {"model": "blinn_phong", "color": "tan", "ambient": 1.0, "specular": 0.8}


def test_grazing_light_at_the_terminator():
    """Light perpendicular to the view: half the visible sphere is at n·l ≈ 0."""
    assert_matches_reference(scene(BLINN, [{"type": "directional", "direction": [-1, 0, 0]}]))


@pytest.mark.parametrize("shininess", [0, 0.01, 1e4, 1e6])
def test_extreme_specular_exponents(shininess):
    material = dict(BLINN, shininess=shininess)
    gpu = assert_matches_reference(scene(material, [{"type": "directional", "direction": [-0.3, -0.3, -1]}]))
    if shininess == 0:
        # 0^0 = 1: the full specular colour wherever n·l > 0; never NaN (GLSL pow(0, 0) is undefined)
        assert gpu[45, 60].min() == 255


@pytest.mark.parametrize("height", [0.0, 1e-6])
@pytest.mark.parametrize("falloff", ["none", "inverse", "inverse_square"])
def test_point_light_on_the_surface(falloff, height):
    """A point light on the sphere (r → 0 at one point) or just above it (1/r² ≈ 1e12).

    On a convex surface a light lying on it is below every tangent plane (n·l <= 0): only the
    ambient term remains, with no NaN at r = 0. Just above, it lights a cap far below a pixel.
    """
    s = scene(BLINN, [{"type": "point", "position": [0.0, 0.0, 1.0 + height], "falloff": falloff, "intensity": 0.5}])
    gpu = s.render()
    ref = render_reference(s)
    hit = ref.object_index >= 0
    assert np.isfinite(ref.shaded[hit]).all()
    de = delta_e(gpu, ref.pixels)[interior(hit)]
    assert np.percentile(de, 99) <= REFERENCE_P99
    centre = gpu[45, 60].tolist()
    assert np.abs(np.array(centre) - ref.pixels[45, 60]).max() <= 1 and max(centre) < 100


@pytest.mark.parametrize("scale", [1e-4, 1e4])
def test_tiny_and_huge_scenes_look_like_the_unit_scene(scale):
    lights = [{"type": "directional", "direction": [-1, -1, -1]},
              {"type": "point", "position": [2 * scale, 2 * scale, 3 * scale], "intensity": 0.5}]
    unit = scene(BLINN, [dict(lights[0]), dict(lights[1], position=[2, 2, 3])]).render()
    scaled = scene(BLINN, lights, scale=scale)
    img = assert_matches_reference(scaled)
    assert np.abs(img.astype(int) - unit).max() <= 2


def test_largest_accepted_values_stay_finite():
    """At the schema's limits (intensity 1e12, coefficients 1e6) nothing overflows float32 into NaN."""
    material = {"model": "phong", "color": "white", "ambient": 1e6, "diffuse": 1e6, "specular": 1e6, "shininess": 1e6}
    s = scene(material, [{"type": "point", "position": [0, 0, 1.0], "falloff": "inverse_square", "intensity": 1e12},
                         {"type": "directional", "direction": [1, 0, 0], "intensity": -1e12}])
    ref = render_reference(s)
    assert np.isfinite(ref.shaded[ref.object_index >= 0]).all()
    gpu = s.render()
    hit = interior(ref.object_index >= 0)
    assert np.abs(gpu.astype(int) - ref.pixels)[hit].max() <= 1


@pytest.mark.parametrize("camera, height", [([0.3, 0.2, 4.5], 0.0), ([0.0, 0.0, 5.0], 0.0),  # view coordinates exact: r = 0
                                            ([0.3, 0.2, 4.5], 1e-7)])  # nearer than float32 resolves
@pytest.mark.parametrize("falloff", ["none", "inverse_square"])
def test_a_point_light_on_a_vertex_under_gouraud_shading(falloff, camera, height):
    """Per-vertex shading evaluates the light at the vertex it sits on (r = 0, or float32's
    rounding of it): that vertex is as the mesh reference says, and no NaN spreads over its
    triangles."""
    from pipeline.reference.mesh import render_interpolated

    s = pipeline.load({
        "render": {"size": [120, 90], "background": "black"}, "camera": {"position": camera, "focal_point": [0, 0, 0]},
        "ambient": {"intensity": 0.1}, "lights": [{"type": "point", "position": [0, 0, 1 + height], "falloff": falloff, "intensity": 0.5}],
        "objects": [{"source": {"primitive": "sphere", "radius": 1, "resolution": 24}, "interpolation": "gouraud",
                     "material": BLINN}]})
    assert np.min(np.linalg.norm(s.objects[0].mesh.points - [0, 0, 1], axis=1)) < 1e-6  # the light is on a vertex
    gpu = s.render().astype(int)
    ref, raster = render_interpolated(s)
    diff = np.abs(gpu - ref.astype(int)).max(axis=2)[raster.face >= 0]
    assert diff.max() <= 1


@pytest.mark.parametrize("exponent", [2, 0])
def test_a_spot_wider_than_a_hemisphere_lights_behind_its_axis_only_at_exponent_0(exponent):
    """cone_angle 120: inside the cone ``E·max(cos, 0)^exponent``, so points more than 90° off the
    axis (here the plane's half behind the spot) are dark, except at exponent 0 (``0⁰ = 1``: the
    whole cone evenly), on the GPU and in the reference alike; the half in front is lit."""
    s = pipeline.load({
        "render": {"size": [120, 90], "background": "black"}, "camera": {"position": [0, -0.5, 4], "focal_point": [0, 0, 0]},
        "lights": [{"type": "spot", "position": [0, 0, 0.3], "direction": [1, 0, -0.2], "cone_angle": 120,
                    "exponent": exponent}],
        "objects": [{"source": {"primitive": "plane", "size": 3, "resolution": 8}, "material": {"model": "lambert", "ambient": 0}}]})
    gpu = s.render().astype(int)
    ref = render_reference(s).pixels.astype(int)
    assert np.abs(gpu - ref).max() <= 1
    assert gpu[:, 70:].max() > 100  # in front: lit
    assert (gpu[:, :50].max() == 0) == (exponent > 0)  # behind (x < 0): dark, unless exponent 0
