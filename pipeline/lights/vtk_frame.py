"""What every ``vtkLight`` holds, in shadepipe's terms, for the light types' ``to_vtk`` and ``from_vtk``.

How VTK places and colours a light (vtkOpenGLPolyDataMapper's lighting code, VTK 9.7):

- colour: VTK lights with ``diffuse colour · intensity`` for both its diffuse and specular
  terms (a light's ambient and specular colours are not used by VTK's shaders), so that is
  what is read; in ``color_space: linear`` the colour is taken as sRGB-encoded, as a
  pipeline file's;
- a headlight sits at the camera, looking at its focal point; camera lights are given in
  VTK's camera-light frame (camera at (0, 0, 1) looking at the origin, scaled by the camera's
  distance): both become ``frame: camera`` lights (view coordinates), re-read every frame;
- scene lights are in world coordinates (through the light's own transform matrix, if any).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from vtkmodules.vtkRenderingCore import vtkLight

from pipeline.values.colors import Color, parse_color

#: Where VTK's camera-light frame puts the camera (in units of the camera's distance).
CAMERA_LIGHT_EYE = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True)
class VtkFrame:
    """The coordinates of a light's position and focal point in VTK: world coordinates for a
    scene light, VTK's camera-light frame for a camera light (``frame: camera``), for a camera
    ``camera_distance`` from its focal point."""

    frame: str
    camera_distance: float

    def to_vtk(self, point) -> tuple[float, float, float]:
        """A point in shadepipe's coordinates of the frame (world, or view) as VTK's."""
        p = np.asarray(point, dtype=np.float64)
        if self.frame == "camera":
            p = p / self.camera_distance + CAMERA_LIGHT_EYE
        return tuple(float(c) for c in p)

    def new_light(self, color: Color, intensity: float) -> vtkLight:
        """A ``vtkLight`` of this frame with a shadepipe light's colour and intensity; the light
        type places it."""
        out = vtkLight()
        out.SetColor(*color.encoded)
        out.SetIntensity(intensity)
        if self.frame == "camera":
            out.SetLightTypeToCameraLight()
        else:
            out.SetLightTypeToSceneLight()
        return out


@dataclass(frozen=True)
class VtkReading:
    """A switched-on ``vtkLight`` in shadepipe's terms: its ``frame`` and ``position`` and
    ``focal_point`` there (view coordinates for ``camera``), its colour and intensity."""

    frame: str
    position: np.ndarray
    focal_point: np.ndarray
    color: Color
    intensity: float

    @property
    def axis(self) -> np.ndarray:
        """From the position to the focal point (not normalised)."""
        return self.focal_point - self.position

    def fields(self) -> dict:
        """The fields every light type takes from a VTK light."""
        return {"color": self.color, "intensity": self.intensity, "frame": self.frame}


def read_vtk_light(light: vtkLight, camera_distance: float, color: Color | None = None) -> VtkReading:
    """``light`` for a camera ``camera_distance`` from its focal point, with ``color`` (None: the
    VTK light's own, as an sRGB colour). Raises ``ValueError`` for a light with no direction
    (position equal to focal point) and for a VTK colour that is no sRGB colour (components
    outside 0..1)."""
    if light.LightTypeIsHeadlight():
        # at the camera (the view-space origin), looking at the focal point (along −z)
        position, focal_point, frame = np.zeros(3), np.array([0.0, 0.0, -camera_distance]), "camera"
    elif light.LightTypeIsCameraLight():
        # VTK's camera-light frame → view space: translate by (0, 0, −1), scale by the distance
        position = camera_distance * (np.asarray(light.GetPosition()) - CAMERA_LIGHT_EYE)
        focal_point = camera_distance * (np.asarray(light.GetFocalPoint()) - CAMERA_LIGHT_EYE)
        frame = "camera"
    else:
        position = np.asarray(light.GetTransformedPosition())
        focal_point = np.asarray(light.GetTransformedFocalPoint())
        frame = "world"
    if not np.any(focal_point - position):
        raise ValueError("position equals focal point, so the light has no direction")
    return VtkReading(frame, position, focal_point, color or _color(light.GetDiffuseColor()), float(light.GetIntensity()))


@lru_cache(maxsize=256)
def _color(rgb: tuple[float, float, float]) -> Color:
    """A VTK light colour as a shadepipe colour; cached, as lights are read every frame and
    the sRGB decoding costs most of a read."""
    return parse_color(list(rgb))
