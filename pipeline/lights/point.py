"""point: a light at ``position`` shining every way, with falloff ``att = 1 | 1/r | 1/r²``.

Falloff: 1/r² is physically correct but tends to look bad, 1/r is the usual
compromise, and none is what most renderers use; all three are offered. No falloff code is
compiled for ``none``. A light on the surface (nearer to a point than 1e-5 of their
coordinates' size, where float32 cannot tell its direction) lights nothing at that point.
"""
from __future__ import annotations

from typing import Literal, get_args

import numpy as np
from pydantic import Field

from pipeline.lighting.shading_point import LightSample
from pipeline.lights.base import LIGHT_ON_SURFACE, MIN_LIGHT_DISTANCE, Light, vec3
from pipeline.lights.vtk_frame import VtkFrame
from pipeline.values.fields import Vec3

Falloff = Literal["none", "inverse", "inverse_square"]
FALLOFFS: tuple[str, ...] = get_args(Falloff)  # by the index of VTK's one non-zero attenuation term
_FALLOFF_GLSL = {"none": "", "inverse": " / r", "inverse_square": " / (r * r)"}
#: VTK draws a positional light with a cone angle below this as a spot light, else as a point light.
VTK_SPOT_LIMIT_DEG = 90.0


class PointLight(Light):
    kind = "point"
    type: Literal["point"]
    position: Vec3
    falloff: Falloff = Field("none", description="none | inverse (1/r) | inverse_square (1/r²)")

    def _glsl_geometry(self, i: int) -> str:
        return (
            f"  vec3 d = sp_L{i}_pos - p;\n"
            "  float dist = length(d);\n"
            f"  float r = max(dist, {MIN_LIGHT_DISTANCE:.1e});\n"
            f"  vec3 l = dist > {LIGHT_ON_SURFACE:.1e} * (length(p) + length(sp_L{i}_pos)) ? d / r : vec3(0.0);\n"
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
        light = self.in_world(camera_to_world, point=self.position)
        d = light - p
        length = np.linalg.norm(d, axis=1, keepdims=True)
        r = np.maximum(length, MIN_LIGHT_DISTANCE)
        on_surface = length <= LIGHT_ON_SURFACE * (np.linalg.norm(p, axis=1, keepdims=True) + np.linalg.norm(light))
        return np.where(on_surface, 0.0, d / r), r

    def _reference_attenuation(self, r: np.ndarray) -> np.ndarray:
        return {"none": np.ones_like(r), "inverse": 1.0 / r, "inverse_square": 1.0 / (r * r)}[self.falloff]

    def sample(self, p, color_space, camera_to_world):
        l, r = self._reference_geometry(p, camera_to_world)
        return LightSample(l, np.asarray(self.radiance(color_space)) * self._reference_attenuation(r))

    def glsl_key(self) -> tuple:
        return (self.kind, self.falloff)

    def moved_by_camera(self, scale):
        if self.frame == "world" or scale == 1.0:
            return self
        return self.model_copy(update={"position": vec3(scale * np.asarray(self.position))})

    def to_vtk(self, camera_distance):
        """VTK's point light: positional, with a cone angle of 90° or more (VTK draws a smaller cone
        as a spot), the falloff as VTK's one non-zero attenuation term (:meth:`from_vtk`)."""
        out = self._positional_vtk_light(VtkFrame(self.frame, camera_distance))
        out.SetConeAngle(180.0)  # a positional light with a cone of 90° or more is a point light
        return out

    @classmethod
    def from_vtk(cls, light, reading):
        """VTK's attenuation ``1/(c + l·r + q·r²)`` maps exactly only when a single term is
        non-zero: ``(c, 0, 0)`` → ``none``, ``(0, l, 0)`` → ``inverse``, ``(0, 0, q)`` →
        ``inverse_square``, with the intensity divided by that term; mixed terms are an error."""
        if not light.GetPositional() or light.GetConeAngle() < VTK_SPOT_LIMIT_DEG:
            return None
        return cls.model_validate(cls._positional_fields(light, reading) | {"type": cls.kind})

    def _positional_vtk_light(self, frame: VtkFrame):
        out = frame.new_light(self.color, self.intensity)
        out.SetPositional(True)
        out.SetPosition(*frame.to_vtk(self.position))
        out.SetAttenuationValues(*np.eye(3)[FALLOFFS.index(self.falloff)])
        return out

    @classmethod
    def _positional_fields(cls, light, reading) -> dict:
        terms = np.asarray(light.GetAttenuationValues(), dtype=np.float64)
        nonzero = np.flatnonzero(terms)
        if len(nonzero) != 1 or terms[nonzero[0]] < 0:
            raise ValueError(
                f"attenuation values ({', '.join(f'{t:g}' for t in terms)}) have no shadepipe falloff: give exactly one non-zero, positive "
                "term ((1, 0, 0) none, (0, 1, 0) inverse, (0, 0, 1) inverse_square, or a multiple)"
            )
        return reading.fields() | {"position": list(reading.position), "falloff": FALLOFFS[nonzero[0]],
                                   "intensity": reading.intensity / float(terms[nonzero[0]])}
