"""From a dataset to the mesh a shader reads: its surface, the object's filters and transform,
the material's direction field and colormap checks, then flat's exploded faces or smooth
normals. One path for a pipeline file's objects and for :func:`pipeline.add_mesh`."""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pyvista as pv

import filters
from pipeline.config.filter_steps import FilterStep
from pipeline.config.schema import Material
from pipeline.files.checks import memory_left
from pipeline.lighting import get_model
from pipeline.detail.inputs import UV_ARRAY, SurfaceInputs, declared_inputs
from pipeline.scene.sources import (
    SourceError,
    check_coordinates,
    check_dataset,
    prepared_surface,
    outer_surface,
)
from pipeline.values.colormap import ColorMap, array_problem, fitted


#: Peak address space per triangle from a surface to a drawn frame (2026-12-17, sphere of 2.09M
#: triangles against one of 96, VmPeak): 95 bytes smooth, 371 flat (exploded faces); 1.5x margin.
BYTES_PER_TRIANGLE = {"flat": 1.5 * 371, "gouraud": 1.5 * 95, "phong": 1.5 * 95}


def check_memory(triangles: int, interpolation: str) -> None:
    """Refuse a surface whose shading would need more memory than this process has left (VTK
    aborts on a failed allocation, where NumPy raises MemoryError)."""
    need, left = triangles * BYTES_PER_TRIANGLE[interpolation], memory_left()
    if need > left:
        raise SourceError(f"shading its {triangles} triangles ({interpolation}) needs about {need / 2**20:.0f} MiB; "
                          f"this process has {max(left, 0) / 2**20:.0f} MiB left: use a coarser mesh or resolution")


class MaterialInputError(ValueError):
    """A material that the object's mesh cannot feed (e.g. a tangent from texture coordinates it lacks)."""

    def __init__(self, field: str, message: str):
        self.field = field
        super().__init__(message)


class TransformError(ValueError):
    """An object's transform cannot be applied to its mesh."""


class FilterError(ValueError):
    """A filter of an object refused its input; knows which ``filters:`` entry it was."""

    def __init__(self, index: int, name: str, message: str):
        self.index, self.name = index, name
        super().__init__(message)


def shading_mesh(
    data: pv.DataSet,
    steps: Sequence[FilterStep],
    material: Material,
    interpolation: str,
    matrix: np.ndarray | None = None,
    inputs: SurfaceInputs | None = None,
) -> tuple[pv.PolyData, ColorMap | None]:
    """``data`` (a surface, grid or volume, as read or built) → its surface → ``matrix`` (the
    object-to-world transform, normals by its inverse transpose; None: none) → the filters → what
    shading needs (``inputs``: the object's surface stage, else the one ``material`` declares).
    ``data`` itself is left as it was.

    Returns the mesh and, when the material colours by an array, its colormap fitted to the mesh
    (:func:`~pipeline.values.colormap.fitted`: its range, else the array's min/max before flat
    shading averages values per face; N with ``categories``).

    A grid's or volume's first dataset filters (contour, clip, slice, glyph, ...) make its
    surface, else a grid's outer surface is taken; a surface of only lines has its first ones
    (tube) run too. Normals the surface brings are made unit length, or dropped when a
    ``normals`` filter replaces them. The other filters run after the
    transform, so ``clean``'s tolerance is in world units and creases are judged on the shape
    the user sees.
    Smooth (gouraud, phong) lit objects get vertex normals if their filters left none; flat
    objects get exploded faces carrying face normals and centroids instead.

    Raises :class:`~pipeline.scene.sources.SourceError` (the data), :class:`TransformError`,
    :class:`FilterError` and :class:`MaterialInputError`.
    """
    normals = not any(step.name == "normals" for step in steps)  # a normals filter replaces the source's
    pending = list(enumerate(steps))
    data = data.copy(deep=False)  # prepared_surface sets a surface's normals in place
    if not isinstance(data, pv.PolyData):
        check_dataset(data)
    while not has_faces(data):  # a grid, a volume, lines: its first filters make the surface
        if pending and pending[0][1].kind.accepts_datasets:
            data = run_filter(*pending.pop(0), data)
        elif isinstance(data, pv.PolyData):  # only lines or points: prepared_surface says what to do
            break
        else:  # every grid, image volumes too: its outer surface, as PyVista's add_mesh shows it
            data = outer_surface(data)
    mesh = prepared_surface(data, normals)
    check_memory(mesh.n_cells, interpolation)
    if matrix is not None:
        try:
            mesh = filters.transform(mesh, matrix)
            check_coordinates(mesh)
        except ValueError as exc:  # a singular matrix, or points carried out of range
            raise TransformError(str(exc)) from None
    for j, step in pending:
        mesh = run_filter(j, step, mesh)
    mesh = with_tangent_field(mesh, material)
    mesh = with_surface_inputs(mesh, declared_inputs(material) if inputs is None else inputs)
    cmap = color_map_of(material)
    mapping = None
    if cmap is not None:
        problem = array_problem(cmap, mesh)
        if problem:
            raise MaterialInputError("color.array", problem)
        mapping = fitted(cmap, mesh)  # before flat's averaging narrows the range
        if cmap.array not in mesh.point_data and interpolation == "gouraud":
            raise MaterialInputError("color.array", f"{cmap.array!r} is a cell array (one colour per face): "
                                     "use interpolation flat or phong, not gouraud")
    if interpolation == "flat":
        mesh = filters.explode_faces(mesh)  # face normals only: no vertex normals needed
        if cmap is not None and cmap.array not in mesh.point_data:  # a cell array: its face's value at each corner
            mesh.point_data[cmap.array] = np.repeat(np.asarray(mesh.cell_data[cmap.array]), 3, axis=0)
        return mesh, mapping
    if get_model(material.model).lights != "none" and "Normals" not in mesh.point_data:
        mesh = filters.normals(mesh)
    if "Normals" in mesh.point_data:
        mesh.point_data.active_normals_name = "Normals"
    return mesh, mapping


