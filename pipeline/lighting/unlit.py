"""unlit: the object colour as it is, ``R = C_d`` (SPEC §4); lights and normals play no part.

Parameters
----------
color : colour, default white
    ``C_d``, sRGB-encoded in the file.
"""
from __future__ import annotations

from typing import Literal

import numpy as np

from pipeline.colors import parse_color
from pipeline.config.types import ColorField, StrictModel
from pipeline.lighting.base import LightingModel

WHITE = parse_color("white")


class UnlitParams(StrictModel):
    model: Literal["unlit"]
    color: ColorField = WHITE


class Unlit(LightingModel):
    name = "unlit"
    Params = UnlitParams
    uses_lights = False

    def glsl(self, params: UnlitParams, ambient_on: bool) -> str:
        return "vec3 sp_base(vec3 n, vec3 v) { return sp_Cd; }\n"

    def uniforms(self, params: UnlitParams, color_space: str) -> dict:
        return {"sp_Cd": tuple(params.color.values(color_space))}

    def reference_base(self, params, color_space, ambient, n, v):
        return np.broadcast_to(params.color.values(color_space), n.shape).copy()
