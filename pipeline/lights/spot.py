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
from pipeline.lights.point import VTK_SPOT_LIMIT_DEG, PointLight
from pipeline.lights.vtk_frame import VtkFrame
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

    def to_vtk(self, camera_distance):
        """VTK's spot light: positional, its axis from the position to the focal point. VTK has no
        spot with a cone of 90° or more: it draws one as a point light (the exponent unused), and
        such a light reads back as a point light unless it is the one shadepipe made."""
        frame = VtkFrame(self.frame, camera_distance)
        out = self._positional_vtk_light(frame)
        axis = np.asarray(self.direction) / np.linalg.norm(self.direction)
        out.SetFocalPoint(*frame.to_vtk(np.asarray(self.position) + axis * camera_distance))
        out.SetConeAngle(self.cone_angle)
        out.SetExponent(self.exponent)
        return out

    @classmethod
    def from_vtk(cls, light, reading):
        if not light.GetPositional() or light.GetConeAngle() >= VTK_SPOT_LIMIT_DEG:
            return None
        return cls.model_validate(cls._positional_fields(light, reading) | {
            "type": cls.kind, "direction": list(reading.axis), "cone_angle": float(light.GetConeAngle()),
            "exponent": float(light.GetExponent()),
        })
