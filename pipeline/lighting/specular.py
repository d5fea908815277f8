"""What phong and blinn_phong share: parameters, the specular term around a lobe, the reference.

``R = lambert + Σ E_i · k_s · C_s · max(c_i, 0)^p``, counted only where ``n·l_i > 0`` (no
highlight from a light behind the surface); ``c_i`` is the model's lobe cosine (``r·v`` for
Phong, ``n·h`` for Blinn-Phong). ``specular_color`` (``C_s``) makes the difference the seeds
call metal vs plastic: white highlights for plastic, highlights in the object colour for
metal; ``metal: true`` is the shorthand for ``specular_color`` = ``color``.
"""
from __future__ import annotations

from typing import Callable, ClassVar

import numpy as np
from pydantic import Field, model_validator

from pipeline.values.fields import MAX_MAGNITUDE, ColorField
from pipeline.lighting.base import LightingModel
from pipeline.lighting.lambert import (
    DIFFUSE_GLSL,
    LAMBERT_TERMS,
    LambertParams,
    ambient_glsl,
    diffuse_uniforms,
    has_ambient,
    reference_ambient,
    reference_diffuse,
)
from pipeline.lighting.surface import LightSample, Surface, dot
from pipeline.lighting.unlit import WHITE
from pipeline.shaders.snippets import SAFE_POW_GLSL

Lobe = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]


def specular_glsl() -> str:
    """GLSL of ``float sp_specular(s, L)``, the highlight's weight ``max(c, 0)^p`` around
    ``float sp_lobe(n, l, v)``, 0 where ``n·l <= 0``; the light's term is ``E · k_s · C_s``
    (:func:`specular_color_glsl`) times it."""
    return SAFE_POW_GLSL + """\
float sp_specular(sp_Surface s, sp_LightSample L) {
  return dot(s.n, L.l) > 0.0 ? sp_pow(sp_lobe(s.n, L.l, s.v), sp_shininess) : 0.0;
}
"""


def specular_color_glsl(metal: bool) -> str:
    """``k_s · C_s`` (a metal's C_s is the surface colour)."""
    return "sp_ks * " + ("s.Cd" if metal else "sp_Cs")


def specular_uniforms(params, color_space: str) -> dict:
    values = {"sp_ks": params.specular, "sp_shininess": params.shininess}
    if not getattr(params, "metal", False):
        values["sp_Cs"] = tuple(float(c) for c in params.specular_rgb.values(color_space))
    return values


def reference_specular(params, color_space: str, s: Surface, L: LightSample, lobe: Lobe) -> np.ndarray:
    """``E · k_s · C_s · max(lobe, 0)^p`` where ``n·l > 0``, else 0."""
    specular_color = s.Cd if getattr(params, "metal", False) else params.specular_rgb.values(color_space)
    cosine = np.power(np.maximum(lobe(s.n, L.l, s.v), 0.0), params.shininess)
    return (dot(s.n, L.l) > 0) * L.E * params.specular * specular_color * cosine


class HighlightParams(LambertParams):
    """Lambert's parameters plus a highlight's strength and colour (phong, blinn_phong, anisotropic)."""

    specular: float = Field(0.5, ge=0, le=MAX_MAGNITUDE, allow_inf_nan=False, description="k_s (0 compiles no specular code)")
    specular_color: ColorField | None = Field(None, description="C_s; default white (plastic)")
    metal: bool = Field(False, description="shorthand: specular_color = color (a metal highlight)")

    @model_validator(mode="after")
    def _metal_or_color(self):
        if self.metal and self.specular_color is not None:
            raise ValueError("give either metal: true or specular_color, not both")
        return self

    @property
    def specular_rgb(self):
        if self.metal:
            return self.color
        return self.specular_color or WHITE


class SpecularParams(HighlightParams):
    shininess: float = Field(32.0, ge=0, le=MAX_MAGNITUDE, allow_inf_nan=False, description="p, the specular exponent")


class SpecularModel(LightingModel):
    """Lambert plus a specular lobe; subclasses give the lobe cosine in GLSL and NumPy."""

    #: GLSL defining ``float sp_lobe(vec3 n, vec3 l, vec3 v)``.
    LOBE_GLSL: ClassVar[str]
    #: The same lobe cosine in float64, ``(N, 1)``.
    lobe: ClassVar[Lobe]

    def reads_ambient(self, params: SpecularParams, ambient_on: bool) -> bool:
        return has_ambient(params, ambient_on)

    def light_terms(self, params: SpecularParams) -> tuple[tuple[str, str], ...]:
        if params.specular == 0:
            return LAMBERT_TERMS
        return LAMBERT_TERMS + ((specular_color_glsl(params.metal), "sp_specular"),)

    def glsl(self, params: SpecularParams, ambient_on: bool) -> str:
        code = ambient_glsl(params, ambient_on) + DIFFUSE_GLSL
        if params.specular == 0:
            return code
        return code + self.LOBE_GLSL + specular_glsl()

    def uniforms(self, params: SpecularParams, color_space: str) -> dict:
        values = diffuse_uniforms(params)
        if params.specular > 0:
            values |= specular_uniforms(params, color_space)
        return values

    def reference_base(self, params, color_space, ambient, s):
        return reference_ambient(params, ambient, s)

    def reference_light(self, params, color_space, s, L):
        diffuse = reference_diffuse(params, s, L)
        if params.specular == 0:
            return diffuse
        return diffuse + reference_specular(params, color_space, s, L, type(self).lobe)
