"""point: a light at ``position`` shining every way, with falloff ``att = 1 | 1/r | 1/r²``.

Falloff: 1/r² is physically correct but tends to look bad, 1/r is the usual
compromise, and none is what most renderers use; all three are offered. No falloff code is
compiled for ``none``.
"""
from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field

from pipeline.lighting.shading_point import LightSample
from pipeline.lights.base import MIN_LIGHT_DISTANCE, Light, vec3
from pipeline.values.fields import Vec3

Falloff = Literal["none", "inverse", "inverse_square"]
_FALLOFF_GLSL = {"none": "", "inverse": " / r", "inverse_square": " / (r * r)"}


class PointLight(Light):
    kind = "point"
    type: Literal["point"]
    position: Vec3
    falloff: Falloff = Field("none", description="none | inverse (1/r) | inverse_square (1/r²)")

    def _glsl_geometry(self, i: int) -> str:
        return (
            f"  vec3 d = sp_L{i}_pos - p;\n"
            f"  float r = max(length(d), {MIN_LIGHT_DISTANCE:.1e});\n"
            "  vec3 l = d / r;\n"
        )

    def _glsl_irradiance(self, i: int) -> str:
        return f"sp_L{i}_E{_FALLOFF_GLSL[self.falloff]}"

    def glsl(self, i: int) -> str:
        return (
            f"sp_LightSample sp_sample_{i}(vec3 p) {{\n" + self._glsl_geometry(i)
            + f"  return sp_LightSample(l, {self._glsl_irradiance(i)});\n}}\n"
        )

    def view_uniforms(self, i: int, view: np.ndarray) -> dict:
        return {f"sp_L{i}_pos": vec3(self.in_view(view, point=self.position))}

    def _reference_geometry(self, p, camera_to_world):
        d = self.in_world(camera_to_world, point=self.position) - p
        r = np.maximum(np.linalg.norm(d, axis=1, keepdims=True), MIN_LIGHT_DISTANCE)
        return d / r, r

    def _reference_attenuation(self, r: np.ndarray) -> np.ndarray:
        return {"none": np.ones_like(r), "inverse": 1.0 / r, "inverse_square": 1.0 / (r * r)}[self.falloff]

    def sample(self, p, color_space, camera_to_world):
        l, r = self._reference_geometry(p, camera_to_world)
        return LightSample(l, np.asarray(self.radiance(color_space)) * self._reference_attenuation(r))
