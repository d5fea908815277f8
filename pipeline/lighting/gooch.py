"""gooch: cool-to-warm tones from the key light, for technical illustration (Gooch et al. 1998).

With the key light's direction ``l`` (the first light of the object's ``lights:`` list, or of
the file's), ``t = (1 + n·l)/2``, ``k_cool = (0, 0, b) + α·C_d``, ``k_warm = (y, y, 0) + β·C_d``:

``R = t·k_warm + (1 − t)·k_cool + E_key · k_s · C_s · max(n·h, 0)^p`` where ``n·l > 0``

(a white Blinn highlight, none when ``specular: 0``, the default). No ambient; other lights
are ignored; an object no light reaches is an input error. In a file with no ``lights:`` the
key light is the paper's (directional, camera frame, direction ``[-1, -1, 0]``: perpendicular
to the gaze, from up and to the right); among a plotter's own lights, the brightest. Edges
default to silhouettes and creases (the paper's black outlines).

``tone_space: display`` (the default) blends the tones as the paper chose them, on
sRGB-encoded values: ``C_d`` is encoded, ``b, y, α, β`` are display amounts, and ``T`` is
decoded to linear before the highlight is added, so a linear render keeps the paper's tones
and the objects their colour names. ``linear`` blends the same numbers in linear light. In
``color_space: display`` the two are the same; a spectral render blends band values (linear).

Parameters
----------
color : colour, default ``#add8e6`` (PyVista's light blue) — ``C_d``.
blue, yellow : float in [0, 1], defaults 0.4, 0.4 — ``b`` and ``y``, in the tone space
    (uplifted, as RGB colours are, in a spectral render).
alpha, beta : float in [0, 1], defaults 0.2, 0.6 — how much of ``C_d`` the cool and warm tones take.
specular : float >= 0, default 0 — ``k_s``; shininess : default 32 — ``p``;
specular_color : colour, default white — ``C_s``.
tone_space : display | linear, default display — where the tones blend (above).
"""
from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field

from pipeline.detail.schema import SurfaceDetail
from pipeline.lighting.base import LightingModel, ModelShader
from pipeline.lighting.blinn_phong import BLINN_LOBE_GLSL, blinn_lobe
from pipeline.lighting.specular import (
    SPECULAR_GLSL,
    reference_specular,
    specular_color_glsl,
    specular_uniforms,
)
from pipeline.lighting.shading_point import LightSample, ShadingPoint
from pipeline.lighting.srgb_glsl import SRGB_DECODE_GLSL
from pipeline.values.colormap import DiffuseColor
from pipeline.values.colors import SURFACE, WHITE, linear_to_srgb, shading_triple, srgb_to_linear
from pipeline.values.fields import MAX_MAGNITUDE, ColorField
from pipeline.values.rows import dot


class ToneParams(SurfaceDetail):
    """The cool-to-warm tone parameters, shared with gooch_metal."""

    blue: float = Field(0.4, ge=0, le=1, allow_inf_nan=False, description="b: the cool tone's blue")
    yellow: float = Field(0.4, ge=0, le=1, allow_inf_nan=False, description="y: the warm tone's yellow")
    alpha: float = Field(0.2, ge=0, le=1, allow_inf_nan=False, description="α: share of C_d in the cool tone")
    beta: float = Field(0.6, ge=0, le=1, allow_inf_nan=False, description="β: share of C_d in the warm tone")
    tone_space: Literal["display", "linear"] = Field(
        "display", description="display: the tones blend on sRGB-encoded values, as the paper chose them, then decode "
        "to linear; linear: they blend in linear light"
    )


class GoochParams(ToneParams):
    model: Literal["gooch"]
    color: DiffuseColor = SURFACE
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


#: ``sp_tone_encode`` / ``sp_tone_decode``: into and out of the tone space, the sRGB curve
#: (IEC 61966-2-1) while ``sp_tone_display`` is 1 (tone_space display in a linear render),
#: the identity while it is 0; negative values (none arise from colours and tones) count as 0.
TONE_SPACE_GLSL = SRGB_DECODE_GLSL + """\
vec3 sp_tone_encode(vec3 c) {
  if (sp_tone_display == 0.0) return c;
  vec3 x = max(c, vec3(0.0));
  return mix(1.055 * pow(x, vec3(1.0 / 2.4)) - 0.055, 12.92 * x, vec3(lessThanEqual(x, vec3(0.0031308))));
}
vec3 sp_tone_decode(vec3 c) {
  if (sp_tone_display == 0.0) return c;
  return sp_decode_srgb(max(c, vec3(0.0)));
}
"""


def tone_space_code(params: ToneParams) -> tuple[str, str, str]:
    """The GLSL of the tone-space conversions and the calls into and out of it (``'(…)'`` wraps)."""
    if params.tone_space == "linear":
        return "", "(", "("
    return TONE_SPACE_GLSL, "sp_tone_encode(", "sp_tone_decode("


def tone_space_uniforms(params: ToneParams, color_space) -> dict:
    if params.tone_space == "linear":
        return {}
    return {"sp_tone_display": 1.0 if tones_in_display(params, color_space) else 0.0}


def tones_in_display(params: ToneParams, color_space) -> bool:
    """Whether the tones blend on encoded values different from the shading values: tone_space
    display in a linear render (in a display render they already are; a spectral one blends bands)."""
    return params.tone_space == "display" and isinstance(color_space, str) and color_space == "linear"


def to_tone_space(params: ToneParams, color_space, c: np.ndarray) -> np.ndarray:
    return linear_to_srgb(np.maximum(c, 0.0)) if tones_in_display(params, color_space) else c


def from_tone_space(params: ToneParams, color_space, c: np.ndarray) -> np.ndarray:
    return srgb_to_linear(np.maximum(c, 0.0)) if tones_in_display(params, color_space) else c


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

    def color_affine(self, params, color_space) -> bool:
        return not tones_in_display(params, color_space)  # the tones blend on encoded C_d

    def shader(self, params: GoochParams, color_space, ambient_on: bool) -> ModelShader:
        space, into, out_of = tone_space_code(params)
        tone = f"{out_of}sp_tone({into}s.Cd), dot(s.n, L.l)))"
        uniforms = tone_uniforms(params, color_space) | tone_space_uniforms(params, color_space)
        if params.specular == 0:
            light = f"vec3 sp_light(sp_ShadingPoint s, sp_LightSample L) {{ return {tone}; }}\n"
            return ModelShader(TONE_GLSL + space + light, uniforms)
        light = (
            "vec3 sp_light(sp_ShadingPoint s, sp_LightSample L) {\n"
            + f"  return {tone} + L.E * ({specular_color_glsl(metal=False)}) * sp_specular(s, L);\n"
            + "}\n"
        )
        return ModelShader(TONE_GLSL + space + BLINN_LOBE_GLSL + SPECULAR_GLSL + light,
                           uniforms | specular_uniforms(params, color_space), reads=frozenset({"sp_pow"}))

    def reference_light(self, params, color_space, s: ShadingPoint, L: LightSample):
        C = to_tone_space(params, color_space, s.Cd)
        tone = from_tone_space(params, color_space, reference_tone(params, color_space, C, dot(s.n, L.l)))
        if params.specular == 0:
            return tone
        return tone + reference_specular(params, color_space, s, L, blinn_lobe)
