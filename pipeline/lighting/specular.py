"""What phong and blinn_phong share: parameters, the specular term around a lobe, the reference.

``R = lambert + Σ E_i · k_s · C_s · max(c_i, 0)^p``, counted only where ``n·l_i > 0`` (no
highlight from a light behind the surface); ``c_i`` is the model's lobe cosine (``r·v`` for
Phong, ``n·h`` for Blinn-Phong). ``specular_color`` (``C_s``) makes the difference the seeds
call metal vs plastic: white highlights for plastic, highlights in the object colour for
metal; ``metal: true`` is the shorthand for ``specular_color`` = ``color``.
"""
from __future__ import annotations

from typing import ClassVar

import numpy as np
from pydantic import Field, model_validator

from pipeline.colors import Color
from pipeline.config.types import MAX_MAGNITUDE, ColorField
from pipeline.lighting.base import LightingModel, dot
from pipeline.lighting.lambert import (
    DIFFUSE_GLSL,
    LambertParams,
    ambient_glsl,
    diffuse_uniforms,
    reference_ambient,
    reference_diffuse,
)
from pipeline.lighting.unlit import WHITE
from pipeline.shaders.snippets import SAFE_POW_GLSL

SPECULAR_GLSL = SAFE_POW_GLSL + """\
vec3 sp_specular(vec3 n, vec3 l, vec3 v, vec3 E) {
  if (dot(n, l) <= 0.0) return vec3(0.0);
  return E * sp_ks * sp_Cs * sp_pow(sp_lobe(n, l, v), sp_shininess);
}
vec3 sp_light(vec3 n, vec3 l, vec3 v, vec3 E) { return sp_diffuse(n, l, E) + sp_specular(n, l, v, E); }
"""
DIFFUSE_ONLY_GLSL = "vec3 sp_light(vec3 n, vec3 l, vec3 v, vec3 E) { return sp_diffuse(n, l, E); }\n"


class SpecularParams(LambertParams):
    specular: float = Field(0.5, ge=0, le=MAX_MAGNITUDE, allow_inf_nan=False, description="k_s (0 compiles no specular code)")
    specular_color: ColorField | None = Field(None, description="C_s; default white (plastic)")
    shininess: float = Field(32.0, ge=0, le=MAX_MAGNITUDE, allow_inf_nan=False, description="p, the specular exponent")
    metal: bool = Field(False, description="shorthand: specular_color = color (a metal highlight)")

    @model_validator(mode="after")
    def _metal_or_color(self):
        if self.metal and self.specular_color is not None:
            raise ValueError("give either metal: true or specular_color, not both")
        return self

    @property
    def specular_rgb(self) -> Color:
        if self.metal:
            return self.color
        return self.specular_color or WHITE


class SpecularModel(LightingModel):
    """Lambert plus a specular lobe; subclasses give the lobe cosine in GLSL and NumPy."""

    #: GLSL defining ``float sp_lobe(vec3 n, vec3 l, vec3 v)``.
    LOBE_GLSL: ClassVar[str]

    def lobe(self, n: np.ndarray, l: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Float64 lobe cosine, ``(N, 1)``."""
        raise NotImplementedError

    def glsl(self, params: SpecularParams, ambient_on: bool) -> str:
        code = ambient_glsl(params, ambient_on) + DIFFUSE_GLSL
        if params.specular > 0:
            return code + self.LOBE_GLSL + SPECULAR_GLSL
        return code + DIFFUSE_ONLY_GLSL

    def uniforms(self, params: SpecularParams, color_space: str) -> dict:
        values = diffuse_uniforms(params, color_space)
        if params.specular > 0:
            values |= {
                "sp_ks": params.specular,
                "sp_Cs": tuple(params.specular_rgb.values(color_space)),
                "sp_shininess": params.shininess,
            }
        return values

    def reference_base(self, params, color_space, ambient, n, v):
        return reference_ambient(params, color_space, ambient, n)

    def reference_light(self, params, color_space, n, l, v, E):
        diffuse = reference_diffuse(params, color_space, n, l, E)
        if params.specular == 0:
            return diffuse
        cosine = np.power(np.maximum(self.lobe(n, l, v), 0.0), params.shininess)
        spec = E * params.specular * params.specular_rgb.values(color_space) * cosine
        return diffuse + (dot(n, l) > 0) * spec
