"""Every model under every kind of light: GPU image vs the float64 ray-cast of the exact sphere.

Tolerances: tests.conftest.REFERENCE_MEAN and REFERENCE_P99 (from measurement) over interior pixels.
Excluded, and only these: a 2-pixel band at the silhouette (tessellated vs exact outline),
for spot lights pixels within 1.5 degrees of the cone's hard edge (a step that falls either
side of a pixel centre depending on the triangle it lands on), and for the cube the pixels
next to its edges (the same kind of step, between faces).
"""
import numpy as np
import pytest

import pipeline
from pipeline.reference import delta_e, render_reference
from tests.conftest import REFERENCE_MEAN, REFERENCE_P99, interior

KEY = {"name": "key", "type": "directional", "direction": [-1, -1, -1]}
LIGHTS = {
    "directional": [KEY],
    "point_none": [{"type": "point", "position": [1.5, 1.5, 2.5], "falloff": "none", "color": "lightyellow"}],
    "point_inverse": [{"type": "point", "position": [1.5, 1.5, 2.5], "falloff": "inverse", "intensity": 3}],
    "point_inverse_square": [{"type": "point", "position": [1.5, 1.5, 2.5], "falloff": "inverse_square", "intensity": 9}],
    "spot": [{"type": "spot", "position": [0.5, 1.0, 3.0], "direction": [-0.2, -0.35, -1], "cone_angle": 20, "exponent": 4, "intensity": 1.5}],
    "negative": [KEY, {"type": "directional", "direction": [1, 0, -0.5], "intensity": -0.4, "color": "skyblue"}],
    "camera_frame": [{"type": "point", "position": [1, 1, 0], "frame": "camera", "falloff": "inverse", "intensity": 4}],
    "two_summed": [KEY, {"type": "directional", "direction": [1, 0.3, -0.6], "color": {"temperature": 3200}, "intensity": 0.6}],
    "linked_subset": [KEY, {"name": "rim", "type": "directional", "direction": [0.8, 0, 1]},
                      {"name": "fill", "type": "point", "position": [-2, 0, 2], "intensity": 0.5}],
}
MATERIALS = {
    "lambert": {"model": "lambert", "color": "tan", "ambient": 1.0},
    "phong": {"model": "phong", "color": "steelblue", "ambient": 1.0, "specular": 0.6, "shininess": 24},
    "blinn_phong": {"model": "blinn_phong", "color": "indianred", "ambient": 1.0, "specular": 0.5, "shininess": 64},
    "metal": {"model": "blinn_phong", "color": "goldenrod", "ambient": 1.0, "specular": 0.8, "shininess": 40, "metal": True},
    "unlit": {"model": "unlit", "color": "seagreen"},
}


def compare(scene_dict, exclude=None):
    scene = pipeline.load(scene_dict)
    gpu = scene.render()
    ref = render_reference(scene)
    assert not np.isnan(ref.shaded[ref.object_index >= 0]).any()
    mask = interior(ref.object_index >= 0)
    if exclude is not None:
        mask &= ~exclude(ref)
    de = delta_e(gpu, ref.pixels)[mask]
    return de, mask


def spot_edge(light, half_width=1.5):
    axis = np.asarray(light["direction"], float) / np.linalg.norm(light["direction"])

    def excluded(ref):
        to_point = ref.points - np.asarray(light["position"])
        cos = (to_point @ axis) / np.linalg.norm(to_point, axis=2)
        angle = np.degrees(np.arccos(np.clip(np.nan_to_num(cos), -1, 1)))
        return np.abs(angle - light["cone_angle"]) < half_width

    return excluded


@pytest.mark.parametrize("lights", LIGHTS, ids=str)
@pytest.mark.parametrize("material", MATERIALS, ids=str)
def test_gpu_matches_reference(sphere_scene, material, lights):
    spec = sphere_scene(MATERIALS[material], LIGHTS[lights], ambient={"intensity": 0.15, "color": "lavender"})
    if lights == "linked_subset":
        spec["objects"][0]["lights"] = ["rim", "key"]
    exclude = spot_edge(LIGHTS["spot"][0]) if lights == "spot" else None
    de, mask = compare(spec, exclude)
    assert mask.sum() > 5000
    assert de.mean() <= REFERENCE_MEAN, f"mean dE {de.mean():.3f}"
    assert np.percentile(de, 99) <= REFERENCE_P99, f"p99 dE {np.percentile(de, 99):.3f}"


def test_linking_excludes_unlinked_lights(sphere_scene):
    lights = LIGHTS["linked_subset"]
    linked = pipeline.load(dict(sphere_scene(MATERIALS["lambert"], lights), objects=[
        dict(sphere_scene(MATERIALS["lambert"], lights)["objects"][0], lights=["key"])])).render()
    only_key = pipeline.load(sphere_scene(MATERIALS["lambert"], [KEY])).render()
    everything = pipeline.load(sphere_scene(MATERIALS["lambert"], lights)).render()
    np.testing.assert_array_equal(linked, only_key)
    assert np.abs(everything.astype(int) - only_key).max() > 50


