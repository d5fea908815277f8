"""What :mod:`pipeline.plotting.material` asks of a PyVista/VTK actor and its renderer: which
colours it maps, the mesh it draws, the mapper that draws it, the normals and the light VTK
needs to hand the shaders a normal."""
from __future__ import annotations

import warnings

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
    VTK_SURFACE,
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

def check_draws_surfaces(actor: vtkActor) -> None:
    """Refuse an actor that draws lines or points: shader replacements go into every
    primitive's program (triangles, lines, points), and the lighting code needs the normals only faces have,
    so VTK would print its whole failed line shader and draw the lines unshaded. Anything but
    a surface actor with a mapper (a mesh, None, a scalar bar, a volume) draws no surface."""
    if not isinstance(actor, vtkActor):
        what = "a mesh, not an actor: use pipeline.add_mesh(plotter, mesh, material)" if isinstance(actor, vtkDataObject) \
            else f"{'None' if actor is None else 'a ' + type(actor).__name__}, which draws no surface"
        raise PipelineError([Problem("apply_material", "actor", f"expected the actor plotter.add_mesh returns; got {what}")])
    if actor.GetMapper() is None:
        raise PipelineError([Problem("apply_material", "actor", "the actor has no mapper: it draws no surface")])
    if actor.GetProperty().GetRepresentation() != VTK_SURFACE:
        message = "shades surfaces only; this actor is drawn as wireframe or points (style='surface' is needed)"
        raise PipelineError([Problem("apply_material", "actor", message)])
    mapper = actor.GetMapper()
    if mapper.GetInputAlgorithm() is not None:
        mapper.GetInputAlgorithm().Update()  # PyVista's mapper input is empty until its pipeline runs
    data = mapper.GetInput()
    if isinstance(data, vtkPolyData):
        lines, verts = data.GetNumberOfLines(), data.GetNumberOfVerts()
        if lines or verts or not (data.GetNumberOfPolys() or data.GetNumberOfStrips()):
            message = (f"shades faces only; this actor's mesh has {data.GetNumberOfPolys() + data.GetNumberOfStrips()} "
                       f"faces, {lines} lines and {verts} vertices; give it a mesh of faces only")
            raise PipelineError([Problem("apply_material", "actor", message)])
    elif data is not None and data.GetNumberOfCells() and data.GetMaxSpatialDimension() < 2:
        raise PipelineError([Problem("apply_material", "actor", "shades faces only; this actor's dataset has only lines or points")])
    if data is not None and data.GetNumberOfPoints():
        try:  # refused as a pipeline file's mesh is: VTK would draw a blank picture
            check_points(pv.wrap(data), "e.g. mesh.scale(...)")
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
