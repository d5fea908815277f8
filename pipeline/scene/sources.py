"""Meshes a scene starts from: PyVista primitives centred at the origin, or mesh files."""
from __future__ import annotations

import importlib
import importlib.util
import os
import re
from pathlib import Path

import numpy as np
import pyvista as pv
from vtkmodules.util.numpy_support import vtk_to_numpy

from pipeline.config import sources as schema
from pipeline.errors import short
from pipeline.files.checks import FileCheckError, FileMissing
from pipeline.files.mesh_checks import check_mesh_file
from pipeline.vtk_side.vtk_messages import captured_vtk_messages, message_text
from pipeline.scene.trial_read import TrialReadError, trial_read
from pipeline.values.fields import MAX_COORDINATE, MIN_EXTENT

#: Mesh and dataset file extensions read, by VTK's readers (.off through pymeshlab).
MESH_EXTENSIONS = (".ply", ".obj", ".stl", ".vtk", ".vtp", ".vtu", ".vts", ".vtr", ".vti", ".vtm", ".off")


class SourceError(ValueError):
    """A source that cannot become a mesh; the message says why (the caller adds the field path)."""


def build_primitive(src) -> pv.PolyData:
    """A primitive (docs/pipeline-file.md#sources-objectssource) built with PyVista, centred at the origin."""
    if isinstance(src, schema.Sphere):
        return pv.Sphere(radius=src.radius, theta_resolution=src.resolution, phi_resolution=src.resolution)
    if isinstance(src, schema.Cube):
        # clean=False keeps 24 points with exact face normals (clean merges them into 8 corners)
        return pv.Cube(x_length=src.size, y_length=src.size, z_length=src.size, clean=False).triangulate()
    if isinstance(src, schema.Cylinder):
        return pv.Cylinder(
            radius=src.radius, height=src.height, resolution=src.resolution, direction=src.direction, capping=src.capping
        ).triangulate()
    if isinstance(src, schema.Cone):
        return pv.Cone(
            radius=src.radius, height=src.height, resolution=src.resolution, direction=src.direction, capping=src.capping
        ).triangulate()
    if isinstance(src, schema.Torus):
        return pv.ParametricTorus(
            ringradius=src.ring_radius, crosssectionradius=src.cross_section_radius,
            u_res=src.resolution, v_res=src.resolution, w_res=src.resolution,
        ).triangulate()
    if isinstance(src, schema.Plane):
        return pv.Plane(i_size=src.size, j_size=src.size, i_resolution=src.resolution, j_resolution=src.resolution).triangulate()
    raise TypeError(f"not a primitive: {src!r}")


def resolve_mesh_path(src: schema.MeshFile, base_dir: Path) -> Path:
    """The mesh file a source names: relative to the pipeline file, or inside a package."""
    if src.package is None:
        return Path(os.path.realpath(base_dir / src.file))  # realpath: a symlink loop is reported when read
    return package_file(src.package, src.file)


#: A top-level package name: no dots (``a.b`` would import ``a`` to find ``b``).
_PACKAGE_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def package_file(package: str, file: str) -> Path:
    """``file`` inside the installed top-level ``package``'s folder, found without importing
    anything (:func:`importlib.util.find_spec` reads where a top-level package lies and runs
    none of its code); raise :class:`SourceError` for a submodule, a module that is not a
    package, or a file outside the package's folder."""
    if not isinstance(package, str) or not _PACKAGE_NAME.fullmatch(package):
        raise SourceError(f"package {short(package)} is not a top-level package name (like pyvista); "
                          "submodules are not looked into (finding one imports its parents)")
    try:
        spec = importlib.util.find_spec(package)
    except (ImportError, ValueError):
        spec = None
    if spec is None or not spec.submodule_search_locations:
        raise SourceError(f"package {short(package)} is not installed (or is not a package)")
    folder = Path(os.path.realpath(next(iter(spec.submodule_search_locations))))
    path = Path(os.path.realpath(folder / file))
    if folder not in path.parents:
        raise SourceError(f"{short(file)} is outside package {package}'s folder {folder}")
    return path


