"""gooch_metal: anisotropic metal banding for technical illustration (Gooch et al. 1998).

Stripes run across the axis ``a`` (``axis: [x, y, z]`` in the object's frame, or
``curvature``: the direction of minimum principal curvature). With ``l⊥`` and ``n⊥`` the key
light direction and the normal with their ``a`` part removed, normalised,
``φ = atan2(dot(cross(l⊥, n⊥), a), dot(l⊥, n⊥))``. Twenty stripe values
``s = numpy.random.default_rng(seed).uniform(0, 0.5, 20)``, then ``s[0] = 1`` (the stripe
facing the light is white); stripe k is centred at ``φ = 2πk/20``, linear in between,
periodic. Where φ is ill-defined the band fades to the mean stripe ``s̄``:
``w = smoothstep(0.1, 0.3, ‖n − a(n·a)‖)`` (faces whose normal is along the axis, such as a
cylinder's caps, show ``s̄``, never per-pixel noise), and for ``axis: curvature`` also
``× smoothstep(0.2, 0.5, q)``, ``q = (k1 − k2)/(|k1| + |k2|)`` (0 where both are 0: planes and
umbilics have no milling direction; the mesh's field is scaled by it, and interpolated),
``S = w·s(φ) + (1 − w)·s̄``.
``R = S·C_d``; ``cool_warm: true`` gives gooch's tones with ``S·C_d`` in place of ``C_d``.
Where ``l`` is parallel to the axis, ``φ = 0``.

With ``tone_space: display`` (the default) the banding and the tones happen on sRGB-encoded
values, as gooch's do: ``R = decode(s(φ)·encode(C_d))`` (stripe values are display amounts).

Parameters: color (C_d, ``#add8e6``), seed (0), axis ([0, 1, 0] or ``curvature``), cool_warm
(false), and gooch's blue, yellow, alpha, beta and tone_space for the tones.
"""
from __future__ import annotations

import math
from typing import Literal

import numpy as np
from pydantic import Field

from pipeline.lighting.base import LightingModel, ModelShader, TangentField
from pipeline.lighting.gooch import (
    TONE_GLSL,
    ToneParams,
    from_tone_space,
    reference_tone,
    to_tone_space,
    tone_space_code,
    tone_space_uniforms,
    tone_uniforms,
    tones_in_display,
)
from pipeline.lighting.shading_point import LightSample, ShadingPoint
from pipeline.values.colormap import DiffuseColor
from pipeline.values.colors import SURFACE
from pipeline.values.fields import DirectionOrName
from pipeline.values.rows import dot, unit

STRIPES = 20
#: ``‖n − a(n·a)‖`` below FADE[0] shows the mean stripe, above FADE[1] the band (smoothstep between).
FADE = (0.1, 0.3)
#: The same for ``q = (k1 − k2)/(|k1| + |k2|)`` with ``axis: curvature`` (planes and umbilics: 0).
CURVATURE_FADE = (0.2, 0.5)


class GoochMetalParams(ToneParams):
    model: Literal["gooch_metal"]
    color: DiffuseColor = SURFACE
    seed: int = Field(0, ge=0, le=2**63 - 1, description="seed of the stripe values")
    axis: DirectionOrName("curvature") = Field(
        (0.0, 1.0, 0.0), description="[x, y, z] in the object's frame, or curvature (minimum curvature direction)"
    )
    cool_warm: bool = Field(False, description="blend the banded colour from cool to warm as gooch does")


def stripe_values(seed: int) -> np.ndarray:
    """The twenty stripe brightnesses: uniform in [0, 0.5) from ``seed``, the first (facing the light) 1."""
    s = np.random.default_rng(seed).uniform(0.0, 0.5, STRIPES)
    s[0] = 1.0
    return s


BANDS_GLSL = f"""\
float sp_band(vec3 n, vec3 l, vec3 a, float wq) {{
  vec3 l_perp = sp_unit(l - a * dot(l, a));
  vec3 n_perp = sp_unit(n - a * dot(n, a));
  float y = dot(cross(l_perp, n_perp), a);
  float x = dot(l_perp, n_perp);
  float phi = (x == 0.0 && y == 0.0) ? 0.0 : atan(y, x);  // atan(0, 0) is undefined in GLSL
  float k = mod(phi * {STRIPES / (2 * math.pi)!r}, {STRIPES}.0);
  int i = int(floor(k)) % {STRIPES};
  float banded = mix(sp_stripes[i], sp_stripes[(i + 1) % {STRIPES}], k - floor(k));
  // φ is ill-defined where n lies along the axis (a cylinder's caps): fade to the mean stripe
  float w = wq * smoothstep({FADE[0]!r}, {FADE[1]!r}, length(n - a * dot(n, a)));
  return w * banded + (1.0 - w) * sp_stripe_mean;
}}
"""


