"""gooch: cool-to-warm tones from the key light, for technical illustration (Gooch et al. 1998).

With the key light's direction ``l`` (the first light of the object's ``lights:`` list, or of
the file's), ``t = (1 + n·l)/2``, ``k_cool = (0, 0, b) + α·C_d``, ``k_warm = (y, y, 0) + β·C_d``:

``R = t·k_warm + (1 − t)·k_cool + E_key · k_s · C_s · max(n·h, 0)^p`` where ``n·l > 0``

(a white Blinn highlight, none when ``specular: 0``, the default). No ambient; other lights
are ignored; an object no light reaches is an input error. Edges default to silhouettes and
creases (the paper's black outlines).

Parameters
----------
color : colour, default white — ``C_d``.
blue, yellow : float in [0, 1], defaults 0.4, 0.4 — ``b`` and ``y``, in the shading colour space
    (uplifted, as RGB colours are, in a spectral render).
alpha, beta : float in [0, 1], defaults 0.2, 0.6 — how much of ``C_d`` the cool and warm tones take.
specular : float >= 0, default 0 — ``k_s``; shininess : default 32 — ``p``;
specular_color : colour, default white — ``C_s``.
"""
from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field

from pipeline.lighting.base import LightingModel, ModelShader
from pipeline.lighting.blinn_phong import BLINN_LOBE_GLSL, blinn_lobe
from pipeline.lighting.specular import (
    SPECULAR_GLSL,
    reference_specular,
    specular_color_glsl,
    specular_uniforms,
)
from pipeline.lighting.surface import LightSample, Surface, dot
from pipeline.values.colormap import DiffuseColor
from pipeline.values.colors import WHITE, shading_triple
from pipeline.values.fields import MAX_MAGNITUDE, ColorField, StrictModel


class ToneParams(StrictModel):
    """The cool-to-warm tone parameters, shared with gooch_metal."""

    blue: float = Field(0.4, ge=0, le=1, allow_inf_nan=False, description="b: the cool tone's blue")
    yellow: float = Field(0.4, ge=0, le=1, allow_inf_nan=False, description="y: the warm tone's yellow")
    alpha: float = Field(0.2, ge=0, le=1, allow_inf_nan=False, description="α: share of C_d in the cool tone")
    beta: float = Field(0.6, ge=0, le=1, allow_inf_nan=False, description="β: share of C_d in the warm tone")


class GoochParams(ToneParams):
    model: Literal["gooch"]
    color: DiffuseColor = WHITE
    specular: float = Field(0.0, ge=0, le=MAX_MAGNITUDE, allow_inf_nan=False, description="k_s of the white highlight (0: none)")
    shininess: float = Field(32.0, ge=0, le=MAX_MAGNITUDE, allow_inf_nan=False, description="p")
    specular_color: ColorField = Field(WHITE, description="C_s")

    @property
    def specular_rgb(self):
        return self.specular_color


#: ``vec3 sp_tone(vec3 C, float n_dot_l)``: the cool-to-warm blend of colour ``C``.
TONE_GLSL = """\
vec3 sp_tone(vec3 C, float n_dot_l) {
  float t = 0.5 * (1.0 + n_dot_l);
  vec3 k_cool = sp_blue + sp_alpha * C;
  vec3 k_warm = sp_yellow + sp_beta * C;
  return t * k_warm + (1.0 - t) * k_cool;
}
"""


def tones(params: ToneParams, color_space) -> tuple[np.ndarray, np.ndarray]:
    """The blue ``(0, 0, b)`` and the yellow ``(y, y, 0)``, in the shading colour space."""
    return (shading_triple((0.0, 0.0, params.blue), color_space),
            shading_triple((params.yellow, params.yellow, 0.0), color_space))


def tone_uniforms(params: ToneParams, color_space) -> dict:
    blue, yellow = tones(params, color_space)
    return {"sp_blue": tuple(float(c) for c in blue), "sp_yellow": tuple(float(c) for c in yellow),
            "sp_alpha": params.alpha, "sp_beta": params.beta}


def reference_tone(params: ToneParams, color_space, C: np.ndarray, n_dot_l: np.ndarray) -> np.ndarray:
    blue, yellow = tones(params, color_space)
    t = 0.5 * (1.0 + n_dot_l)
    return t * (yellow + params.beta * C) + (1.0 - t) * (blue + params.alpha * C)


class Gooch(LightingModel):
    name = "gooch"
    Params = GoochParams
    lights = "key"
    outlines = True

    def shader(self, params: GoochParams, color_space, ambient_on: bool) -> ModelShader:
        if params.specular == 0:
            light = "vec3 sp_light(sp_Surface s, sp_LightSample L) { return sp_tone(s.Cd, dot(s.n, L.l)); }\n"
            return ModelShader(TONE_GLSL + light, tone_uniforms(params, color_space))
        light = (
            "vec3 sp_light(sp_Surface s, sp_LightSample L) {\n"
            + f"  return sp_tone(s.Cd, dot(s.n, L.l)) + L.E * ({specular_color_glsl(metal=False)}) * sp_specular(s, L);\n"
            + "}\n"
        )
        return ModelShader(TONE_GLSL + BLINN_LOBE_GLSL + SPECULAR_GLSL + light,
                           tone_uniforms(params, color_space) | specular_uniforms(params, color_space),
                           reads=frozenset({"sp_pow"}))

    def reference_light(self, params, color_space, s: Surface, L: LightSample):
        tone = reference_tone(params, color_space, s.Cd, dot(s.n, L.l))
        if params.specular == 0:
            return tone
        return tone + reference_specular(params, color_space, s, L, blinn_lobe)
