"""Random scenes (fixed seed): any mix of the eight models, lights (spot, negative, camera-frame),
linking, transforms, projections and colour spaces renders as the float64 reference does; an
open cylinder seen into shows back faces, two-sided or not, in every interpolation.

Excluded from the comparison, besides a 2-pixel silhouette band: pixels next to a jump of the
reference's shaded value (cube edges, spot cone edges), where a step falls either side of a
pixel centre depending on the triangle it lands on.
"""
import random

import numpy as np
import pytest
from scipy import ndimage

import pipeline
from pipeline.lighting import MODELS as REGISTERED
from pipeline.reference import delta_e, render_reference
from pipeline.reference.mesh import render_interpolated
from tests.conftest import REFERENCE_MEAN, REFERENCE_P99

MODELS = ["lambert", "phong", "blinn_phong", "unlit", "gooch", "gooch_metal", "anisotropic", "measured"]
PRIMITIVES = ["sphere", "cube", "plane", "open_cylinder"]
NO_EDGES = {"silhouette": False, "crease": False}  # outlines are not the model's (gooch draws them by default)
#: An open tube along z, towards the camera: its inside (back faces) is in view.
TUBE = {"primitive": "cylinder", "radius": 0.8, "height": 1.6, "direction": [0, 0, 1], "capping": False, "resolution": 128}


def test_every_registered_model_is_drawn_here():
    assert set(MODELS) == set(REGISTERED)


def random_material(rng: random.Random, model: str) -> dict:
    material = {"model": model}
    if model != "measured":
        # (not [0.9, 0.1, 0.1]: unlit writes it as 229.5 and 25.5 levels, ties either rounding may break)
        material["color"] = rng.choice(["tan", "steelblue", [0.88, 0.12, 0.13]])
    if model in ("lambert", "phong", "blinn_phong", "anisotropic"):
        material.update(ambient=rng.choice([0, 0.3, 1.0]), diffuse=rng.choice([0.5, 1.0]))
    if model in ("phong", "blinn_phong", "anisotropic"):
        material.update(specular=rng.choice([0, 0.5]), metal=rng.random() < 0.3)
    if model in ("phong", "blinn_phong"):
        material.update(shininess=rng.choice([1, 16, 128]))
    if model == "anisotropic":
        material.update(roughness=[rng.choice([0.1, 0.3]), rng.choice([0.1, 0.4])],
                        tangent=rng.choice([[1, 0, 0], [0, 1, 0.3]]))
    if model == "gooch":
        material.update(specular=rng.choice([0, 0.5]), shininess=24, tone_space=rng.choice(["display", "linear"]))
    if model == "gooch_metal":
        material.update(axis=rng.choice([[0, 1, 0], [1, 1, 0], [0, 0, 1]]), cool_warm=rng.random() < 0.5,
                        seed=rng.randint(0, 9), tone_space=rng.choice(["display", "linear"]))
    if model == "measured":  # an analytic material tabulated in the MERL format (no file needed)
        material["tabulate"] = rng.choice([{"model": "lambert", "color": "tan"},
                                           {"model": "blinn_phong", "color": "steelblue", "specular": 0.5, "shininess": 16}])
    return material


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
    material = random_material(rng, model)
    primitive = rng.choice(PRIMITIVES)
    if primitive == "open_cylinder":
        source = TUBE
    else:
        source = {"primitive": primitive, **({"radius": 1, "resolution": 128} if primitive == "sphere" else {"size": 1.5})}
    rotate = 35 if primitive == "open_cylinder" else 60  # the tube's inside stays in view
    obj = {"source": source, "material": material, "two_sided": rng.random() < 0.5, "edges": NO_EDGES,
           "transform": {"rotate": [rng.uniform(-rotate, rotate) for _ in range(3)],
                         "scale": [rng.uniform(0.6, 1.4) for _ in range(3)]}}
    if lights and rng.random() < 0.3:
        obj["lights"] = [light["name"] for light in lights[: rng.randint(0, len(lights))]]
    if model in ("gooch", "gooch_metal") and lights and not obj.get("lights", True):
        obj["lights"] = [lights[0]["name"]]  # a key-light model needs a light that reaches it
    if model in ("gooch", "gooch_metal") and not lights:  # no lights key (the paper's key light), or a spot
        lights = None if rng.random() < 0.5 else [{"type": "spot", "position": [1, 2, 3], "direction": [-1, -2, -3]}]
    return {
        "render": {"size": [96, 72], "background": "black", "color_space": rng.choice(["linear", "display"])},
        "camera": {"position": [rng.uniform(-1, 1), rng.uniform(-1, 1), 4.5], "focal_point": [0, 0, 0],
                   "projection": rng.choice(["perspective", "parallel"]), "parallel_scale": 1.6},
        "ambient": {"intensity": rng.choice([0, 0.2]), "color": "white"},
        "objects": [obj],
    } | ({} if lights is None else {"lights": lights})


@pytest.mark.parametrize("seed", range(48))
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


def tube_scene(model: str, two_sided: bool, interpolation: str) -> dict:
    material = random_material(random.Random(model), model)
    return {"render": {"size": [96, 96], "background": "black"},
            "camera": {"position": [0.9, 0.6, 4.5], "focal_point": [0, 0, 0]},
            "lights": [{"type": "directional", "direction": [-0.4, -0.6, -1]},
                       {"type": "point", "position": [0.2, 0.1, 0.3], "intensity": 0.6, "frame": "camera"}],
            "objects": [{"source": TUBE, "material": material, "two_sided": two_sided, "edges": NO_EDGES,
                         "interpolation": interpolation}]}


@pytest.mark.parametrize("two_sided", [True, False], ids=["two_sided", "one_sided"])
@pytest.mark.parametrize("interpolation", ["phong", "gouraud", "flat"])
@pytest.mark.parametrize("model", MODELS)
def test_back_faces_in_view_shade_as_the_reference(model, interpolation, two_sided):
    """Looking into an open tube: its inside is back faces (outward normal away from the eye),
    shaded with −n when two-sided. Phong against the exact ray-cast, Gouraud and flat against
    the per-vertex / per-face mesh reference (bounds as tests/test_models_gpu.py's)."""
    if interpolation not in REGISTERED[model].interpolations:
        pytest.skip(f"{model} allows {REGISTERED[model].interpolations}")
    scene = pipeline.load(tube_scene(model, two_sided, interpolation))
    gpu = scene.render()
    if interpolation == "phong":
        ref = render_reference(scene)
        hit = ref.object_index >= 0
        p = ref.points[hit]
        eye = np.array([0.9, 0.6, 4.5])
        back = np.einsum("ij,ij->i", p[:, :2], (eye - p)[:, :2]) < 0  # radial (outward) normal faces away
        assert back.sum() > 500, back.sum()
        mask = ndimage.binary_erosion(hit, iterations=2)
        de = delta_e(gpu, ref.pixels)[mask]
        assert de.mean() <= REFERENCE_MEAN and np.percentile(de, 99) <= REFERENCE_P99, (de.mean(), np.percentile(de, 99))
    else:
        ref, raster = render_interpolated(scene)
        diff = np.abs(gpu.astype(int) - ref.astype(int)).max(axis=2)
        assert (diff > 1).sum() <= (6 if interpolation == "flat" else 2), (diff > 1).sum()
        assert np.percentile(diff[raster.face >= 0], 99) <= 1
