"""Float64 shading of a shading point with an object's model: its base plus the light term of
each light handed to it (:func:`pipeline.lighting.evaluate.evaluate`), exactly the composed shader's sum, in the scene's colour space or, in
a spectral scene, band group by band group summed into linear sRGB; fluorescence is added at
1 nm by :mod:`pipeline.reference.fluoresce`.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from pipeline.lighting import get_model
from pipeline.lighting.evaluate import evaluate
from pipeline.lighting.shading_point import ShadingPoint
from pipeline.reference.fluoresce import fluorescence
from pipeline.scene.camera import Camera
from pipeline.scene.scene import Scene, SceneObject
from pipeline.shaders.compose import handed_lights


def shade(scene: Scene, obj: SceneObject, s: ShadingPoint, cam: Camera) -> np.ndarray:
    """Float64 shaded values of ``obj`` at the surface points ``s``: the model's base plus its
    light term for each light handed to it, exactly the composed shader's sum. A spectral
    scene is shaded band group by band group (``s.Cd`` in linear RGB is then each group's
    uplift for a colormap, the texel's uplift times the material colour's bands for a texture,
    the material colour's bands otherwise) and summed into linear sRGB."""
    bands = scene.bands
    fluoresced = 0.0 if getattr(obj.config.material, "fluorescence", None) is None else fluorescence(scene, obj, s, cam)
    if bands is None:
        return _shade_in(scene, obj, s, cam, scene.color_space) + fluoresced
    total = np.zeros_like(s.n)
    textured = obj.inputs.texture is not None
    for group in bands.groups:
        cd = None if s.Cd is None else _group_color(obj, s.Cd, group, textured)
        values = _shade_in(scene, obj, replace(s, Cd=cd), cam, group)
        total += values @ group.to_srgb.T
    return total + fluoresced


def _group_color(obj: SceneObject, rgb: np.ndarray, group, textured: bool) -> np.ndarray:
    """``C_d`` in ``group``'s bands: the uplift of mapped colours ``rgb``, the material colour's
    bands, or (``textured``: ``rgb`` is the texel) the texel's uplift times them."""
    if obj.color_map is not None:
        return group.uplift(rgb)
    params = obj.config.material
    bands = get_model(params.model).diffuse_color(params).values(group)
    return group.uplift(rgb) * bands if textured else np.broadcast_to(bands, rgb.shape).copy()


def _shade_in(scene: Scene, obj: SceneObject, s: ShadingPoint, cam: Camera, cs) -> np.ndarray:
    """:func:`shade` in one colour space or spectral band group ``cs``."""
    params = obj.config.material
    model = get_model(params.model)
    camera_to_world = np.linalg.inv(cam.view_matrix())
    samples = (light.sample(s.p, cs, camera_to_world) for light in handed_lights(model, obj.lights))
    return evaluate(model, params, s, samples, cs, scene.ambient_rgb(cs))
