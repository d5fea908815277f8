"""lambert: ambient plus Lambert's cosine law (seeds, "Diffuse Component"; SPEC §4).

``R = A + Σ E_i · k_d · C_d · max(n·l_i, 0)`` with ``A = k_a · C_d · ambient``.

Parameters
----------
color : colour, default white
    ``C_d``, the diffuse colour (sRGB-encoded in the file).
ambient : float >= 0, default 0.1
    ``k_a``, how much of the scene's ambient light the surface reflects.
diffuse : float >= 0, default 1.0
    ``k_d``.
"""
from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field

from pipeline.config.types import MAX_MAGNITUDE, ColorField, StrictModel
from pipeline.lighting.base import LightingModel, dot
from pipeline.lighting.unlit import WHITE

#: GLSL of the ambient term; ``sp_ambient`` is the scene's ambient colour × intensity.
AMBIENT_GLSL = "vec3 sp_base(vec3 n, vec3 v) { return sp_ka * sp_Cd * sp_ambient; }\n"
NO_AMBIENT_GLSL = "vec3 sp_base(vec3 n, vec3 v) { return vec3(0.0); }\n"
#: GLSL of the diffuse term of one light (max(n·l, 0): no light from behind the surface).
DIFFUSE_GLSL = "vec3 sp_diffuse(vec3 n, vec3 l, vec3 E) { return E * sp_kd * sp_Cd * max(dot(n, l), 0.0); }\n"


class LambertParams(StrictModel):
    model: Literal["lambert"]
    color: ColorField = WHITE
    ambient: float = Field(0.1, ge=0, le=MAX_MAGNITUDE, allow_inf_nan=False, description="k_a")
    diffuse: float = Field(1.0, ge=0, le=MAX_MAGNITUDE, allow_inf_nan=False, description="k_d")


def ambient_glsl(params, ambient_on: bool) -> str:
    return AMBIENT_GLSL if ambient_on and params.ambient > 0 else NO_AMBIENT_GLSL


def diffuse_uniforms(params, color_space: str) -> dict:
    return {"sp_Cd": tuple(params.color.values(color_space)), "sp_ka": params.ambient, "sp_kd": params.diffuse}


def reference_ambient(params, color_space, ambient, n):
    return np.broadcast_to(params.ambient * params.color.values(color_space) * ambient, n.shape).copy()


def reference_diffuse(params, color_space, n, l, E):
    return E * params.diffuse * params.color.values(color_space) * np.maximum(dot(n, l), 0.0)


class Lambert(LightingModel):
    name = "lambert"
    Params = LambertParams

    def glsl(self, params: LambertParams, ambient_on: bool) -> str:
        return (
            ambient_glsl(params, ambient_on)
            + DIFFUSE_GLSL
            + "vec3 sp_light(vec3 n, vec3 l, vec3 v, vec3 E) { return sp_diffuse(n, l, E); }\n"
        )

    def uniforms(self, params: LambertParams, color_space: str) -> dict:
        return diffuse_uniforms(params, color_space)

    def reference_base(self, params, color_space, ambient, n, v):
        return reference_ambient(params, color_space, ambient, n)

    def reference_light(self, params, color_space, n, l, v, E):
        return reference_diffuse(params, color_space, n, l, E)
