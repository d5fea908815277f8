"""The contract between a lighting model and the shader composer, written down once.

A model is one small unit (after Mitsuba's BSDF plugins): validated parameters,
GLSL, and the float64 NumPy reference of the same formula, side by side. The composer
(:mod:`pipeline.shaders.compose`) owns the loop over lights and every other line of the
shader; for one material, a model hands it a :class:`ModelShader`: its GLSL, the uniforms that
GLSL declares (with their values), and the names it reads from the composer
(:data:`COMPOSER_NAMES`). ``tests/test_model_contract.py`` checks, for every registered model
and light type, that each declared uniform is read and set and that nothing undeclared is.

What a model's GLSL defines:

- ``vec3 sp_base(sp_ShadingPoint s)`` when :attr:`ModelShader.base`: the light-independent part
  (ambient, or the unlit colour);
- unless the model takes no lights (``lights == "none"``), what one light sample adds: either
  ``vec3 sp_light(sp_ShadingPoint s, sp_LightSample L)``, or, for a model whose light adds
  ``E · Σ_k colour_k · weight_k`` (:attr:`ModelShader.terms`), the ``float`` weight functions,
  which the composer sums over the lights before the colours multiply (as VTK sums its own).

``reference_base`` / ``reference_light`` are the same two functions over
:class:`~pipeline.lighting.shading_point.ShadingPoint` and :class:`~pipeline.lighting.shading_point.LightSample`
arrays; the reference renderer sums them light by light (the shader's per-term sums are the
same sum, re-associated). ``lights`` says which samples the model is handed: every linked
light (``"each"``), the object's key light alone (``"key"``, Gooch), or none (``"none"``,
unlit). :meth:`LightingModel.needs` names the optional surface members read (``color``,
``tangent``) and :meth:`LightingModel.tangent` where the direction field comes from.

All vectors are unit length, in one common frame: ``n`` the surface normal, ``l`` towards the
light, ``v`` towards the viewer (docs/README.md).
"""
from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from typing import Callable, ClassVar, Literal

import numpy as np

from pipeline.lighting.shading_point import LightSample, ShadingPoint
from pipeline.values.fields import StrictModel

UniformValue = float | int | tuple[float, float, float] | list[float]  # a list is a float array


#: What the composer gives every model's and light's GLSL, by name: a unit reads only those it
#: lists in ``reads``, and the composer emits only what some unit of the shader reads.
COMPOSER_NAMES = {
    "sp_ambient": "uniform vec3: the scene's ambient colour × intensity (in the shading colour space)",
    "sp_pow": "float sp_pow(float x, float p): pow with 0^0 = 1 and 0^p = 0 (GLSL leaves pow(0, p) undefined)",
    "sp_unit": "vec3 sp_unit(vec3 a): a unit length, or zero for a zero vector",
    "sp_uplift": "vec3 sp_uplift(vec3 c): an RGB table value in the shading colour space (identity in RGB)",
}


@dataclass(frozen=True)
class TangentField:
    """Where a model's direction field comes from: a constant ``vector`` (object frame), the
    direction in which texture coordinate ``u`` or ``v`` grows, or a principal curvature
    direction; ``param`` is the material field that chose it (for error messages)."""

    kind: Literal["vector", "u", "v", "curvature_max", "curvature_min"]
    vector: tuple[float, float, float] | None = None
    param: str = "tangent"
    #: ``weight(point_data) -> (N,)``: a factor in [0, 1] the mesh's field is scaled by (its
    #: length then says how well defined the direction is; the shading point's ``tw``).
    weight: Callable | None = None


@dataclass(frozen=True, eq=False)
class ShaderTexture:
    """A float table a model reads with ``texelFetch`` from ``uniform sampler2D <name>``."""

    name: str
    data: np.ndarray  # (rows, columns, 3) float32


@dataclass(frozen=True)
class ModelShader:
    """What a model gives the composer for one material in one colour space."""

    glsl: str  #: defines sp_base (if ``base``) and sp_light, or the weight functions ``terms`` names
    uniforms: dict[str, UniformValue] = field(default_factory=dict)  #: the material uniforms the GLSL declares, with values
    reads: frozenset[str] = frozenset()  #: names of :data:`COMPOSER_NAMES` the GLSL uses
    base: bool = False  #: the GLSL defines ``vec3 sp_base(sp_ShadingPoint s)``
    #: ``(colour, weight)`` pairs when one light adds ``E · Σ colour · weight(s, L)``: GLSL colour
    #: expressions that no light changes (``sp_kd * s.Cd``) and the names of the ``float
    #: weight(sp_ShadingPoint s, sp_LightSample L)`` functions defined in place of ``sp_light``.
    terms: tuple[tuple[str, str], ...] = ()
    textures: tuple[ShaderTexture, ...] = ()  #: float tables the GLSL reads


class LightingModel(ABC):
    """One lighting model; subclasses are stateless singletons registered by ``name``."""

    name: ClassVar[str]
    Params: ClassVar[type[StrictModel]]
    lights: ClassVar[Literal["each", "key", "none"]] = "each"
    #: The interpolations under which the model can be evaluated.
    interpolations: ClassVar[tuple[str, ...]] = ("flat", "gouraud", "phong")
    #: Whether objects of this model draw silhouette and crease edges unless ``edges:`` says
    #: otherwise (technical illustration's outlines).
    outlines: ClassVar[bool] = False

    def needs(self, params) -> frozenset[str]:
        """Optional surface members read by the GLSL and the reference (``color``, ``tangent``)."""
        return frozenset({"color"})

    def tangent(self, params) -> TangentField | None:
        """The direction field ``s.t``, when :meth:`needs` has ``tangent``."""
        return None

    def color_affine(self, params, color_space) -> bool:
        """Whether ``R`` is, channel by channel, ``a + b·C_d`` (with ``a``, ``b`` free of ``C_d``):
        then a colour shaded per vertex or face with the material's ``C_d``, times a texel per
        fragment, is the texel's ``C_d`` shaded (flat and Gouraud textures, docs/README.md#textures)."""
        return True

    def diffuse_color(self, params):
        """The :class:`~pipeline.values.colors.Color` (or colormap) that fills ``s.Cd``."""
        return params.color

    @abstractmethod
    def shader(self, params, color_space, ambient_on: bool) -> ModelShader:
        """The model's GLSL unit for ``params``. ``color_space`` is ``linear``, ``display`` or a
        spectral :class:`~pipeline.values.spectra.BandGroup`, in which colours are three bands
        (``Color.values`` and ``colors.shading_triple`` give them); ``ambient_on``: whether the
        scene's ambient light is non-zero. The GLSL must not depend on ``color_space``."""

    def reference_base(self, params, color_space: str, ambient: np.ndarray, s: ShadingPoint) -> np.ndarray:
        """Float64 light-independent term, ``(N, 3)``; ``ambient`` is the scene's ambient colour × intensity."""
        return np.zeros_like(s.n)

    def reference_light(self, params, color_space: str, s: ShadingPoint, L: LightSample) -> np.ndarray:
        """Float64 contribution of one light sample, ``(N, 3)``."""
        raise NotImplementedError(f"{self.name} does not use lights")