def read_mesh(path: Path) -> pv.DataSet:
    """Read a mesh or dataset file (a multiblock file's blocks combined); raise
    :class:`SourceError` with the reason. Grids and volumes are returned as they are: the
    object's filters, or :func:`outer_surface`, turn them into a surface."""
    if path.suffix.lower() not in MESH_EXTENSIONS:
        raise SourceError(f"unsupported mesh format {short(path.suffix)}; expected one of {', '.join(MESH_EXTENSIONS)}")
    try:
        check_mesh_file(path)
    except FileMissing:
        raise SourceError(f"mesh file not found: {path}") from None
    except FileCheckError as exc:
        raise SourceError(f"cannot read mesh file {path}: {exc}") from None
    with captured_vtk_messages() as vtk_messages:
        try:
            trial_read(path, _read_raw)
        except TrialReadError as exc:
            raise SourceError(f"cannot read mesh file {path}: {exc}") from None
        vtk_messages.clear()  # the trial's messages stayed in the child
        try:
            mesh = _wrapped(_read_raw(path))
        except Exception as exc:  # pymeshlab raises its own kinds; all mean an unreadable file
            raise SourceError(f"cannot read mesh file {path}: {_reason(exc)}") from None
    if mesh is None:
        reason = message_text(vtk_messages[0]).splitlines()[0] if vtk_messages else "not a mesh VTK can read"
        raise SourceError(f"cannot read mesh file {path}: {reason}")
    if vtk_messages and mesh.n_points == 0:
        # A VTK reader that failed leaves an empty output and an error message.
        raise SourceError(f"cannot read mesh file {path}: {message_text(vtk_messages[0]).splitlines()[0]}")
    return mesh


def _reason(exc: Exception) -> str:
    """One line of a reader's exception: pymeshlab's ``Error details:`` line, else its first."""
    lines = [line.strip() for line in str(exc).splitlines() if line.strip()]
    details = [line.removeprefix("Error details:").strip() for line in lines if line.startswith("Error details:")]
    return (details or lines or [type(exc).__name__])[0]


#: VTK's reader of each format, as (module, class): imported when a file needs it
#: (vtkIOXML alone takes ~50 ms to import).
_VTK_READERS = {
    ".ply": ("vtkmodules.vtkIOPLY", "vtkPLYReader"),
    ".obj": ("vtkmodules.vtkIOGeometry", "vtkOBJReader"),
    ".stl": ("vtkmodules.vtkIOGeometry", "vtkSTLReader"),
    ".vtk": ("vtkmodules.vtkIOLegacy", "vtkDataSetReader"),
    ".vtp": ("vtkmodules.vtkIOXML", "vtkXMLPolyDataReader"),
    ".vtu": ("vtkmodules.vtkIOXML", "vtkXMLUnstructuredGridReader"),
    ".vts": ("vtkmodules.vtkIOXML", "vtkXMLStructuredGridReader"),
    ".vtr": ("vtkmodules.vtkIOXML", "vtkXMLRectilinearGridReader"),
    ".vti": ("vtkmodules.vtkIOXML", "vtkXMLImageDataReader"),
    ".vtm": ("vtkmodules.vtkIOXML", "vtkXMLMultiBlockDataReader"),
}


def _read_raw(path: Path):
    """The reader's own output (OFF: a PolyData from pymeshlab; VTK's readers: their dataset,
    None for garbage), before anything walks its cells. VTK's own reader, not PyVista's, so that
    its messages come to us (PyVista's logs them)."""
    suffix = path.suffix.lower()
    if suffix == ".off":
        return _read_off(path)
    module, name = _VTK_READERS[suffix]
    reader = getattr(importlib.import_module(module), name)()
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput()  # None: vtkDataSetReader on garbage (no dataset type)


