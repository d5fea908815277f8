"""measured: a MERL measured BRDF, looked up per light (Matusik et al. 2003).

``R = Σ E_i · π·f(l_i, v) · max(n·l_i, 0)``, ``f`` the table entry of the directions' bins
(:mod:`pipeline.lighting.merl`, as MERL's BRDFRead.cpp): with the half vector ``h``, ``θ_h``
its angle to ``n``, and ``θ_d``, ``φ_d`` the angles of ``l`` in ``h``'s frame, entry
``φ_d + 180·θ_d + 16200·θ_h`` of bins ``⌊90·sqrt(θ_h/(π/2))⌋``, ``⌊90·θ_d/(π/2)⌋`` and
``⌊180·φ_d/π⌋`` clamped to [0, 179] (φ_d from ``atan2`` in (−π, π], plus π where negative:
φ_d = π is bin 179, as BRDFRead.cpp); 0 where ``n·l <= 0`` or ``n·v <= 0``. A table of ``C/π``
renders as lambert with colour ``C``. No ambient term. On the GPU the table is a float
texture (180 × 8100 texels, GL_RGB32F, read with ``texelFetch``: bit-exact float32 entries).

Parameters (exactly one of the two)
----------
file : path
    The MERL binary file, relative to the pipeline file. A missing or truncated file, or
    one with other dimensions, is an input error naming it.
tabulate : material
    An analytic material (lambert, phong, blinn_phong, or anisotropic with equal roughnesses)
    tabulated in the MERL format instead (:mod:`pipeline.lighting.tabulate`): no file needed,
    and rendered beside the material itself it shows what the binning costs.
"""
from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field, ValidationInfo, field_validator, model_validator

from pipeline.lighting import merl
from pipeline.lighting.base import LightingModel, ModelShader, ShaderTexture
from pipeline.lighting.shading_point import LightSample, ShadingPoint
from pipeline.lighting.tabulate import TabulatedMaterial, tabulated
from pipeline.values.colors import shading_triple
from pipeline.values.fields import FileName, StrictModel
from pipeline.values.rows import dot

TABLE = "sp_brdf"


class MeasuredParams(StrictModel):
    model: Literal["measured"]
    file: FileName | None = Field(None, description="MERL binary BRDF file, relative to the pipeline file")
    tabulate: TabulatedMaterial | None = Field(
        None, description="instead of a file: an analytic material (lambert, phong, blinn_phong, isotropic anisotropic) "
        "tabulated in the MERL format"
    )

    @field_validator("file")
    @classmethod
    def _readable(cls, value: str | None, info: ValidationInfo) -> str | None:
        if value is None:
            return None
        base = (info.context or {}).get("base_dir") or Path.cwd()
        path = Path(os.path.abspath(Path(base) / value))  # not resolve(): a symlink loop raises there
        merl.read(path)  # MerlError (a ValueError) names the file and what is wrong with it
        return str(path)

    @model_validator(mode="after")
    def _one_table(self):
        if (self.file is None) == (self.tabulate is None):
            raise ValueError("give the table as file: PATH (a MERL binary file) or as tabulate: {model: ..., ...}, one of the two")
        return self

    def table(self) -> np.ndarray:
        """The ``(90, 90, 180, 3)`` table, linear RGB."""
        return merl.read(self.file) if self.file is not None else tabulated(self.tabulate)


LOOKUP_GLSL = f"""\
vec3 sp_brdf_lookup(vec3 n, vec3 l, vec3 v) {{
  vec3 h = normalize(l + v);
  float theta_h = acos(clamp(dot(n, h), -1.0, 1.0));
  float theta_d = acos(clamp(dot(l, h), -1.0, 1.0));
  vec3 y = cross(n, h);
  vec3 fallback = cross(n, abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0));
  y = length(y) > 1e-6 ? normalize(y) : normalize(fallback);
  vec3 x = cross(y, h);
  float phi_d = atan(dot(l, y), dot(l, x));  // in (−π, π]: −π (from a −0 y) is π
  if (phi_d <= -{math.pi!r}) phi_d = {math.pi!r};
  else if (phi_d < 0.0) phi_d += {math.pi!r};
  int i_h = clamp(int(floor({merl.THETA_H}.0 * sqrt(theta_h / {math.pi / 2!r}))), 0, {merl.THETA_H - 1});
  int i_d = clamp(int(floor({merl.THETA_D}.0 * theta_d / {math.pi / 2!r})), 0, {merl.THETA_D - 1});
  int i_p = clamp(int(floor({merl.PHI_D}.0 * phi_d / {math.pi!r})), 0, {merl.PHI_D - 1});
  return texelFetch({TABLE}, ivec2(i_p, i_h * {merl.THETA_D} + i_d), 0).rgb;
}}
vec3 sp_light(sp_ShadingPoint s, sp_LightSample L) {{
  float nl = dot(s.n, L.l), nv = dot(s.n, s.v);
  if (nl <= 0.0 || nv <= 0.0) return vec3(0.0);
  return L.E * {math.pi!r} * sp_uplift(sp_brdf_lookup(s.n, L.l, s.v)) * nl;
}}
"""


class Measured(LightingModel):
    name = "measured"
    Params = MeasuredParams

    def needs(self, params) -> frozenset[str]:
        return frozenset()

    def shader(self, params: MeasuredParams, color_space, ambient_on: bool) -> ModelShader:
        return ModelShader(LOOKUP_GLSL, reads=frozenset({"sp_uplift"}),
                           textures=(ShaderTexture(TABLE, merl.texture_rows(params.table())),))

    def reference_light(self, params, color_space, s: ShadingPoint, L: LightSample):
        nl, nv = dot(s.n, L.l), dot(s.n, s.v)
        lit = (nl > 0) & (nv > 0)
        f = shading_triple(merl.lookup(params.table(), s.n, L.l, s.v), color_space)
        return np.where(lit, L.E * np.pi * f * nl, 0.0)
