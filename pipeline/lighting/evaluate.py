"""A model evaluated in float64: the one loop the references, the lobe and the MERL tabulation
share, as the composed shader sums it (:mod:`pipeline.shaders.compose`): ``R = base(s) +
Σ_i light(s, L_i)``, the model's light term skipped when it uses no lights; and the surface
record it reads, built once the same way for all of them.
"""
from __future__ import annotations

from collections.abc import Callable, Iterable

import numpy as np

from pipeline.lighting.base import LightingModel
from pipeline.lighting.frame import shading_frame
from pipeline.lighting.shading_point import LightSample, ShadingPoint
from pipeline.values.rows import unit


def surface_record(model: LightingModel, params, n: np.ndarray, p: np.ndarray, v: np.ndarray, cd: np.ndarray | None = None,
                   t: np.ndarray | None = None, stage: Callable[[ShadingPoint], ShadingPoint] | None = None) -> ShadingPoint:
    """The record ``model`` reads at points ``p`` ``(N, 3)`` with normals ``n`` and viewer
    directions ``v``: ``C_d`` ``cd`` (None where the model reads none), the direction field ``t``
    made unit and its length kept as ``tw`` where the model needs them, then ``stage`` (the
    surface stage, on the finished record), then the shading frame where the model needs one."""
    needs = model.needs(params)
    tw = np.linalg.norm(t, axis=1, keepdims=True) if t is not None and "tangent_weight" in needs else None
    s = ShadingPoint(n, p, v, Cd=cd, t=unit(t) if t is not None and "tangent" in needs else None, tw=tw)
    if stage is not None:
        s = stage(s)
    return shading_frame(s) if "frame" in needs else s


def evaluate(model: LightingModel, params, s: ShadingPoint, samples: Iterable[LightSample], color_space,
             ambient: np.ndarray) -> np.ndarray:
    """``R`` ``(N, 3)`` of ``model`` with ``params`` at the record ``s``: its base term (``ambient``:
    the ambient light's colour × intensity) plus its light term for each of ``samples``, in
    ``color_space`` (``linear``, ``display`` or a spectral band group)."""
    result = model.reference_base(params, color_space, ambient, s)  # zero where the model has no base
    if model.lights != "none":
        for sample in samples:
            result = result + model.reference_light(params, color_space, s, sample)
    return np.broadcast_to(result, s.n.shape).copy()