def has_faces(data: pv.DataSet) -> bool:
    """Whether ``data`` is a surface with faces (polygons or strips), as shading needs."""
    return isinstance(data, pv.PolyData) and data.GetPolys().GetNumberOfCells() + data.n_strips > 0


def run_filter(j: int, step: FilterStep, data: pv.DataSet) -> pv.DataSet:
    """Filter ``j`` (its index in the object's ``filters:``) run on ``data``.

    A grid made from a surface becomes its surface again (later filters and shading want
    one); a refusal or an empty result is a :class:`FilterError` naming the entry.
    """
    try:
        out = step.kind.run(data, **step.params.model_dump())
        if isinstance(data, pv.PolyData) and not isinstance(out, pv.PolyData):
            out = prepared_surface(outer_surface(out))
    except (ValueError, SourceError) as exc:  # the filter refusing its input
        raise FilterError(j, step.name, str(exc)) from None
    if out.n_cells == 0:
        raise FilterError(j, step.name, f"{step.name} left no faces (all were degenerate, repeated or merged away)")
    return out


def color_map_of(material: Material) -> ColorMap | None:
    """The material's colormap, when it colours the surface by an array."""
    model = get_model(material.model)
    color = model.diffuse_color(material) if "color" in model.needs(material) else None
    return color if isinstance(color, ColorMap) else None


def with_surface_inputs(mesh: pv.PolyData, inputs: SurfaceInputs) -> pv.PolyData:
    """``mesh`` with what its surface stage reads: texture coordinates as ``point_data["UV"]``
    (float32, active), the frame of normal and bump maps (``dPdu``, ``dPdv``:
    :func:`filters.texture_derivatives`) and the inputs' own per-vertex data; a mesh without
    coordinates, or whose coordinates are degenerate on every face, is a
    :class:`MaterialInputError` that says how to get them."""
    fields = [i.field for i in inputs if "uv" in i.needs]
    out = mesh
    if fields:
        out = with_texture_coordinates(mesh, fields[0])
    frame = [i.field for i in inputs if "frame" in i.needs]
    if frame:
        try:
            out = filters.texture_derivatives(out)
        except ValueError as exc:
            raise MaterialInputError(frame[0], f"{exc}: a {frame[0]} needs a tangent frame from them; give the mesh "
                                     "texture coordinates that vary, e.g. by a texture_map filter step") from None
    arrays = {name: values for i in inputs for name, values in i.point_arrays(out).items()}
    if arrays:
        out = out.copy(deep=False)
        for name, values in arrays.items():
            out.point_data[name] = np.asarray(values, dtype=np.float32)
    return out


def with_texture_coordinates(mesh: pv.PolyData, field: str) -> pv.PolyData:
    """``mesh`` with its texture coordinates as ``point_data["UV"]`` (float32, active), which
    material ``field`` reads; a :class:`MaterialInputError` at that field when it has none."""
    uv = mesh.active_texture_coordinates
    if uv is None:
        arrays = ", ".join(mesh.point_data.keys()) or "none"
        raise MaterialInputError(field, f"a {field} needs texture coordinates, and this mesh has none (point arrays: "
                                 f"{arrays}): add a filter step such as texture_map: {{plane: {{}}}} (or sphere: {{}}, "
                                 "cylinder: {}), or read a mesh that has them (OBJ vt, PLY u v, VTK/VTP TCoords)")
    uv = np.asarray(uv, dtype=np.float64)
    if uv.ndim != 2 or uv.shape[1] < 2 or not np.isfinite(uv[:, :2]).all():
        raise MaterialInputError(field, "the mesh's texture coordinates are not finite (u, v) pairs")
    if np.abs(uv[:, :2]).max(initial=0.0) > 1e6:
        raise MaterialInputError(field, "the mesh's texture coordinates exceed 1e6 (float32 would not resolve a texel)")
    out = mesh.copy(deep=False)
    out.point_data[UV_ARRAY] = uv[:, :2].astype(np.float32)
    out.point_data.active_texture_coordinates_name = UV_ARRAY
    return out


def with_tangent_field(mesh: pv.PolyData, material: Material) -> pv.PolyData:
    """``mesh`` with ``point_data["Tangent"]`` when the material's direction field comes from the
    mesh (texture coordinates, or curvature: from a ``curvature`` filter step, else computed here)."""
    model = get_model(material.model)
    if "tangent" not in model.needs(material):
        return mesh
    field = model.tangent(material)
    if field.kind == "vector":
        return mesh
    if field.kind in ("u", "v"):
        try:
            return filters.texture_tangents(mesh, field.kind)
        except ValueError as exc:
            raise MaterialInputError(field.param, f"{exc}; give a vector or curvature instead") from None
    if field.kind not in mesh.point_data:
        mesh = filters.curvature(mesh)
    out = mesh.copy(deep=False)
    tangent = np.asarray(mesh.point_data[field.kind], dtype=np.float64)
    if field.weight is not None:
        tangent = tangent * field.weight(mesh.point_data)[:, None]
    out.point_data["Tangent"] = tangent.astype(np.float32)
    return out