def smoothstep(e0: float, e1: float, x: np.ndarray) -> np.ndarray:
    """GLSL's ``smoothstep``: 0 below ``e0``, 1 above ``e1``, ``t²(3 − 2t)`` between."""
    t = np.clip((x - e0) / (e1 - e0), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def milling_weight(point_data) -> np.ndarray:
    """``smoothstep(0.2, 0.5, q)``, ``q = (k1 − k2)/(|k1| + |k2|)`` (0 where both are 0), per point:
    how well the minimum-curvature direction is defined (0 on planes and at umbilics)."""
    k1, k2 = (np.asarray(point_data[k], dtype=np.float64) for k in ("k1", "k2"))
    total = np.abs(k1) + np.abs(k2)
    q = np.divide(k1 - k2, total, out=np.zeros_like(total), where=total > 0)
    return smoothstep(*CURVATURE_FADE, q)


def reference_band(stripes: np.ndarray, n: np.ndarray, l: np.ndarray, a: np.ndarray, wq=1.0) -> np.ndarray:
    """``S = w·s(φ) + (1 − w)·s̄`` per row, ``(N, 1)``; ``w`` fades where n lies along ``a``, times ``wq``."""
    l_perp = unit(l - a * dot(l, a))
    n_perp = unit(n - a * dot(n, a))
    phi = np.arctan2(dot(np.cross(l_perp, n_perp), a), dot(l_perp, n_perp))  # arctan2(0, 0) = 0
    k = np.mod(phi * STRIPES / (2 * np.pi), STRIPES)
    i = np.floor(k).astype(int) % STRIPES
    banded = (1 - (k - np.floor(k))) * stripes[i] + (k - np.floor(k)) * stripes[(i + 1) % STRIPES]
    w = np.minimum(wq, 1.0) * smoothstep(*FADE, np.linalg.norm(n - a * dot(n, a), axis=1, keepdims=True))
    return w * banded + (1 - w) * stripes.mean()


class GoochMetal(LightingModel):
    name = "gooch_metal"
    Params = GoochMetalParams
    lights = "key"
    outlines = True

    def needs(self, params) -> frozenset[str]:
        return frozenset({"color", "tangent"} | ({"tangent_weight"} if params.axis == "curvature" else set()))

    def tangent(self, params: GoochMetalParams) -> TangentField:
        if params.axis == "curvature":  # scaled by milling_weight: the record's tw
            return TangentField("curvature_min", param="axis", weight=milling_weight)
        return TangentField("vector", params.axis, param="axis")

    def color_affine(self, params, color_space) -> bool:
        return not tones_in_display(params, color_space)  # the stripes and tones scale encoded C_d

    def shader(self, params: GoochMetalParams, color_space, ambient_on: bool) -> ModelShader:
        values = stripe_values(params.seed)
        stripes = {"sp_stripes": [float(c) for c in values], "sp_stripe_mean": float(values.mean())}
        stripes |= tone_space_uniforms(params, color_space)
        reads = frozenset({"sp_unit"})
        space, into, out_of = tone_space_code(params)
        wq = "min(s.tw, 1.0)" if params.axis == "curvature" else "1.0"
        banded = f"sp_band(s.n, L.l, s.t, {wq}) * {into}s.Cd)"
        if params.cool_warm:
            light = f"vec3 sp_light(sp_ShadingPoint s, sp_LightSample L) {{ return {out_of}sp_tone({banded}, dot(s.n, L.l))); }}\n"
            return ModelShader(BANDS_GLSL + TONE_GLSL + space + light, stripes | tone_uniforms(params, color_space), reads)
        light = f"vec3 sp_light(sp_ShadingPoint s, sp_LightSample L) {{ return {out_of}{banded}); }}\n"
        return ModelShader(BANDS_GLSL + space + light, stripes, reads)

    def reference_light(self, params, color_space, s: ShadingPoint, L: LightSample):
        wq = s.tw if params.axis == "curvature" and s.tw is not None else 1.0
        banded = reference_band(stripe_values(params.seed), s.n, L.l, s.t, wq) * to_tone_space(params, color_space, s.Cd)
        if params.cool_warm:
            banded = reference_tone(params, color_space, banded, dot(s.n, L.l))
        return from_tone_space(params, color_space, banded)
