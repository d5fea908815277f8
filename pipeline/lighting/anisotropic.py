"""anisotropic: Ward's elliptical Gaussian lobe along a tangent field (Ward 1992).

The tangent ``t`` (``tangent: [x, y, z]`` in the object's frame, ``u`` / ``v``: the direction
in which that texture coordinate grows, or ``curvature``: the direction of maximum principal
curvature) has its ``n`` part removed and is normalised; ``b = n × t`` (the shading frame the
composer builds, :mod:`pipeline.lighting.frame`), ``h = l + v``:

``R = A + Σ E_i · max(n·l_i, 0) · (k_d·C_d + k_s·C_s·w)``,
``w = exp(−((h·t/α_x)² + (h·b/α_y)²)/(h·n)²) / (4·α_x·α_y·sqrt((n·l)(n·v)))``,

``w = 0`` where ``n·l <= 0`` or ``n·v <= 0``. This is Ward's lobe times π, as lambert's
``k_d·C_d`` is albedo, not albedo/π. Where ``t`` is parallel to ``n`` (or zero) the tangent is
``n × a``, ``a`` the axis of the object's frame least aligned with ``n`` (the first of x, y, z on a tie), whatever the camera.

Parameters: those of phong without shininess (color, ambient, diffuse, specular,
specular_color, metal), plus ``roughness: [α_x, α_y]`` (0.1, 0.3) and ``tangent`` ([0, 1, 0]).
"""
from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, field_validator

from pipeline.lighting.base import LightingModel, ModelShader, TangentField
from pipeline.lighting.lambert import AMBIENT_GLSL, has_ambient, reference_ambient
from pipeline.lighting.specular import HighlightParams
from pipeline.lighting.shading_point import LightSample, ShadingPoint
from pipeline.values.fields import DirectionOrName
from pipeline.values.rows import dot

#: Smallest denominator of ``w``: keeps ``1/sqrt((n·l)(n·v))`` finite in float32 at grazing angles
#: (the lobe is then far above 1 and the final clamp decides the pixel either way).
MIN_WARD_DENOMINATOR = 1e-30


class AnisotropicParams(HighlightParams):
    model: Literal["anisotropic"]
    roughness: tuple[float, float] = Field(
        (0.1, 0.3), strict=False, description="[α_x, α_y]: the lobe's spread along t and along b"
    )
    tangent: DirectionOrName("u", "v", "curvature") = Field(
        (0.0, 1.0, 0.0), description="[x, y, z] in the object's frame, u, v, or curvature (maximum curvature direction)"
    )

    @field_validator("roughness")
    @classmethod
    def _roughness(cls, value):
        if not all(1e-4 <= a <= 10 for a in value):
            raise ValueError(f"roughness values must be in [0.0001, 10], got {list(value)}")
        return value


def ward_glsl(metal: bool) -> str:
    color = "s.Cd" if metal else "sp_Cs"
    return f"""\
float sp_ward(sp_ShadingPoint s, vec3 l) {{
  float nl = dot(s.n, l), nv = dot(s.n, s.v);
  if (nl <= 0.0 || nv <= 0.0) return 0.0;
  vec3 h = l + s.v;
  float ht = dot(h, s.t) / sp_roughness_x, hb = dot(h, s.b) / sp_roughness_y, hn = dot(h, s.n);
  float denominator = max(4.0 * sp_roughness_x * sp_roughness_y * sqrt(nl) * sqrt(nv), {MIN_WARD_DENOMINATOR:.0e});
  return exp(-(ht * ht + hb * hb) / (hn * hn)) / denominator;
}}
vec3 sp_light(sp_ShadingPoint s, sp_LightSample L) {{
  return L.E * max(dot(s.n, L.l), 0.0) * (sp_kd * s.Cd + sp_ks * {color} * sp_ward(s, L.l));
}}
"""


def reference_ward(params: AnisotropicParams, s: ShadingPoint, l: np.ndarray) -> np.ndarray:
    """Ward's ``w`` (times π), ``(N, 1)``; 0 where ``n·l <= 0`` or ``n·v <= 0``."""
    nl, nv = dot(s.n, l), dot(s.n, s.v)
    t, b = s.t, s.b
    h = l + s.v
    ax, ay = params.roughness
    hn = dot(h, s.n)
    lit = (nl > 0) & (nv > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        exponent = -((dot(h, t) / ax) ** 2 + (dot(h, b) / ay) ** 2) / hn**2
        denominator = np.maximum(4 * ax * ay * np.sqrt(np.maximum(nl, 0)) * np.sqrt(np.maximum(nv, 0)), MIN_WARD_DENOMINATOR)
        w = np.exp(exponent) / denominator
    return np.where(lit, w, 0.0)


class Anisotropic(LightingModel):
    name = "anisotropic"
    Params = AnisotropicParams

    def needs(self, params: AnisotropicParams) -> frozenset[str]:
        return frozenset({"color", "tangent", "frame"}) if params.specular > 0 else frozenset({"color"})

    def tangent(self, params: AnisotropicParams) -> TangentField:
        if params.tangent == "curvature":
            return TangentField("curvature_max")
        if isinstance(params.tangent, str):
            return TangentField(params.tangent)
        return TangentField("vector", params.tangent)

    def shader(self, params: AnisotropicParams, color_space, ambient_on: bool) -> ModelShader:
        ambient = has_ambient(params, ambient_on)
        values = {"sp_ka": params.ambient} if ambient else {}
        values["sp_kd"] = params.diffuse
        if params.specular == 0:
            glsl = "vec3 sp_light(sp_ShadingPoint s, sp_LightSample L) { return L.E * max(dot(s.n, L.l), 0.0) * sp_kd * s.Cd; }\n"
        else:
            glsl = ward_glsl(params.metal)
            values |= {"sp_ks": params.specular, "sp_roughness_x": params.roughness[0], "sp_roughness_y": params.roughness[1]}
            if not params.metal:
                values["sp_Cs"] = tuple(float(c) for c in params.specular_rgb.values(color_space))
        if not ambient:
            return ModelShader(glsl, values)
        return ModelShader(AMBIENT_GLSL + glsl, values, reads=frozenset({"sp_ambient"}), base=True)

    def reference_base(self, params, color_space, ambient, s):
        return reference_ambient(params, ambient, s)

    def reference_light(self, params, color_space, s: ShadingPoint, L: LightSample):
        color = params.diffuse * s.Cd
        if params.specular > 0:
            specular_color = s.Cd if params.metal else params.specular_rgb.values(color_space)
            color = color + params.specular * specular_color * reference_ward(params, s, L.l)
        return L.E * np.maximum(dot(s.n, L.l), 0.0) * color
