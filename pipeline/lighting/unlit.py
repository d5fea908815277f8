"""unlit: the object colour as it is, ``R = C_d``; lights and normals play no part.

Parameters
----------
color : colour, default ``#add8e6`` (PyVista's light blue)
    ``C_d``, sRGB-encoded in the file.
"""
from __future__ import annotations

from typing import Literal

from pipeline.lighting.base import LightingModel, ModelShader
from pipeline.detail.schema import SurfaceDetail
from pipeline.values.colormap import DiffuseColor
from pipeline.values.colors import SURFACE


class UnlitParams(SurfaceDetail):
    model: Literal["unlit"]
    color: DiffuseColor = SURFACE


class Unlit(LightingModel):
    name = "unlit"
    Params = UnlitParams
    lights = "none"

    def shader(self, params: UnlitParams, color_space, ambient_on: bool) -> ModelShader:
        return ModelShader("vec3 sp_base(sp_ShadingPoint s) { return s.Cd; }\n", base=True)

    def reference_base(self, params, color_space, ambient, s):
        return s.Cd.copy()