def test_two_sided_shades_back_faces_with_flipped_normal():
    """A plane seen from behind: one-sided it shows only its ambient term, two-sided it is lit."""
    def render(two_sided):
        return pipeline.load({
            "render": {"size": [48, 48], "background": "black"},
            "camera": {"position": [0, 0, -3], "focal_point": [0, 0, 0], "projection": "parallel", "parallel_scale": 0.3},
            "lights": [{"type": "directional", "direction": [0, 0, 1]}],
            "ambient": {"intensity": 0.5},
            "objects": [{"source": {"primitive": "plane", "size": 2}, "two_sided": two_sided,
                         "material": {"model": "lambert", "color": [0.8, 0.8, 0.8], "ambient": 0.2}}],
        }).render()[24, 24]

    c = ((0.8 + 0.055) / 1.055) ** 2.4
    enc = lambda x: round(255 * (1.055 * x ** (1 / 2.4) - 0.055))  # noqa: E731
    assert np.abs(render(False).astype(int) - enc(0.2 * c * 0.5)).max() <= 1
    assert np.abs(render(True).astype(int) - enc(0.2 * c * 0.5 + c)).max() <= 1


def test_sixteen_lights_on_one_object(sphere_scene):
    ring = [{"type": "point", "position": [2 * np.cos(a), 2 * np.sin(a), 2.0], "intensity": 0.12,
             "color": ["red", "lime", "blue", "yellow"][i % 4]} for i, a in enumerate(np.linspace(0, 2 * np.pi, 16, endpoint=False))]
    de, mask = compare(sphere_scene(MATERIALS["blinn_phong"], ring))
    assert de.mean() <= REFERENCE_MEAN and np.percentile(de, 99) <= REFERENCE_P99


def test_display_colour_space_matches_reference(sphere_scene):
    spec = sphere_scene(MATERIALS["phong"], LIGHTS["two_summed"])
    spec["render"]["color_space"] = "display"
    de, _ = compare(spec)
    assert de.mean() <= REFERENCE_MEAN and np.percentile(de, 99) <= REFERENCE_P99


@pytest.mark.parametrize("source, transform", [
    ({"primitive": "cube", "size": 1.2}, {"rotate": [30, 40, 10]}),
    ({"primitive": "plane", "size": 2, "resolution": 4}, {"rotate": [-50, 0, 20], "scale": [1, 1.5, 1]}),
    ({"primitive": "sphere", "radius": 1, "resolution": 160}, {"scale": [1.3, 0.8, 1.0], "rotate": [0, 0, 35]}),
])
def test_transformed_primitives_match_reference(source, transform):
    """Object transforms with normals by the inverse transpose (non-uniform scale included)."""
    spec = {
        "render": {"size": [160, 120], "background": "black"},
        "camera": {"position": [0.5, 0.8, 4.5], "focal_point": [0, 0, 0]},
        "ambient": {"intensity": 0.1},
        "lights": LIGHTS["two_summed"] + LIGHTS["point_inverse"],
        "objects": [{"source": source, "transform": transform, "material": MATERIALS["phong"], "two_sided": True}],
    }
    de, mask = compare(spec, exclude=_edges_of_faces if source["primitive"] == "cube" else None)
    assert mask.sum() > 2000
    assert de.mean() <= REFERENCE_MEAN and np.percentile(de, 99) <= REFERENCE_P99, (de.mean(), np.percentile(de, 99))


def _edges_of_faces(ref):
    """The cube's edges, like the silhouette: pixels next to a change of face (a normal discontinuity)."""
    from scipy import ndimage

    shaded = np.nan_to_num(ref.shaded)
    jump = np.abs(np.diff(shaded, axis=0, prepend=shaded[:1])).sum(axis=2) + np.abs(np.diff(shaded, axis=1, prepend=shaded[:, :1])).sum(axis=2)
    return ndimage.binary_dilation(jump > 0.05, iterations=1)


def test_exact_torus_and_cone():
    """The quartic torus (companion-matrix roots polished by Newton, kept where the point is on
    the torus) and the cone. Measured: torus (Phong, 200 segments) mean 0.033, p99 0.71; cone
    flat-shaded at 400 segments under diffuse light (its smooth normals meet at the apex, a
    tessellation error ``compare`` is there to show) mean 0.44, p99 0.94, from faceting: bounds
    0.8 and 2.0 (a 20 % error in the side normal's axial part fails them)."""
    lights = [{"type": "directional", "direction": [-1, -1, -1]}, {"type": "point", "position": [2, 1, 2], "intensity": 0.5}]

    def case(source, transform, interpolation, material):
        return {"render": {"size": [200, 160], "background": "black"}, "camera": {"position": [0, 0.5, 5], "focal_point": [0, 0, 0]},
                "lights": lights, "objects": [{"source": source, "transform": transform, "interpolation": interpolation,
                                               "material": material, "two_sided": True}]}

    blinn = {"model": "blinn_phong", "color": "tan", "specular": 0.5, "shininess": 30}
    de, mask = compare(case({"primitive": "torus", "ring_radius": 1, "cross_section_radius": 0.35, "resolution": 200},
                            {"rotate": [-55, 0, 15]}, "phong", blinn))
    assert mask.sum() > 8000
    assert de.mean() <= REFERENCE_MEAN and np.percentile(de, 99) <= REFERENCE_P99, (de.mean(), np.percentile(de, 99))
    de, mask = compare(case({"primitive": "cone", "radius": 0.8, "height": 1.6, "resolution": 400, "direction": [0, 1, 0]},
                            {"rotate": [20, 30, 0]}, "flat", {"model": "lambert", "color": "tan", "ambient": 0}), exclude=_edges_of_faces)
    assert mask.sum() > 3000
    assert de.mean() <= 0.8 and np.percentile(de, 99) <= 2.0, (de.mean(), np.percentile(de, 99))
