"""What phong and blinn_phong share: parameters, the specular term around a lobe, the reference.

``R = lambert + Σ E_i · k_s · C_s · max(c_i, 0)^p``, counted only where ``n·l_i > 0`` (no
highlight from a light behind the surface); ``c_i`` is the model's lobe cosine (``r·v`` for
Phong, ``n·h`` for Blinn-Phong). ``specular_color`` (``C_s``) makes the difference between
metal and plastic: white highlights for plastic, highlights in the object colour for
metal; ``metal: true`` is the shorthand for ``specular_color`` = ``color``.
"""
from __future__ import annotations

from dataclasses import replace
from typing import Callable, ClassVar

import numpy as np
from pydantic import Field, model_validator

from pipeline.lighting.base import LightingModel, ModelShader
from pipeline.lighting.lambert import (
    LambertParams,
    diffuse_shader,
    reference_ambient,
    reference_diffuse,
)
from pipeline.lighting.shading_point import LightSample, ShadingPoint
from pipeline.values.colors import WHITE
from pipeline.values.fields import MAX_MAGNITUDE, ColorField
from pipeline.values.rows import dot

Lobe = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]


#: GLSL of ``float sp_specular(s, L)``, the highlight's weight ``max(c, 0)^p`` around
#: ``float sp_lobe(n, l, v)``, 0 where ``n·l <= 0``; the light's term is ``E · k_s · C_s``
#: (:func:`specular_color_glsl`) times it. Reads the composer's ``sp_pow``.
SPECULAR_GLSL = """\
float sp_specular(sp_ShadingPoint s, sp_LightSample L) {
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


def reference_specular(params, color_space: str, s: ShadingPoint, L: LightSample, lobe: Lobe) -> np.ndarray:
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

    def shader(self, params: SpecularParams, color_space, ambient_on: bool) -> ModelShader:
        diffuse = diffuse_shader(params, ambient_on)
        if params.specular == 0:
            return diffuse
        return replace(
            diffuse, glsl=diffuse.glsl + self.LOBE_GLSL + SPECULAR_GLSL,
            uniforms=diffuse.uniforms | specular_uniforms(params, color_space), reads=diffuse.reads | {"sp_pow"},
            terms=diffuse.terms + ((specular_color_glsl(params.metal), "sp_specular"),),
        )

    def reference_base(self, params, color_space, ambient, s):
        return reference_ambient(params, ambient, s)

    def reference_light(self, params, color_space, s, L):
        diffuse = reference_diffuse(params, s, L)
        if params.specular == 0:
            return diffuse
        return diffuse + reference_specular(params, color_space, s, L, type(self).lobe)