def _wrapped(output):
    """A checked reader output as PyVista's dataset: multiblock blocks combined, misfit arrays dropped."""
    if output is None:
        return None
    if output.IsA("vtkMultiBlockDataSet"):
        blocks = pv.wrap(output)
        output = blocks.combine(merge_points=False) if blocks.n_blocks else pv.PolyData()
    _drop_misfit_arrays(output)  # before PyVista sees them (it warns about misfits)
    return pv.wrap(output)


def _drop_misfit_arrays(data) -> None:
    """Remove point and cell arrays whose length is not the point or cell count.

    vtkOBJReader gives ``GroupIds`` one value per face, not per cell, when a file also has
    lines; PyVista would warn about (and filters could read past) such an array.
    """
    for arrays, count in ((data.GetPointData(), data.GetNumberOfPoints()), (data.GetCellData(), data.GetNumberOfCells())):
        for i in reversed(range(arrays.GetNumberOfArrays())):
            array = arrays.GetAbstractArray(i)
            if array is not None and array.GetNumberOfTuples() != count:
                arrays.RemoveArray(i)


def _read_off(path: Path) -> pv.PolyData:
    """Read an OFF file through pymeshlab (VTK has no OFF reader)."""
    import pymeshlab

    ms = pymeshlab.MeshSet()
    ms.load_new_mesh(str(path))
    m = ms.current_mesh()
    faces = m.face_matrix()
    cells = np.hstack([np.full((len(faces), 1), 3), faces]).ravel()
    return pv.PolyData(m.vertex_matrix(), cells)


def check_mesh(mesh: pv.PolyData) -> None:
    """Refuse meshes that cannot be shaded: no faces, faces naming points that do not exist
    (VTK filters would read past the point array and crash), non-finite coordinates."""
    if mesh.n_points == 0 or mesh.n_cells == 0:
        raise SourceError("the mesh is empty (no faces)")
    if mesh.GetPolys().GetNumberOfCells() + mesh.GetStrips().GetNumberOfCells() == 0:
        kinds = " and ".join(k for k, n in (("lines", mesh.n_lines), ("points", mesh.n_verts)) if n)
        raise SourceError(f"the mesh has only {kinds}, and shadepipe shades surfaces: "
                          "make one first (e.g. a filter step `- tube: {}` for lines; PyVista's delaunay_2d() or a "
                          "contour for points)")
    for kind, cells in (("face", mesh.GetPolys()), ("strip", mesh.GetStrips()), ("line", mesh.GetLines()), ("vertex", mesh.GetVerts())):
        ids = vtk_to_numpy(cells.GetConnectivityArray()) if cells.GetNumberOfCells() else np.empty(0, dtype=np.int64)
        if ids.size and (ids.min() < 0 or ids.max() >= mesh.n_points):
            bad = int(np.count_nonzero((ids < 0) | (ids >= mesh.n_points)))
            raise SourceError(f"{bad} {kind} corner(s) refer to points that do not exist (the mesh has {mesh.n_points} points)")
    check_points(mesh)


#: How a pipeline file scales a mesh up.
SCALE_HINT = "e.g. transform: {scale: ...}"


def check_points(mesh: pv.DataSet, scale_hint: str = SCALE_HINT) -> None:
    """Refuse non-finite coordinates, then what :func:`check_coordinates` refuses."""
    bad = int(np.count_nonzero(~np.isfinite(np.asarray(mesh.points)).all(axis=1)))
    if bad:
        raise SourceError(f"the mesh has {bad} point(s) with non-finite coordinates")
    check_coordinates(mesh, scale_hint)


