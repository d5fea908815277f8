"""shadepipe materials on actors of ordinary PyVista/VTK plotting code (SPEC §5)."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pyvista as pv
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkRenderingCore import VTK_SURFACE, vtkActor, vtkLight, vtkPolyDataMapper, vtkRenderer

from pipeline.config import load_config
from pipeline.errors import PipelineError, Problem
from pipeline.shaders.binding import ShaderBinding
from pipeline.scene import MaterialInputError, with_tangent_field
from pipeline.shaders.compose import TANGENT, compose


def apply_material(
    actor: vtkActor,
    material: dict,
    *,
    lights: list[dict] | None = None,
    ambient: dict | None = None,
    renderer: vtkRenderer | pv.Plotter | None = None,
    color_space: str = "linear",
    two_sided: bool = False,
    interpolation: str = "phong",
) -> ShaderBinding:
    """Shade ``actor`` with a shadepipe ``material`` (a pipeline file's ``material:`` mapping).

    An actor that shows scalars (``add_mesh(..., scalars=...)``) keeps its colours: the colours
    its own lookup table and range map become ``C_d``.

    ``lights`` and ``ambient`` are written as in a pipeline file; without ``lights`` the actor
    is lit by one camera-frame headlight. World-frame lights need ``renderer`` (a
    ``vtkRenderer`` or ``pyvista.Plotter``), whose camera moves them into view space every
    frame. ``interpolation`` is ``phong`` (per pixel) or ``gouraud`` (per vertex; the actor
    must be smooth-shaded, e.g. ``add_mesh(..., smooth_shading=True)``, for VTK to hand the
    vertex shader its normals). ``flat`` needs faces that carry their own normal and centroid,
    which only :class:`~pipeline.Scene` builds. Invalid values raise
    :class:`~pipeline.errors.PipelineError` naming the field.
    """
    _check_draws_surfaces(actor)
    if interpolation not in ("phong", "gouraud"):
        message = f"expected 'phong' or 'gouraud', got {interpolation!r} (flat shading needs a Scene's exploded faces)"
        raise PipelineError([Problem("apply_material", "interpolation", message)])
    spec: dict = {
        "objects": [{"source": {"primitive": "sphere"}, "material": material, "two_sided": two_sided}],
        "render": {"color_space": color_space},
    }
    if lights is not None:
        spec["lights"] = lights
    if ambient is not None:
        spec["ambient"] = ambient
    try:
        cfg = load_config(spec).config
    except PipelineError as exc:
        raise PipelineError([_rename(p) for p in exc.problems]) from None
    if isinstance(renderer, pv.Plotter):
        renderer = renderer.renderer
    if renderer is None and any(light.frame == "world" for light in cfg.lights):
        message = "world-frame lights need renderer= (the plotter or vtkRenderer that shows the actor)"
        raise PipelineError([Problem("apply_material", "lights", message)])
    obj = cfg.objects[0]
    amb = cfg.ambient.intensity * cfg.ambient.color.values(color_space)
    mapper = actor.GetMapper()
    shows_scalars = bool(mapper.GetScalarVisibility()) and _has_scalars(mapper)
    if shows_scalars and interpolation == "gouraud":
        mapper.SetInterpolateScalarsBeforeMapping(False)  # Gouraud maps at the vertices: VTK's vertex colours
    try:
        shader = compose(obj.material, cfg.lights, np.asarray(amb), two_sided, color_space, interpolation,
                         mapped_colors=shows_scalars)
    except ValueError as exc:  # e.g. a key-light model with lights=[]
        raise PipelineError([Problem("apply_material", "lights", str(exc))]) from None
    if shader.textures and renderer is None:
        raise PipelineError([Problem("apply_material", "renderer", f"{obj.material.model} needs renderer= to upload its table")])
    if TANGENT in shader.attributes:
        _add_tangent_field(actor, obj.material)
    if shader.attributes or shader.textures:
        _use_poly_data_mapper(actor)
    binding = ShaderBinding(actor, shader)
    if renderer is not None:
        _ensure_normals_passed(renderer)
        binding.attach(renderer)
    return binding


def _has_scalars(mapper) -> bool:
    """Whether the mapper colours its input by an array (PyVista's ``add_mesh(scalars=...)``)."""
    mapper.Update()
    data = mapper.GetInput()
    if data is None:
        return False
    if mapper.GetArrayName():
        return True
    return data.GetPointData().GetScalars() is not None or data.GetCellData().GetScalars() is not None


def _add_tangent_field(actor: vtkActor, material) -> None:
    """Compute the material's direction field as the ``Tangent`` point array of the actor's own mesh."""
    mapper = actor.GetMapper()
    mapper.Update()  # PyVista's mappers may read through a producer that has not run yet
    source = mapper.GetInput()
    mesh = pv.wrap(source)  # a shallow copy: arrays added to it do not reach ``source``
    if not isinstance(mesh, pv.PolyData):
        raise PipelineError([Problem("apply_material", "material", "a tangent field from the mesh needs a PolyData actor")])
    try:
        tangent = with_tangent_field(mesh, material).point_data["Tangent"]
    except MaterialInputError as exc:
        raise PipelineError([Problem("apply_material", f"material.{exc.field}", str(exc))]) from None
    array = numpy_to_vtk(np.ascontiguousarray(tangent, dtype=np.float32), deep=True)
    array.SetName("Tangent")
    source.GetPointData().AddArray(array)


def _use_poly_data_mapper(actor: vtkActor) -> None:
    """Vertex attributes and shader events need the ``vtkPolyDataMapper`` that draws: PyVista's
    ``vtkDataSetMapper`` makes one only at its first render (FACTS.md), so it is swapped for a
    ``vtkPolyDataMapper`` with the same settings and input."""
    mapper = actor.GetMapper()
    if isinstance(mapper, vtkPolyDataMapper):
        return
    mapper.Update()
    mesh = mapper.GetInput()
    if not isinstance(mesh, vtkPolyData):
        raise PipelineError([Problem("apply_material", "actor", "this material needs an actor showing a PolyData mesh")])
    poly_mapper = vtkPolyDataMapper()
    poly_mapper.ShallowCopy(mapper)
    poly_mapper.SetInputData(mesh)
    actor.SetMapper(poly_mapper)


def _check_draws_surfaces(actor: vtkActor) -> None:
    """Refuse an actor that draws lines or points: shader replacements go into every
    primitive's program (FACTS.md), and the lighting code needs the normals only faces have,
    so VTK would print its whole failed line shader and draw the lines unshaded."""
    if actor.GetProperty().GetRepresentation() != VTK_SURFACE:
        message = "shades surfaces only; this actor is drawn as wireframe or points (style='surface' is needed)"
        raise PipelineError([Problem("apply_material", "actor", message)])
    mapper = actor.GetMapper()
    if mapper is not None and mapper.GetInputAlgorithm() is not None:
        mapper.GetInputAlgorithm().Update()  # PyVista's mapper input is empty until its pipeline runs
    data = mapper.GetInput() if mapper is not None else None
    if isinstance(data, vtkPolyData):
        lines, verts = data.GetNumberOfLines(), data.GetNumberOfVerts()
        if lines or verts or not (data.GetNumberOfPolys() or data.GetNumberOfStrips()):
            message = (f"shades faces only; this actor's mesh has {data.GetNumberOfPolys() + data.GetNumberOfStrips()} "
                       f"faces, {lines} lines and {verts} vertices; give it a mesh of faces only")
            raise PipelineError([Problem("apply_material", "actor", message)])
    elif data is not None and data.GetNumberOfCells() and data.GetMaxSpatialDimension() < 2:
        raise PipelineError([Problem("apply_material", "actor", "shades faces only; this actor's dataset has only lines or points")])


def _ensure_normals_passed(renderer: vtkRenderer) -> None:
    """VTK hands normals to the fragment shader only when the renderer has a light on."""
    lights = renderer.GetLights()
    if not any(lights.GetItemAsObject(i).GetSwitch() for i in range(lights.GetNumberOfItems())):
        light = vtkLight()
        light.SetLightTypeToHeadlight()
        light.SetIntensity(0.0)
        renderer.AddLight(light)


def _rename(problem):
    path = problem.path.replace("objects[0].material", "material", 1).replace("render.color_space", "color_space", 1)
    path = path.replace("objects[0].two_sided", "two_sided", 1)
    return replace(problem, source="apply_material", path=path, line=None)
