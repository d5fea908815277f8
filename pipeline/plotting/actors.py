"""What :mod:`pipeline.plotting.material` asks of a PyVista/VTK actor and its renderer: which
colours it maps, the mesh it draws, the mapper that draws it, the normals and the light VTK
needs to hand the shaders a normal."""
from __future__ import annotations

import warnings

import numpy as np
import pyvista as pv
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkRenderingOpenGL2 import vtkShadowMapPass
from vtkmodules.vtkRenderingCore import (
    VTK_FLAT,
    VTK_GOURAUD,
    VTK_SCALAR_MODE_DEFAULT,
    VTK_SCALAR_MODE_USE_CELL_DATA,
    VTK_SCALAR_MODE_USE_CELL_FIELD_DATA,
    vtkActor,
    vtkLight,
    vtkMapper,
    vtkPolyDataMapper,
    vtkRenderer,
)

from pipeline.errors import PipelineError, Problem
from pipeline.scene.sources import SourceError, check_points
from pipeline.shaders.binding import actor_label


def has_scalars(mapper) -> bool:
    """Whether the mapper colours its input by an array (PyVista's ``add_mesh(scalars=...)``)."""
    mapper.Update()
    data = mapper.GetInput()
    if data is None:
        return False
    if mapper.GetArrayName():
        return True
    return data.GetPointData().GetScalars() is not None or data.GetCellData().GetScalars() is not None

def cell_scalars(mapper) -> str | None:
    """The name of the cell array a mapper colours by, or None when it colours by point data
    (VTK's default mode takes point scalars first, then cell scalars)."""
    data = mapper.GetInput()
    mode = mapper.GetScalarMode()
    if mode in (VTK_SCALAR_MODE_USE_CELL_DATA, VTK_SCALAR_MODE_USE_CELL_FIELD_DATA):
        array = data.GetCellData().GetScalars() if mode == VTK_SCALAR_MODE_USE_CELL_DATA else None
        return array.GetName() if array is not None else mapper.GetArrayName() or "cell scalars"
    if mode == VTK_SCALAR_MODE_DEFAULT and data.GetPointData().GetScalars() is None and data.GetCellData().GetScalars() is not None:
        return data.GetCellData().GetScalars().GetName() or "cell scalars"
    return None

def mesh_of(actor: vtkActor):
    mapper = actor.GetMapper()
    mapper.Update()  # PyVista's mappers may read through a producer that has not run yet
    return mapper.GetInput()

def use_poly_data_mapper(actor: vtkActor) -> vtkMapper | None:
    """Vertex attributes and shader events need the ``vtkPolyDataMapper`` that draws: PyVista's
    ``vtkDataSetMapper`` makes one only at its first render, so it is swapped for a
    ``vtkPolyDataMapper`` with the same settings and input. Returns the swapped-out mapper."""
    mapper = actor.GetMapper()
    if isinstance(mapper, vtkPolyDataMapper):
        return None
    mesh = mesh_of(actor)
    if not isinstance(mesh, vtkPolyData):
        raise PipelineError([Problem("apply_material", "actor", "this material needs an actor showing a PolyData mesh")])
    poly_mapper = vtkPolyDataMapper()
    poly_mapper.ShallowCopy(mapper)
    poly_mapper.SetInputData(mesh)
    actor.SetMapper(poly_mapper)
    return mapper

def check_actor(actor: vtkActor) -> None:
    """Refuse anything but an actor with a mapper (a mesh, None, a scalar bar, a volume): it draws
    no surface, points or lines (what it draws: :func:`pipeline.plotting.impostors.drawn_impostor`)."""
    if not isinstance(actor, vtkActor):
        what = "a mesh, not an actor: use pipeline.add_mesh(plotter, mesh, material)" if isinstance(actor, vtkDataObject) \
            else f"{'None' if actor is None else 'a ' + type(actor).__name__}, which draws no surface"
        raise PipelineError([Problem("apply_material", "actor", f"expected the actor plotter.add_mesh returns; got {what}")])
    if actor.GetMapper() is None:
        raise PipelineError([Problem("apply_material", "actor", "the actor has no mapper: it draws no surface")])


