"""phong: Lambert plus Phong's lobe about the mirror direction (Phong 1975).

``R = lambert + Σ E_i · k_s · C_s · max(r_i·v, 0)^p``, ``r_i = 2(n·l_i)n − l_i``, counted only
where ``n·l_i > 0``.

Parameters: those of lambert (color, ambient, diffuse), plus
specular : float >= 0, default 0.5 (``k_s``); specular_color : colour, default white (``C_s``);
metal : bool, default false (``C_s`` = color); shininess : float >= 0, default 32 (``p``).
"""
from __future__ import annotations

from typing import Literal

from pipeline.lighting.specular import SpecularModel, SpecularParams
from pipeline.values.rows import dot


class PhongParams(SpecularParams):
    model: Literal["phong"]


class Phong(SpecularModel):
    name = "phong"
    Params = PhongParams
    # r·v = (2(n·l)n − l)·v = 2(n·l)(n·v) − l·v: n·l is the diffuse term's and n·v the same for
    # every light, so the compiler shares them and a light costs one dot product here, not two.
    LOBE_GLSL = "float sp_lobe(vec3 n, vec3 l, vec3 v) { return 2.0 * dot(n, l) * dot(n, v) - dot(l, v); }\n"

    @staticmethod
    def lobe(n, l, v):
        return dot(2.0 * dot(n, l) * n - l, v)
