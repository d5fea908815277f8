"""spot: a point light limited to a cone about ``direction``.

With ``s = max(dot(−l, d), 0)``, ``spot = s^exponent`` inside the cone (angle to the axis ≤
``cone_angle``) and 0 outside; falloff as for point lights. Outside the cone the sample
still has its direction (a Gooch key light uses only that), with ``E = 0``.
"""
from __future__ import annotations

import math
from typing import Literal

import numpy as np
from pydantic import Field

from pipeline.lighting.shading_point import LightSample
from pipeline.lights.base import vec3
from pipeline.lights.point import PointLight
from pipeline.values.fields import MAX_MAGNITUDE, Direction


class SpotLight(PointLight):
    kind = "spot"
    reads = frozenset({"sp_pow"})
    type: Literal["spot"]
    direction: Direction
    cone_angle: float = Field(30.0, gt=0, le=180, allow_inf_nan=False, description="half-angle of the cone, degrees")
    exponent: float = Field(1.0, ge=0, le=MAX_MAGNITUDE, allow_inf_nan=False, description="cos^exponent inside the cone")

    def glsl(self, i: int) -> str:
        return (
            f"sp_LightSample sp_sample_{i}(vec3 p) {{\n"
            + self._glsl_geometry(i)
            + f"  float c = dot(-l, sp_L{i}_axis);\n"
            + f"  float spot = c >= sp_L{i}_cos_cone ? sp_pow(max(c, 0.0), sp_L{i}_exponent) : 0.0;\n"
            + f"  return sp_LightSample(l, {self._glsl_irradiance(i)} * spot);\n}}\n"
        )

    def static_uniforms(self, i: int, color_space: str) -> dict:
        return super().static_uniforms(i, color_space) | {
            f"sp_L{i}_cos_cone": math.cos(math.radians(self.cone_angle)),
            f"sp_L{i}_exponent": self.exponent,
        }

    def view_uniforms(self, i: int, view: np.ndarray) -> dict:
        return super().view_uniforms(i, view) | {f"sp_L{i}_axis": vec3(self.in_view(view, direction=self.direction))}

    def sample(self, p, color_space, camera_to_world):
        l, r = self._reference_geometry(p, camera_to_world)
        cosine = -(l @ self.in_world(camera_to_world, direction=self.direction))[:, None]
        inside = cosine >= math.cos(math.radians(self.cone_angle))
        spot = np.where(inside, np.power(np.maximum(cosine, 0.0), self.exponent), 0.0)
        return LightSample(l, np.asarray(self.radiance(color_space)) * self._reference_attenuation(r) * spot)
