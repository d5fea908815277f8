"""What the composer hands the binding: one object's GLSL by stage and place, its uniforms, and
the mesh arrays and tables it reads."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from pipeline.lighting.base import ShaderTexture
from pipeline.lighting.frame import FRAME_AXES
from pipeline.lights import Light
from pipeline.lights.base import to_frame, vec3


@dataclass(frozen=True)
class VertexAttribute:
    """A per-point array of the mesh handed to the vertex shader as ``in vec3 <glsl_name>``."""

    glsl_name: str
    array: str  # the mesh's point-data array
    components: int = 3  # declared as vec<components>


#: Each exploded face's centroid at its three corners, for flat shading (filters.explode_faces).
CENTROID = VertexAttribute("sp_centroidMC", "Centroid")
#: The model's direction field per point, in model coordinates (filters.texture_tangents, filters.curvature).
TANGENT = VertexAttribute("sp_tangentMC", "Tangent")
#: Texture coordinates (u, v) per point, for the surface stage (pipeline.detail.inputs.UV_ARRAY).
UV = VertexAttribute("sp_uvMC", "UV", 2)
#: The surface's derivatives by the texture coordinates, the frame of normal and bump maps (filters.texture_derivatives).
DPDU = VertexAttribute("sp_dpduMC", "dPdu")
DPDV = VertexAttribute("sp_dpdvMC", "dPdv")


@dataclass(frozen=True)
class ComposedShader:
    """GLSL for one object (by stage and place), the values of its uniforms, and what else it reads."""

    fragment_dec: str  # after the fragment shader's //VTK::Light::Dec
    fragment_impl: str  # replaces //VTK::Light::Impl
    vertex_dec: str = ""  # after the vertex shader's //VTK::Light::Dec
    vertex_impl: str = ""  # after //VTK::CustomEnd::Impl
    geometry_dec: str = ""  # after the geometry shader's //VTK::Light::Dec (show_edges: VTK's edge shader)
    geometry_impl: str = ""  # after its //VTK::Light::Impl, per emitted vertex i
    shading_stage: str = "fragment"  # where sp_shade runs, hence which custom uniforms hold the values
    uniforms: dict = field(default_factory=dict)  # camera-independent sp_* values
    lights: tuple[Light, ...] = ()  # the lights handed to the model, in uniform index order
    attributes: tuple[VertexAttribute, ...] = ()  # mesh arrays the vertex shader reads
    textures: tuple[ShaderTexture, ...] = ()  # float tables, bound by the installer
    tangent_vector: tuple[float, float, float] | None = None  # a constant direction field, world frame
    frame_axes: bool = False  # the shading frame's fallback reads the object's axes in view space
    mapped_colors: str | None = None  # "vertex" or "fragment": where s.Cd reads VTK's mapped colours
    fragment_extensions: tuple[str, ...] = ()  # GLSL extensions the fragment shader requires
    edges: bool = False  # mixes in the actor's own edges (show_edges), whose uniforms VTK declares only then
    vtk_texture_off: bool = False  # the actor's own texture is read by the surface stage: VTK's multiply dropped

    def view_uniforms(self, view: np.ndarray, parallel: bool, model: np.ndarray | None = None) -> dict:
        """Camera-dependent values: light positions and directions in view space, a constant
        direction field through the actor's ``model`` matrix too, and (when shading per vertex)
        whether the projection is parallel: VTK tells only the fragment stage."""
        values: dict = {"sp_parallel": int(parallel)} if self.shading_stage == "vertex" else {}
        for i, light in enumerate(self.lights):
            values |= light.view_uniforms(i, view)
        to_view = view if model is None else view @ model
        if self.tangent_vector is not None:
            values["sp_tangent"] = vec3(to_frame(to_view, direction=self.tangent_vector))
        if self.frame_axes:
            values |= {name: vec3(to_frame(to_view, direction=axis)) for name, axis in zip(FRAME_AXES, np.eye(3))}
        return values

    @property
    def fragment_system_dec(self) -> str:
        """The fragment shader's ``#extension`` lines (after VTK's ``#version`` line)."""
        return "".join(f"#extension {name} : require\n" for name in self.fragment_extensions)

    @property
    def source(self) -> str:
        """All parts, labelled, for inspection and tests."""
        parts = [("fragment //VTK::System::Dec", self.fragment_system_dec),
                 ("vertex //VTK::Light::Dec", self.vertex_dec), ("vertex //VTK::CustomEnd::Impl", self.vertex_impl),
                 ("geometry //VTK::Light::Dec", self.geometry_dec), ("geometry //VTK::Light::Impl", self.geometry_impl),
                 ("fragment //VTK::Light::Dec", self.fragment_dec), ("fragment //VTK::Light::Impl", self.fragment_impl)]
        return "".join(f"// --- {where} ---\n{text}" for where, text in parts if text)
