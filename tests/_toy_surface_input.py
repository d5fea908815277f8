"""A surface input written outside the package, as a contributor's new kind would be:
``tint: {factor: [r, g, b]}`` multiplies ``C_d`` by a factor the CPU computes per vertex and
hands the shader as a vertex attribute (the float64 twin reads it interpolated)."""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from pydantic import Field

from pipeline.detail.kind import StagePoints, SurfaceInput, SurfaceInputError, VertexData
from pipeline.values.fields import StrictModel


class TintConfig(StrictModel):
    factor: tuple[float, float, float] = Field(strict=False, description="C_d's factors, per channel of the shading colour space")


@dataclass(frozen=True, eq=False)
class TintInput(SurfaceInput):
    factor: tuple[float, float, float]

    field = "tint"
    Config = TintConfig
    description = "C_d times a factor handed to the shader per vertex"
    needs = frozenset()
    vertex_data = (VertexData("Tint", "sp_tint"),)
    file_fields = ()

    @classmethod
    def from_config(cls, config: TintConfig) -> TintInput:
        return cls(config.factor)

    def check(self, model, material, interpolation, color_space, mapped_colors):
        if "color" not in model.needs(material):
            raise SurfaceInputError(self.field, f"{model.name} reads no C_d to tint")
        super().check(model, material, interpolation, color_space, mapped_colors)

    def point_arrays(self, mesh):
        return {"Tint": np.tile(np.asarray(self.factor, dtype=np.float64), (mesh.n_points, 1))}

    def glsl(self, color_space):
        return "", "  s.Cd *= sp_tint;\n"

    def apply(self, s, color_space, at: StagePoints):
        return replace(s, Cd=s.Cd * at.vertex["Tint"])
