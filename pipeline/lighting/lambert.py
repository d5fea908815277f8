"""lambert: ambient plus Lambert's cosine law (Lambert 1760).

``R = A + Σ E_i · k_d · C_d · max(n·l_i, 0)`` with ``A = k_a · C_d · ambient``.

Parameters
----------
color : colour, default ``#add8e6`` (PyVista's light blue)
    ``C_d``, the diffuse colour (sRGB-encoded in the file).
ambient : float >= 0, default 0.1
    ``k_a``, how much of the scene's ambient light the surface reflects.
diffuse : float >= 0, default 1.0
    ``k_d``.
fluorescence : {absorption, emission, quantum_yield}, optional
    Re-radiation to longer wavelengths, added to the diffuse term
    (:mod:`pipeline.values.fluorescence`); phong, blinn_phong and anisotropic inherit it.
"""
from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field

from pipeline.lighting.base import LightingModel, ModelShader
from pipeline.lighting.shading_point import LightSample, ShadingPoint
from pipeline.detail.schema import SurfaceDetail
from pipeline.values.colormap import DiffuseColor
from pipeline.values.colors import SURFACE
from pipeline.values.fields import MAX_MAGNITUDE
from pipeline.values.fluorescence import Fluorescent
from pipeline.values.rows import dot

#: GLSL of the ambient term; ``sp_ambient`` is the scene's ambient colour × intensity.
AMBIENT_GLSL = "vec3 sp_base(sp_ShadingPoint s) { return sp_ka * s.Cd * sp_ambient; }\n"
#: GLSL of the diffuse weight of one light, max(n·l, 0): no light from behind the surface.
DIFFUSE_GLSL = "float sp_diffuse(sp_ShadingPoint s, sp_LightSample L) { return max(dot(s.n, L.l), 0.0); }\n"
#: ``k_d · C_d``, the colour that the lights' summed diffuse weights scale (``ModelShader.terms``).
DIFFUSE_COLOR_GLSL = "sp_kd * s.Cd"
#: What one light adds, ``E · k_d · C_d · max(n·l, 0)``, as the composer's light terms.
LAMBERT_TERMS = ((DIFFUSE_COLOR_GLSL, "sp_diffuse"),)


class LambertParams(Fluorescent, SurfaceDetail):  # fluorescence: every model with a diffuse term (docs/README.md#fluorescence)
    model: Literal["lambert"]
    color: DiffuseColor = SURFACE
    ambient: float = Field(0.1, ge=0, le=MAX_MAGNITUDE, allow_inf_nan=False, description="k_a")
    diffuse: float = Field(1.0, ge=0, le=MAX_MAGNITUDE, allow_inf_nan=False, description="k_d")


def has_ambient(params, ambient_on: bool) -> bool:
    return ambient_on and params.ambient > 0


def diffuse_shader(params, ambient_on: bool) -> ModelShader:
    """Lambert's unit: the ambient term (when the scene and ``k_a`` make it non-zero) and the
    diffuse weight, which phong, blinn_phong and anisotropic extend."""
    if not has_ambient(params, ambient_on):
        return ModelShader(DIFFUSE_GLSL, {"sp_kd": params.diffuse}, terms=LAMBERT_TERMS)
    return ModelShader(AMBIENT_GLSL + DIFFUSE_GLSL, {"sp_ka": params.ambient, "sp_kd": params.diffuse},
                       reads=frozenset({"sp_ambient"}), base=True, terms=LAMBERT_TERMS)


def reference_ambient(params, ambient: np.ndarray, s: ShadingPoint) -> np.ndarray:
    return params.ambient * s.Cd * ambient


def reference_diffuse(params, s: ShadingPoint, L: LightSample) -> np.ndarray:
    return L.E * params.diffuse * s.Cd * np.maximum(dot(s.n, L.l), 0.0)


class Lambert(LightingModel):
    name = "lambert"
    Params = LambertParams

    def shader(self, params: LambertParams, color_space, ambient_on: bool) -> ModelShader:
        return diffuse_shader(params, ambient_on)

    def reference_base(self, params, color_space, ambient, s):
        return reference_ambient(params, ambient, s)

    def reference_light(self, params, color_space, s, L):
        return reference_diffuse(params, s, L)