def check_actor_points(actor: vtkActor, impostor: str | None) -> None:
    """Refuse an actor's points as a pipeline file's mesh is refused (non-finite, or too small to
    draw: VTK would draw a blank picture); points drawn as spheres (``impostor``) need no extent."""
    mapper = actor.GetMapper()
    if mapper.GetInputAlgorithm() is not None:
        mapper.GetInputAlgorithm().Update()  # PyVista's mapper input is empty until its pipeline runs
    data = mapper.GetInput()
    if data is None or not data.GetNumberOfPoints():
        return
    try:
        points = pv.wrap(data)
        if impostor == "sphere":
            if not np.isfinite(np.asarray(points.points)).all():
                raise SourceError("the mesh has point(s) with non-finite coordinates")
        else:
            check_points(points, "e.g. mesh.scale(...)")
    except SourceError as exc:
        raise PipelineError([Problem("apply_material", "actor", str(exc))]) from None


def draws_shadows(renderer: vtkRenderer) -> bool:
    """Whether ``renderer`` renders through a shadow-map pass (PyVista's ``enable_shadows``)."""
    passes = [renderer.GetPass()]
    while passes:
        current = passes.pop()
        if isinstance(current, vtkShadowMapPass):
            return True
        if hasattr(current, "GetDelegatePass"):
            passes.append(current.GetDelegatePass())
        if hasattr(current, "GetPasses") and current.GetPasses() is not None:
            collection = current.GetPasses()
            passes += [collection.GetItemAsObject(i) for i in range(collection.GetNumberOfItems())]
    return False


def warn_shadows(actor: vtkActor, model: str) -> None:
    """Shadows are beyond local illumination: say that this actor is shaded without them."""
    warnings.warn(f"apply_material: the renderer draws shadows (enable_shadows), and {model} is local illumination: "
                  f"actor {actor_label(actor)} is shaded as if nothing came between it and its lights", RuntimeWarning, stacklevel=2)


def ensure_normals_passed(renderer: vtkRenderer) -> list[vtkLight]:
    """VTK hands normals to the shaders only when the renderer has a light on: add a
    zero-intensity headlight when none is; returns the lights added."""
    lights = renderer.GetLights()
    if any(lights.GetItemAsObject(i).GetSwitch() for i in range(lights.GetNumberOfItems())):
        return []
    light = vtkLight()
    light.SetLightTypeToHeadlight()
    light.SetIntensity(0.0)
    renderer.AddLight(light)
    return [light]


def set_per_vertex_interpolation(actor: vtkActor) -> int | None:
    """Set the actor's property to Gouraud when it is flat (PyVista's default,
    ``smooth_shading=False``): VTK hands the vertex shader no normals then, and shadepipe's
    Gouraud and flat shading read them there (flat: the exploded faces' corner normals).
    Returns the property's old interpolation when it changed it, else None."""
    old = actor.GetProperty().GetInterpolation()
    if old != VTK_FLAT:
        return None
    actor.GetProperty().SetInterpolation(VTK_GOURAUD)
    return old


ADDED_NORMALS = "sp_Normals"  # not "Normals": an inactive array of that name stays the user's


def add_point_normals(mesh: vtkPolyData) -> bool:
    """Give ``mesh`` point normals when it has none (the vertex shader needs them for Gouraud):
    unit face normals averaged at each point, points neither split nor reordered, as the active
    :data:`ADDED_NORMALS` array. Returns whether it added them."""
    if mesh.GetPointData().GetNormals() is not None:
        return False
    normals = vtkPolyDataNormals()
    normals.SetInputData(mesh)
    normals.SplittingOff()
    normals.ConsistencyOff()
    normals.ComputeCellNormalsOff()
    normals.Update()
    array = normals.GetOutput().GetPointData().GetNormals()
    array.SetName(ADDED_NORMALS)
    mesh.GetPointData().SetNormals(array)
    mesh.Modified()
    return True