def check_coordinates(mesh: pv.DataSet, scale_hint: str = SCALE_HINT) -> None:
    """Refuse points beyond ±MAX_COORDINATE and meshes smaller than MIN_EXTENT: float32 shading
    of them overflows or collapses (to an empty frame). ``scale_hint`` says how to scale one up."""
    points = np.asarray(mesh.points, dtype=np.float64)
    largest = float(np.abs(points).max(initial=0.0))
    if not largest <= MAX_COORDINATE:
        raise SourceError(f"the mesh reaches coordinate {largest:.3g}; coordinates must be within ±{MAX_COORDINATE:g}")
    extent = float((points.max(axis=0) - points.min(axis=0)).max()) if len(points) else 0.0
    if extent < MIN_EXTENT:
        raise SourceError(f"the mesh is {extent:.3g} across; at least {MIN_EXTENT:g} is drawn (scale it up, {scale_hint})")


def check_faces_have_area(mesh: pv.PolyData, block: int = 1 << 16) -> None:
    """Refuse a triangle mesh whose every face has zero area: it would render as nothing.

    Faces are tried ``block`` at a time (in float64), stopping at the first block with a
    face that has area: for a usable mesh that is the first block.
    """
    if mesh.n_cells == 0:  # faces of fewer than three corners triangulate to nothing
        raise SourceError("the mesh has no face with three or more corners")
    points, faces = np.asarray(mesh.points), mesh.regular_faces
    for start in range(0, len(faces), block):
        p = points[faces[start : start + block]].astype(np.float64)
        if np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]).any():
            return
    raise SourceError(f"all {len(faces)} faces of the mesh have zero area")


def outer_surface(data: pv.DataSet) -> pv.PolyData:
    """The outer surface of a grid (as PyVista's ``add_mesh`` shows it), its arrays kept."""
    return data.extract_surface(pass_pointid=False, pass_cellid=False, algorithm="dataset_surface")


def load_source(src, base_dir: Path) -> pv.DataSet:
    """The data of an object's ``source`` as read or built: a surface, grid or volume (checked
    and made a surface by :func:`pipeline.scene.mesh.shading_mesh`); raise :class:`SourceError`
    for a file that cannot be read."""
    return read_mesh(resolve_mesh_path(src, base_dir)) if isinstance(src, schema.MeshFile) else build_primitive(src)


def check_dataset(data: pv.DataSet) -> None:
    """Refuse a grid or volume that filters cannot read: no cells, non-finite coordinates."""
    if data.n_points == 0 or data.n_cells == 0:
        raise SourceError("the dataset is empty (no cells)")
    bad = int(np.count_nonzero(~np.isfinite(np.asarray(data.points)).all(axis=1)))
    if bad:
        raise SourceError(f"the dataset has {bad} point(s) with non-finite coordinates")


def prepared_surface(mesh: pv.PolyData, normals: bool = True) -> pv.PolyData:
    """A surface checked and made of triangles only, with unit normals if it brings normals
    (none with ``normals=False``)."""
    check_mesh(mesh)
    if mesh.n_lines or mesh.n_verts or mesh.n_strips or not mesh.is_all_triangles:
        # Only faces are shaded: lines and vertices would otherwise get the lighting shader too.
        mesh = mesh.triangulate()
    check_faces_have_area(mesh)
    if not normals:
        mesh.point_data.pop("Normals", None)
        return mesh
    return _unit_normals(mesh)


def _unit_normals(mesh: pv.PolyData) -> pv.PolyData:
    """Normals a source brings, made unit length (ParametricTorus's are not); unusable ones
    (zero or non-finite) are dropped, so that the normals filter computes them instead."""
    if "Normals" not in mesh.point_data:
        return mesh
    n = np.asarray(mesh.point_data["Normals"], dtype=np.float64)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    if n.ndim != 2 or n.shape[1] != 3 or not np.all(np.isfinite(length) & (length > 0)):
        mesh.point_data.remove("Normals")
        return mesh
    mesh.point_data["Normals"] = (n / length).astype(np.float32)
    mesh.point_data.active_normals_name = "Normals"
    return mesh
