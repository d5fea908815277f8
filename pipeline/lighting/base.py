"""What every lighting model provides: validated parameters, GLSL, and a float64 reference.

A model is one small unit (STYLE.md, after Mitsuba's BSDF plugins). The shader composer
(:mod:`pipeline.shaders.compose`) calls it through this interface:

- ``glsl(params, ambient_on)`` returns GLSL that defines
  ``vec3 sp_base(vec3 n, vec3 v)`` (light-independent part: ambient, or the unlit colour) and,
  when ``uses_lights``, ``vec3 sp_light(vec3 n, vec3 l, vec3 v, vec3 E)`` (the contribution of
  one light of irradiance colour ``E`` arriving from unit direction ``l``). Only the terms the
  parameters make non-zero are emitted (``ambient_on`` is False when the scene's ambient
  light is black, so no ambient code is emitted either).
- ``uniforms(params, color_space)`` gives the values of the ``sp_*`` uniforms that GLSL reads.
- ``reference_base`` / ``reference_light`` are the same formulas in float64 NumPy over arrays
  of unit vectors of shape ``(N, 3)``.

All vectors are unit length, in one common frame: ``n`` the surface normal, ``l`` towards the
light, ``v`` towards the viewer (SPEC §2).
"""
from __future__ import annotations

from abc import ABC, abstractmethod
from typing import ClassVar

import numpy as np

from pipeline.config.types import StrictModel

UniformValue = float | int | tuple[float, float, float]


class LightingModel(ABC):
    """One lighting model; subclasses are stateless singletons registered by ``name``."""

    name: ClassVar[str]
    Params: ClassVar[type[StrictModel]]
    #: False for models that ignore lights entirely (unlit).
    uses_lights: ClassVar[bool] = True

    @abstractmethod
    def glsl(self, params, ambient_on: bool) -> str:
        """GLSL defining ``sp_base`` and (if ``uses_lights``) ``sp_light``."""

    @abstractmethod
    def uniforms(self, params, color_space: str) -> dict[str, UniformValue]:
        """Values of the ``sp_*`` material uniforms that :meth:`glsl` reads."""

    @abstractmethod
    def reference_base(self, params, color_space: str, ambient: np.ndarray, n: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Float64 light-independent term, ``(N, 3)``; ``ambient`` is the scene's ambient colour × intensity."""

    def reference_light(self, params, color_space: str, n: np.ndarray, l: np.ndarray, v: np.ndarray, E: np.ndarray) -> np.ndarray:
        """Float64 contribution of one light, ``(N, 3)``."""
        raise NotImplementedError(f"{self.name} does not use lights")


def dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise dot product of ``(N, 3)`` arrays, shape ``(N, 1)``."""
    return np.einsum("ij,ij->i", a, b)[:, None]
