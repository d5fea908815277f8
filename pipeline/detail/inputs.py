"""One object's surface stage: the inputs its material declares (in registry order), made once
per object, checked against its model, interpolation and colour space, and joined into one
GLSL function and one float64 pass over the record.

Each kind is a :class:`~pipeline.detail.kind.SurfaceInput` of
:data:`~pipeline.detail.registry.SURFACE_INPUTS`; the checks take the object's lighting model as
an argument (this package sits below :mod:`pipeline.lighting`, whose parameters take the
schema of :mod:`pipeline.detail.schema`).
"""
from __future__ import annotations

from dataclasses import dataclass

from pipeline.detail.kind import StagePoints, SurfaceInput, VertexData
from pipeline.detail.registry import SURFACE_INPUTS

#: The mesh point array that carries texture coordinates to the shader (float32, two components).
UV_ARRAY = "UV"


@dataclass(frozen=True, eq=False)
class SurfaceInputs:
    """The surface stage of one object: what fills or perturbs its record before the lights."""

    inputs: tuple[SurfaceInput, ...] = ()

    def __iter__(self):
        return iter(self.inputs)

    def get(self, field: str) -> SurfaceInput | None:
        """The input of material field ``field``, or None."""
        return next((i for i in self.inputs if i.field == field), None)

    @property
    def texture(self):
        """The :class:`~pipeline.detail.texture.TextureInput` that gives ``C_d``, or None (flat and
        Gouraud shading multiply its texel per fragment, spectral shading uplifts it)."""
        return self.get("texture")

    @property
    def empty(self) -> bool:
        return not self.inputs

    @property
    def needs_uv(self) -> bool:
        """Whether the stage reads texture coordinates."""
        return any("uv" in i.needs for i in self.inputs)

    @property
    def needs_frame(self) -> bool:
        """Whether the stage reads the mesh's ``∂p/∂u``, ``∂p/∂v``."""
        return any("frame" in i.needs for i in self.inputs)

    @property
    def vertex_data(self) -> tuple[VertexData, ...]:
        """The per-vertex data the stage hands the vertex shader."""
        return tuple(d for i in self.inputs for d in i.vertex_data)

    def check(self, model, material, interpolation: str, color_space: str, mapped_colors: bool = False) -> None:
        """Raise :class:`~pipeline.detail.kind.SurfaceInputError` naming the field when an object of
        ``model`` (a :class:`~pipeline.lighting.base.LightingModel`) shaded with ``interpolation`` in
        ``color_space`` cannot take an input (``mapped_colors``: its ``C_d`` comes from colours mapped
        from data)."""
        for i in self.inputs:
            i.check(model, material, interpolation, color_space, mapped_colors)

    def glsl(self, color_space: str) -> str:
        """The inputs' GLSL and ``void sp_surface_inputs(inout sp_ShadingPoint s, vec2 uv, vec3
        dpdu, vec3 dpdv)``, which runs their lines in order."""
        parts = [i.glsl(color_space) for i in self.inputs]
        body = "".join(lines for _, lines in parts)
        return "".join(code for code, _ in parts) + (
            "void sp_surface_inputs(inout sp_ShadingPoint s, vec2 uv, vec3 dpdu, vec3 dpdv) {\n" + body + "}\n")

    def tables(self, color_space: str) -> dict:
        """The float tables :meth:`glsl` reads, by sampler name."""
        return {name: table for i in self.inputs for name, table in i.tables(color_space).items()}

    def apply(self, s, color_space: str, at: StagePoints):
        """The float64 twin: the record ``s`` after every input, in order."""
        for i in self.inputs:
            s = i.apply(s, color_space, at)
        return s


def declared_inputs(material, override: SurfaceInput | None = None) -> SurfaceInputs:
    """The surface stage ``material`` declares, its images read; ``override``: an input in place
    of the material's own of that field (an actor's own texture, ``apply_material``)."""
    made = []
    for kind in SURFACE_INPUTS:
        if override is not None and override.field == kind.field:
            made.append(override)
        elif getattr(material, kind.field, None) is not None:
            made.append(kind.from_config(getattr(material, kind.field)))
    return SurfaceInputs(tuple(made))
