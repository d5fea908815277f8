"""What every lighting model provides, and what it declares it needs.

A model is one small unit (STYLE.md, after Mitsuba's BSDF plugins): validated parameters,
GLSL, and the float64 NumPy reference of the same formula, side by side. The shader composer
(:mod:`pipeline.shaders.compose`) owns the loop over lights; a model only says what one
surface point and one light sample give:

- ``glsl(params, ambient_on)`` defines ``vec3 sp_base(sp_Surface s)`` when :meth:`has_base`
  (the light-independent part: ambient, or the unlit colour) and, unless ``lights`` is
  ``"none"``, ``vec3 sp_light(sp_Surface s, sp_LightSample L)``: what one light adds; or,
  for a model whose light adds ``E · Σ_k colour_k · weight_k`` (:meth:`light_terms`), the
  weight functions, which the composer sums over the lights before the colours multiply.
- ``reference_base`` / ``reference_light`` are the same two functions over
  :class:`~pipeline.lighting.surface.Surface` and :class:`~pipeline.lighting.surface.LightSample`
  arrays; the reference renderer sums them light by light (the shader's per-term sums of
  :meth:`light_terms` are the same sum, re-associated).
- ``lights`` says which samples the composer hands over: every linked light (``"each"``),
  the object's key light alone (``"key"``, Gooch), or none (``"none"``, unlit).
- :meth:`needs` names the optional surface members read (``color``, ``tangent``),
  :meth:`tangent` where the direction field comes from, :meth:`textures` the float tables
  read; nothing undeclared is emitted.

All vectors are unit length, in one common frame: ``n`` the surface normal, ``l`` towards the
light, ``v`` towards the viewer (SPEC §2).
"""
from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import ClassVar, Literal

import numpy as np

from pipeline.values.fields import StrictModel
from pipeline.lighting.surface import LightSample, Surface

UniformValue = float | int | tuple[float, float, float] | list[float]  # a list is a float array


@dataclass(frozen=True)
class TangentField:
    """Where a model's direction field comes from: a constant ``vector`` (object frame), the
    direction in which texture coordinate ``u`` or ``v`` grows, or a principal curvature direction."""

    kind: Literal["vector", "u", "v", "curvature_max", "curvature_min"]
    vector: tuple[float, float, float] | None = None


@dataclass(frozen=True, eq=False)
class ShaderTexture:
    """A float table a model reads with ``texelFetch`` from ``uniform sampler2D <name>``."""

    name: str
    data: np.ndarray  # (rows, columns, 3) float32


class LightingModel(ABC):
    """One lighting model; subclasses are stateless singletons registered by ``name``."""

    name: ClassVar[str]
    Params: ClassVar[type[StrictModel]]
    lights: ClassVar[Literal["each", "key", "none"]] = "each"
    #: The interpolations under which the model can be evaluated.
    interpolations: ClassVar[tuple[str, ...]] = ("flat", "gouraud", "phong")
    #: Whether the GLSL reads RGB values from its tables, passing them through
    #: ``vec3 sp_uplift(vec3)`` (the identity in RGB; to three bands in a spectral render).
    rgb_tables: ClassVar[bool] = False

    def needs(self, params) -> frozenset[str]:
        """Optional surface members read by the GLSL and the reference (``color``, ``tangent``)."""
        return frozenset({"color"})

    def tangent(self, params) -> TangentField | None:
        """The direction field ``s.t``, when :meth:`needs` has ``tangent``."""
        return None

    def textures(self, params) -> tuple[ShaderTexture, ...]:
        return ()

    def diffuse_color(self, params):
        """The :class:`~pipeline.values.colors.Color` that fills ``s.Cd``."""
        return params.color

    def reads_ambient(self, params, ambient_on: bool) -> bool:
        """Whether ``sp_base`` reads the scene's ambient light ``sp_ambient``."""
        return False

    def has_base(self, params, ambient_on: bool) -> bool:
        """Whether ``sp_base`` is non-zero (and so emitted) for these parameters."""
        return self.reads_ambient(params, ambient_on)

    def light_terms(self, params) -> tuple[tuple[str, str], ...]:
        """``(colour, weight)`` pairs when what one light adds is ``E · Σ colour · weight(s, L)``:
        GLSL colour expressions that no light changes (``sp_kd * s.Cd``) and the names of the
        ``float weight(sp_Surface s, sp_LightSample L)`` functions that :meth:`glsl` then
        defines in place of ``sp_light``. The composer sums ``E · weight`` over the lights and
        multiplies each sum by its colour once, as VTK's own lighting does. Empty (the
        default) for a model that defines ``sp_light``."""
        return ()

    @abstractmethod
    def glsl(self, params, ambient_on: bool) -> str:
        """GLSL defining ``sp_base`` (if :meth:`has_base`) and, unless ``lights == "none"``,
        ``sp_light`` or the weights :meth:`light_terms` names."""

    @abstractmethod
    def uniforms(self, params, color_space) -> dict[str, UniformValue]:
        """Values of the ``sp_*`` material uniforms that :meth:`glsl` reads. ``color_space`` is
        ``linear``, ``display`` or a spectral :class:`~pipeline.values.spectra.BandGroup`, in which
        colours are three bands (``Color.values`` and ``colors.shading_triple`` give them)."""

    def reference_base(self, params, color_space: str, ambient: np.ndarray, s: Surface) -> np.ndarray:
        """Float64 light-independent term, ``(N, 3)``; ``ambient`` is the scene's ambient colour × intensity."""
        return np.zeros_like(s.n)

    def reference_light(self, params, color_space: str, s: Surface, L: LightSample) -> np.ndarray:
        """Float64 contribution of one light sample, ``(N, 3)``."""
        raise NotImplementedError(f"{self.name} does not use lights")
