"""directional: a light at infinity travelling along ``direction``; ``l = −direction``, att = spot = 1."""
from __future__ import annotations

from typing import Literal

import numpy as np

from pipeline.lighting.shading_point import LightSample
from pipeline.lights.base import Light, vec3
from pipeline.lights.vtk_frame import VtkFrame
from pipeline.values.fields import Direction


class DirectionalLight(Light):
    kind = "directional"
    type: Literal["directional"]
    direction: Direction

    def glsl(self, i: int) -> str:
        return f"sp_LightSample sp_sample_{i}(vec3 p) {{ return sp_LightSample(sp_L{i}_l, sp_L{i}_E); }}\n"

    def view_uniforms(self, i: int, view: np.ndarray) -> dict:
        return {f"sp_L{i}_l": vec3(-self.in_view(view, direction=self.direction))}

    def sample(self, p, color_space, camera_to_world):
        l = np.broadcast_to(-self.in_world(camera_to_world, direction=self.direction), p.shape)
        return LightSample(l, np.broadcast_to(self.radiance(color_space), p.shape))

    def to_vtk(self, camera_distance):
        """VTK's directional light: not positional, travelling from its position to its focal point."""
        frame = VtkFrame(self.frame, camera_distance)
        out = frame.new_light(self.color, self.intensity)
        out.SetPositional(False)
        out.SetPosition(*frame.to_vtk(-np.asarray(self.direction) * camera_distance))
        out.SetFocalPoint(*frame.to_vtk(np.zeros(3)))
        return out

    @classmethod
    def from_vtk(cls, light, reading):
        if light.GetPositional():
            return None
        return cls.model_validate(reading.fields() | {"type": cls.kind, "direction": list(reading.axis)})
