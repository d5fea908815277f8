"""blinn_phong: Lambert plus the half-vector lobe (Blinn 1977).

``R = lambert + Σ E_i · k_s · C_s · max(n·h_i, 0)^p``, ``h_i = (l_i + v)/‖l_i + v‖``, counted
only where ``n·l_i > 0``.

Parameters: as phong (color, ambient, diffuse, specular, specular_color, metal, shininess).
"""
from __future__ import annotations

from typing import Literal

import numpy as np

from pipeline.lighting.specular import SpecularModel, SpecularParams
from pipeline.values.rows import dot

# l + v vanishes only for a light exactly opposite the viewer; there n·h is taken as 0.
# n·(l + v) = n·l + n·v: n·l is the diffuse term's and n·v the same for every light, so the
# compiler shares both.
BLINN_LOBE_GLSL = """\
float sp_lobe(vec3 n, vec3 l, vec3 v) {
  float len_h = length(l + v);
  return len_h > 0.0 ? (dot(n, l) + dot(n, v)) / len_h : 0.0;
}
"""


def blinn_lobe(n: np.ndarray, l: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``n·h`` with ``h = (l + v)/‖l + v‖``, ``(N, 1)``; 0 where ``l + v`` vanishes."""
    h = l + v
    length = np.linalg.norm(h, axis=1, keepdims=True)
    return np.divide(dot(n, h), length, out=np.zeros_like(length), where=length > 0)


class BlinnPhongParams(SpecularParams):
    model: Literal["blinn_phong"]


class BlinnPhong(SpecularModel):
    name = "blinn_phong"
    Params = BlinnPhongParams
    LOBE_GLSL = BLINN_LOBE_GLSL

    @staticmethod
    def lobe(n, l, v):
        return blinn_lobe(n, l, v)
