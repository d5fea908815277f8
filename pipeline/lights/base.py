"""What every light provides: its schema, the GLSL of one sample, and the float64 reference.

A light sample at a surface point ``p`` is the unit direction ``l`` towards the light and the
irradiance colour ``E = intensity · color · att · spot``: ``sp_LightSample`` in GLSL,
:class:`~pipeline.lighting.shading_point.LightSample` in the reference. A light never adds into
the colour itself; the composer hands its samples to the model. Lights are given in world
coordinates, or with ``frame: camera`` in the camera's own frame (x right, y up, looking
along −z, as VTK's view coordinates), so that they move with the camera. The shader works in
view coordinates: :meth:`Light.view_uniforms` moves positions and directions there each frame.
"""
from __future__ import annotations

from typing import ClassVar, Literal

import numpy as np
from pydantic import Field
from vtkmodules.vtkRenderingCore import vtkLight

from pipeline.errors import short
from pipeline.lighting.shading_point import LightSample
from pipeline.lights.vtk_frame import VtkReading
from pipeline.values.colors import WHITE
from pipeline.values.fields import MAX_INTENSITY, ColorField, StrictModel

#: Distance below which a point light is treated as at this distance: keeps 1/r finite for a
#: light lying on the surface (1/r² <= 1e16; see config.types.MAX_INTENSITY).
MIN_LIGHT_DISTANCE = 1e-8
#: A point light nearer to the shaded point than this fraction of their coordinates' size lies
#: on the surface: float32 cannot resolve its direction there (a GPU vertex at the light saw a
#: direction of rounding noise, lit at random), so it has none and lights nothing (n·l = 0).
LIGHT_ON_SURFACE = 1e-5


class Light(StrictModel):
    """Fields shared by every light type."""

    kind: ClassVar[str]
    #: Names of the composer's GLSL helpers (:data:`pipeline.lighting.base.COMPOSER_NAMES`) that :meth:`glsl` reads.
    reads: ClassVar[frozenset[str]] = frozenset()
    name: str | None = Field(None, description="used by light linking (objects[].lights)")
    color: ColorField = WHITE
    intensity: float = Field(
        1.0, ge=-MAX_INTENSITY, le=MAX_INTENSITY, allow_inf_nan=False, description="negative = a negative light"
    )
    frame: Literal["world", "camera"] = Field("world", description="camera: moves with the camera")

    def radiance(self, color_space) -> tuple[float, float, float]:
        """``intensity · color`` in the shading colour space (or three spectral bands)."""
        return tuple(float(c) for c in self.intensity * light_color(self.color, color_space))

    def in_world(self, camera_to_world: np.ndarray, point=None, direction=None) -> np.ndarray:
        """A position or unit direction of this light in world coordinates."""
        if direction is not None:
            direction = np.asarray(direction, dtype=np.float64) / np.linalg.norm(direction)
        if self.frame == "world":
            return np.asarray(point if point is not None else direction, dtype=np.float64)
        return to_frame(camera_to_world, point=point, direction=direction)

    def in_view(self, view: np.ndarray, point=None, direction=None) -> np.ndarray:
        """A position or unit direction of this light in view coordinates (camera-frame lights
        are given there already), for the world-to-view matrix ``view``."""
        if direction is not None:
            direction = np.asarray(direction, dtype=np.float64) / np.linalg.norm(direction)
        if self.frame == "camera":
            return np.asarray(point if point is not None else direction, dtype=np.float64)
        return to_frame(view, point=point, direction=direction)

    def glsl(self, i: int) -> str:
        """GLSL defining ``sp_LightSample sp_sample_<i>(vec3 p)``: this light, as light ``i``, at view
        point ``p``; it reads the uniforms ``sp_L<i>_*`` that :meth:`static_uniforms` and
        :meth:`view_uniforms` set, and nothing else of the composer's but :attr:`reads`."""
        raise NotImplementedError

    def glsl_key(self) -> tuple:
        """What :meth:`glsl` depends on besides the index: lights with equal keys differ only in
        uniform values. The kind, and the fields that change the GLSL (none here)."""
        return (self.kind,)

    def static_uniforms(self, i: int, color_space: str) -> dict:
        """Uniforms that do not depend on the camera."""
        return {f"sp_L{i}_E": self.radiance(color_space)}

    def view_uniforms(self, i: int, view: np.ndarray) -> dict:
        """Uniforms in view coordinates, given the 4x4 world-to-view matrix."""
        return {}

    def sample(self, p: np.ndarray, color_space: str, camera_to_world: np.ndarray) -> LightSample:
        """Float64 sample at world points ``p`` ``(N, 3)``."""
        raise NotImplementedError

    def to_vtk(self, camera_distance: float) -> vtkLight:
        """The ``vtkLight`` that lights like this light (its sRGB-encoded colour, as VTK's legacy
        shading takes it), placed for a camera ``camera_distance`` from its focal point (VTK
        scales camera-light positions with that distance): the inverse of :meth:`from_vtk`."""
        raise NotImplementedError

    @classmethod
    def from_vtk(cls, light: vtkLight, reading: VtkReading) -> Light | None:
        """The light of this type that lights like ``light`` (what every VTK light holds already
        read into ``reading``), or None when ``light`` is not of this kind. Raises ``ValueError``
        when it is, but holds values this type cannot express."""
        raise NotImplementedError

    def moved_by_camera(self, scale: float) -> Light:
        """This light after the camera's distance to its focal point changed by the factor
        ``scale``: VTK's camera-light frame is in units of that distance, so a camera-frame
        light's position scales with it; a direction stays."""
        return self


def light_color(color, color_space) -> np.ndarray:
    """A light's colour in the shading colour space, or as an emission in a spectral
    :class:`~pipeline.values.spectra.BandGroup` (normalised to Y = 1 per unit intensity, docs/README.md#spectral)."""
    return color.values(color_space) if isinstance(color_space, str) else color_space.emission(color)


def to_frame(matrix: np.ndarray, point=None, direction=None) -> np.ndarray:
    """Map a point (w = 1) or a unit direction (w = 0, renormalised) by a 4x4 matrix."""
    if point is not None:
        return matrix[:3, :3] @ np.asarray(point, dtype=np.float64) + matrix[:3, 3]
    d = matrix[:3, :3] @ np.asarray(direction, dtype=np.float64)
    length = float(np.linalg.norm(d))
    if not 0 < length < np.inf:  # a matrix that scales the direction to nothing (a zero scale) or without bound
        raise ValueError(f"a transform maps a direction to {short(d.tolist())}, which has none (a scale of 0?)")
    return d / length


def vec3(v) -> tuple[float, float, float]:
    return tuple(float(c) for c in v)
