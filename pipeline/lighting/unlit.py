"""unlit: the object colour as it is, ``R = C_d`` (SPEC §4); lights and normals play no part.

Parameters
----------
color : colour, default white
    ``C_d``, sRGB-encoded in the file.
"""
from __future__ import annotations

from typing import Literal

from pipeline.values.colors import parse_color
from pipeline.values.colormap import DiffuseColor
from pipeline.values.fields import StrictModel
from pipeline.lighting.base import LightingModel

WHITE = parse_color("white")


class UnlitParams(StrictModel):
    model: Literal["unlit"]
    color: DiffuseColor = WHITE


class Unlit(LightingModel):
    name = "unlit"
    Params = UnlitParams
    lights = "none"

    def has_base(self, params: UnlitParams, ambient_on: bool) -> bool:
        return True

    def glsl(self, params: UnlitParams, ambient_on: bool) -> str:
        return "vec3 sp_base(sp_Surface s) { return s.Cd; }\n"

    def uniforms(self, params: UnlitParams, color_space: str) -> dict:
        return {}

    def reference_base(self, params, color_space, ambient, s):
        return s.Cd.copy()
