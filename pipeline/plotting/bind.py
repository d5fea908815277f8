"""Binding a composed shader to a PyVista/VTK actor: the vertex arrays it reads (tangents, texture
coordinates, point normals), the mapper and property settings it needs, and the record of each
change, :class:`AppliedMaterial`, whose :meth:`~AppliedMaterial.undo` gives the actor back."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pyvista as pv
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkRenderingCore import vtkActor, vtkLight, vtkMapper, vtkRenderer

from pipeline.plotting.actor_texture import add_uv_array
from pipeline.plotting.actors import ADDED_NORMALS, add_point_normals, mesh_of, set_per_vertex_interpolation, use_poly_data_mapper
from pipeline.plotting.arguments import argument_error
from pipeline.plotting.shading import ActorShading
from pipeline.scene.mesh import MaterialInputError, with_tangent_field
from pipeline.shaders.binding import FEATURE, ShaderBinding
from pipeline.shaders.composed import CENTROID, TANGENT, UV, ComposedShader


@dataclass
class AppliedMaterial:
    """What :func:`~pipeline.plotting.material.apply_material` changed on an actor, so that
    :meth:`undo` can give it back."""

    binding: ShaderBinding
    renderer: vtkRenderer | None = None
    mapper: vtkMapper | None = None  # the actor's own mapper, when it was swapped
    tangent_source: vtkPolyData | None = None  # the mesh a Tangent array was added to
    uv_source: vtkPolyData | None = None  # the mesh a UV array was added to (the actor's own texture)
    added_lights: list[vtkLight] = field(default_factory=list)  # zero-intensity lights that keep normals flowing
    added_actors: list[vtkActor] = field(default_factory=list)  # edge lines drawn for the actor
    shown: bool = False  # the renderer has drawn the actor (a later render without it removes the material)
    interpolated_scalars: bool = False  # the mapper interpolated scalars before mapping (Gouraud turned it off)
    vtk_interpolation: int | None = None  # the property's own interpolation (VTK_FLAT, ...), set back on removal
    normals_source: vtkPolyData | None = None  # the mesh point normals were added to (Gouraud on a mesh without)

    @classmethod
    def bind(cls, shading: ActorShading, shader: ComposedShader, renderer: vtkRenderer | None) -> AppliedMaterial:
        """Give ``shading.actor`` what ``shader`` reads and install it; the record is kept on the
        actor (:func:`applied_to`). :class:`~pipeline.errors.PipelineError` leaves the actor as it was."""
        actor = shading.actor
        if shading.interpolation == "flat" and not mesh_of(actor).GetPointData().HasArray(CENTROID.array):
            message = "flat shading needs exploded faces: filters.explode_faces(mesh), or pipeline.add_mesh(..., interpolation='flat')"
            raise argument_error("interpolation", message)
        tangent_source = _add_tangent_field(actor, shading.settings.material) if TANGENT in shader.attributes else None
        try:
            uv_source = add_uv_array(actor) if UV in shader.attributes else None
        except ValueError as exc:
            raise argument_error("actor", str(exc)) from None
        own_mapper = use_poly_data_mapper(actor) if shader.attributes or shader.textures else None
        try:
            binding = ShaderBinding(actor, shader)
        except ValueError as exc:  # PyVista: another feature already replaces one of shadepipe's tags
            actor.clear_shader_replacements(_feature_name=FEATURE)
            if own_mapper is not None:
                actor.SetMapper(own_mapper)
            if tangent_source is not None:
                tangent_source.GetPointData().RemoveArray(TANGENT.array)
            if uv_source is not None:
                uv_source.GetPointData().RemoveArray(UV.array)
            raise argument_error("actor", str(exc)) from None
        applied = cls(binding, renderer, own_mapper, tangent_source, uv_source)
        applied._set_vertex_stage(shading, shader)
        actor._shadepipe = applied
        return applied

    def _set_vertex_stage(self, shading: ActorShading, shader: ComposedShader) -> None:
        actor = shading.actor
        vertex_normals = shading.interpolation != "phong" or shading.interpolation_space == "screen"  # read in the vertex shader
        # which VTK hands normals only when the property is not flat; with cell colours VTK's flat
        # program already carries them, and a Gouraud one would drop its per-cell colour declaration
        if vertex_normals and shading.cell_array is None:
            self.vtk_interpolation = set_per_vertex_interpolation(actor)
        if vertex_normals and shading.interpolation != "flat" and add_point_normals(mesh_of(actor)):
            self.normals_source = mesh_of(actor)
        mapper = actor.GetMapper()
        if shader.mapped_colors == "vertex" and mapper.GetInterpolateScalarsBeforeMapping():
            mapper.SetInterpolateScalarsBeforeMapping(False)  # the vertex stage shades: VTK's vertex colours
            self.interpolated_scalars = True

    def undo(self) -> None:
        """VTK's own lighting (and mapper) again, without what shadepipe added for the actor."""
        binding = self.binding
        actor = binding.actor
        binding.detach()
        binding.remove_replacements()
        if self.mapper is not None:
            actor.SetMapper(self.mapper)
        else:
            for attribute in binding.shader.attributes:
                actor.GetMapper().RemoveVertexAttributeMapping(attribute.glsl_name)
        if self.tangent_source is not None:
            self.tangent_source.GetPointData().RemoveArray(TANGENT.array)
        if self.uv_source is not None:
            self.uv_source.GetPointData().RemoveArray(UV.array)
        if self.interpolated_scalars:
            actor.GetMapper().SetInterpolateScalarsBeforeMapping(True)
        if self.vtk_interpolation is not None:
            actor.GetProperty().SetInterpolation(self.vtk_interpolation)
        if self.normals_source is not None:
            self.normals_source.GetPointData().RemoveArray(ADDED_NORMALS)
            self.normals_source.Modified()
        for light in self.added_lights:
            self.renderer.RemoveLight(light)
        for line in self.added_actors:
            self.renderer.RemoveActor(line)
        del actor._shadepipe


def applied_to(actor: vtkActor) -> AppliedMaterial | None:
    """The material applied to ``actor``, None when it has none."""
    return getattr(actor, "_shadepipe", None)


def _add_tangent_field(actor: vtkActor, material) -> vtkPolyData:
    """Compute the material's direction field as the ``Tangent`` point array of the actor's own
    mesh; returns that mesh."""
    source = mesh_of(actor)
    mesh = pv.wrap(source)  # a shallow copy: arrays added to it do not reach ``source``
    if not isinstance(mesh, pv.PolyData):
        raise argument_error("material", "a tangent field from the mesh needs a PolyData actor")
    try:
        tangent = with_tangent_field(mesh, material).point_data[TANGENT.array]
    except MaterialInputError as exc:
        raise argument_error(f"material.{exc.field}", str(exc)) from None
    array = numpy_to_vtk(np.ascontiguousarray(tangent, dtype=np.float32), deep=True)
    array.SetName(TANGENT.array)
    source.GetPointData().AddArray(array)
    return source
