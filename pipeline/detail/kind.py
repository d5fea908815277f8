"""The protocol of a surface input: everything the rest of the code asks of one kind (texture,
normal map, bump, ...), so that a new kind is one module and one line of
:data:`pipeline.detail.registry.SURFACE_INPUTS`.

A kind is a class: its class attributes say what it is (its material field and schema, what it
reads), an instance is one object's input, made once from the validated field
(:meth:`SurfaceInput.from_config`) and asked for its GLSL, its tables and its float64 twin.
The GLSL runs in ``void sp_surface_inputs(inout sp_ShadingPoint s, vec2 uv, vec3 dpdu, vec3
dpdv)`` on the record after the geometry and before any light, in registry order; the twin does
the same to the float64 record (:class:`pipeline.lighting.shading_point.ShadingPoint`, whose
members ``Cd`` and ``n`` it replaces).
"""
from __future__ import annotations

import dataclasses
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from pipeline.values.fields import StrictModel


class SurfaceInputError(ValueError):
    """A surface input the object cannot have; ``field`` is its path under ``material``."""

    def __init__(self, field: str, message: str):
        self.field = field
        super().__init__(message)


@dataclass(frozen=True)
class VertexData:
    """Per-vertex data a kind computes on the CPU (:meth:`SurfaceInput.point_arrays`), stored as the
    mesh's point array ``array`` and handed to the vertex shader as an attribute; the fragment
    stage reads it, interpolated, as ``vec3 <glsl_name>`` (unused components zero), the float64
    twin as ``at.vertex[array]`` ``(N, components)``."""

    array: str
    glsl_name: str
    components: int = 3


@dataclass
class StagePoints:
    """What the float64 twin reads at the points besides the record: texture coordinates ``uv``
    ``(N, 2)``, the lookup's per-pixel ``steps`` (mipmap), the ``frame`` ``(∂p/∂u, ∂p/∂v)`` and
    per-vertex data interpolated there, by array name."""

    uv: np.ndarray | None = None
    steps: tuple[np.ndarray, np.ndarray] | None = None
    frame: tuple[np.ndarray, np.ndarray] | None = None
    vertex: dict[str, np.ndarray] = dataclasses.field(default_factory=dict)


class SurfaceInput(ABC):
    """One kind of surface input; subclasses are registered in :mod:`pipeline.detail.registry`."""

    #: The material field that declares it (``material.<field>``) and that field's schema.
    field: ClassVar[str]
    Config: ClassVar[type[StrictModel]]
    description: ClassVar[str]
    #: What it reads besides the record: ``uv`` (texture coordinates), ``frame`` (the surface's
    #: derivatives by them, for normal and bump maps).
    needs: ClassVar[frozenset[str]] = frozenset({"uv"})
    #: Per-vertex data of its own, which the CPU computes and hands the shader.
    vertex_data: ClassVar[tuple[VertexData, ...]] = ()
    #: The record members it replaces (``n``), rather than scales; two kinds that replace the
    #: same member exclude each other.
    replaces: ClassVar[frozenset[str]] = frozenset()
    #: The fields of :attr:`Config` that name files it reads (no output may replace them).
    file_fields: ClassVar[tuple[str, ...]] = ("file",)

    @classmethod
    @abstractmethod
    def from_config(cls, config: StrictModel) -> SurfaceInput:
        """The input of one object from its validated field (images read here, once)."""

    @classmethod
    def files(cls, value: Any) -> list[str]:
        """The files ``value`` (the field as written, a mapping, or validated) names, as written."""
        get = value.get if isinstance(value, dict) else lambda name: getattr(value, name, None)
        return [f for f in map(get, cls.file_fields) if isinstance(f, str)]

    @classmethod
    def material_defaults(cls, value: dict, fields: dict) -> dict:
        """The material mapping as written, before validation, with the defaults this input
        changes (``fields``: the material's schema fields)."""
        return value

    def check(self, model, material, interpolation: str, color_space: str, mapped_colors: bool) -> None:
        """Raise :class:`SurfaceInputError` when an object of ``model`` (a
        :class:`~pipeline.lighting.base.LightingModel`) with ``material``, shaded with
        ``interpolation`` in ``color_space``, cannot take this input (``mapped_colors``: its
        ``C_d`` comes from colours mapped from data). By default only per-fragment shading can."""
        if interpolation != "phong":
            raise SurfaceInputError(self.field, f"a {self.field} is evaluated per pixel: use interpolation: phong, "
                                    f"not {interpolation}")

    def point_arrays(self, mesh) -> dict[str, np.ndarray]:
        """The values of :attr:`vertex_data` on ``mesh`` (a ``pyvista.PolyData``), by array name."""
        return {}

    @abstractmethod
    def glsl(self, color_space: str) -> tuple[str, str]:
        """Its GLSL: functions and constants (fragment stage), and the lines it adds to
        ``sp_surface_inputs``."""

    def tables(self, color_space: str) -> dict[str, np.ndarray]:
        """The float tables its GLSL reads (``uniform sampler2D <name>``, ``texelFetch``):
        ``(rows, columns, 3)`` float32, by sampler name."""
        return {}

    @abstractmethod
    def apply(self, s, color_space: str, at: StagePoints):
        """The float64 twin: the record ``s`` after this input."""
