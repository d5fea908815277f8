"""Random scenes (fixed seed): any mix of models, lights, frames, linking, transforms, projections
and colour spaces renders as the float64 reference does.

Excluded from the comparison, besides a 2-pixel silhouette band: pixels next to a jump of the
reference's shaded value (cube edges, spot cone edges), where a step falls either side of a
pixel centre depending on the triangle it lands on.
"""
import random

import numpy as np
import pytest
from scipy import ndimage

import pipeline
from pipeline.reference import delta_e, render_reference
from tests.conftest import REFERENCE_MEAN, REFERENCE_P99

MODELS = ["lambert", "phong", "blinn_phong", "unlit"]
PRIMITIVES = ["sphere", "cube", "plane"]


def random_scene(rng: random.Random) -> dict:
    lights = []
    for i in range(rng.randint(0, 4)):
        kind = rng.choice(["directional", "point", "spot"])
        light = {"type": kind, "name": f"L{i}", "intensity": rng.choice([1, 0.5, -0.3, 2]),
                 "color": rng.choice(["white", "orange", [0.2, 0.5, 1.0], {"temperature": rng.choice([2500, 6500, 9000])}]),
                 "frame": rng.choice(["world", "camera"])}
        if kind != "point":
            light["direction"] = [rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1.5, -0.2)]
        if kind != "directional":
            light["position"] = [rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(1, 3)]
            light["falloff"] = rng.choice(["none", "inverse", "inverse_square"])
        if kind == "spot":
            light["cone_angle"], light["exponent"] = rng.uniform(10, 80), rng.uniform(0, 10)
        lights.append(light)
    model = rng.choice(MODELS)
    material = {"model": model, "color": rng.choice(["tan", "steelblue", [0.9, 0.1, 0.1]])}
    if model != "unlit":
        material.update(ambient=rng.choice([0, 0.3, 1.0]), diffuse=rng.choice([0.5, 1.0]))
    if model in ("phong", "blinn_phong"):
        material.update(specular=rng.choice([0, 0.5]), shininess=rng.choice([1, 16, 128]), metal=rng.random() < 0.3)
    primitive = rng.choice(PRIMITIVES)
    source = {"primitive": primitive, **({"radius": 1, "resolution": 128} if primitive == "sphere" else {"size": 1.5})}
    obj = {"source": source, "material": material, "two_sided": rng.random() < 0.5,
           "transform": {"rotate": [rng.uniform(-60, 60) for _ in range(3)], "scale": [rng.uniform(0.6, 1.4) for _ in range(3)]}}
    if lights and rng.random() < 0.3:
        obj["lights"] = [light["name"] for light in lights[: rng.randint(0, len(lights))]]
    return {
        "render": {"size": [96, 72], "background": "black", "color_space": rng.choice(["linear", "display"])},
        "camera": {"position": [rng.uniform(-1, 1), rng.uniform(-1, 1), 4.5], "focal_point": [0, 0, 0],
                   "projection": rng.choice(["perspective", "parallel"]), "parallel_scale": 1.6},
        "ambient": {"intensity": rng.choice([0, 0.2]), "color": "white"},
        "lights": lights,
        "objects": [obj],
    }


@pytest.mark.parametrize("seed", range(24))
def test_random_scene_matches_reference(seed):
    scene = pipeline.load(random_scene(random.Random(seed)))
    gpu = scene.render()
    ref = render_reference(scene)
    hit = ref.object_index >= 0
    assert np.isfinite(ref.shaded[hit]).all()
    shaded = np.nan_to_num(ref.shaded)
    jump = (np.abs(np.diff(shaded, axis=0, prepend=shaded[:1])).sum(2)
            + np.abs(np.diff(shaded, axis=1, prepend=shaded[:, :1])).sum(2))
    mask = ndimage.binary_erosion(hit, iterations=2) & ~ndimage.binary_dilation(jump > 0.05, iterations=1)
    if mask.sum() < 50:
        pytest.skip("the object barely shows in this random view")
    de = delta_e(gpu, ref.pixels)[mask]
    assert de.mean() <= REFERENCE_MEAN and np.percentile(de, 99) <= REFERENCE_P99, (de.mean(), np.percentile(de, 99))
