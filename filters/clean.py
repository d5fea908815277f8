"""Mesh cleaning: merge coincident points, drop degenerate and repeated faces, triangulate."""
from __future__ import annotations

import numpy as np
import pyvista as pv
from vtkmodules.vtkFiltersCore import vtkStaticCleanPolyData

from filters import _vtk
from filters.constants import DEGENERATE_FACE


def degenerate_faces(points: np.ndarray, faces: np.ndarray, tolerance: float = 0.0) -> np.ndarray:
    """Mask of degenerate triangles.

    points : (n, 3) float
    faces : (m, 3) int
    tolerance : absolute, world units

    A face is degenerate when two of its indices repeat or when its height over its longest
    edge is at most ``max(tolerance, DEGENERATE_FACE * longest edge)`` (zero-area, collinear,
    or thinner than the merge tolerance). Returns ``(m,) bool``.
    """
    p = np.asarray(points, dtype=np.float64)
    a, b, c = p[faces[:, 0]], p[faces[:, 1]], p[faces[:, 2]]
    twice_area = np.linalg.norm(np.cross(b - a, c - a), axis=1)
    longest = np.sqrt(np.max([((b - a) ** 2).sum(1), ((c - b) ** 2).sum(1), ((a - c) ** 2).sum(1)], axis=0))
    repeated = (faces[:, 0] == faces[:, 1]) | (faces[:, 1] == faces[:, 2]) | (faces[:, 2] == faces[:, 0])
    return repeated | (twice_area <= longest * np.maximum(tolerance, DEGENERATE_FACE * longest))


def duplicate_faces(faces: np.ndarray) -> np.ndarray:
    """Mask of faces whose vertex set (in any order or orientation) already occurred earlier.

    faces : (m, 3) int. Returns ``(m,) bool``; the first occurrence is kept.
    """
    if len(faces) == 0:
        return np.zeros(0, dtype=bool)
    _, first = np.unique(np.sort(faces, axis=1), axis=0, return_index=True)
    repeated = np.ones(len(faces), dtype=bool)
    repeated[first] = False
    return repeated


def clean(mesh: pv.PolyData, tolerance: float = 0.0) -> pv.PolyData:
    """Return an all-triangle copy of ``mesh`` fit for shading.

    Steps, in order: triangulate polygons and strips (lines and vertex cells are dropped);
    merge points closer than ``tolerance`` (absolute, world units; 0 merges exactly
    coincident points, keeping the first point's data; VTK's ``vtkStaticCleanPolyData``);
    drop degenerate faces (repeated indices, zero-area, collinear, or thinner than
    ``tolerance``; see :func:`degenerate_faces`); drop repeated faces (same three points in
    any order); drop unreferenced points. Point and cell data follow the kept points and faces.

    The result's ``field_data`` holds these integer counts:
    ``removed_lines_and_vertices``, ``removed_duplicate_points``,
    ``removed_degenerate_faces``, ``removed_duplicate_faces``,
    ``removed_unreferenced_points``.

    Raises ``ValueError`` if ``tolerance`` is negative or not finite, if any point has a
    non-finite coordinate (the message says how many), if ``tolerance`` is at least the size
    of the mesh (its bounding-box diagonal: every point would merge into one, and VTK's merge
    slows down with the cube of the tolerance).
    """
    if not np.isfinite(tolerance) or tolerance < 0:
        raise ValueError(f"clean tolerance must be a finite number >= 0, got {tolerance!r}")
    _vtk.check_finite(np.asarray(mesh.points))
    size = float(np.linalg.norm(np.ptp(np.asarray(mesh.points, dtype=np.float64), axis=0))) if mesh.n_points else 0.0
    if tolerance > 0 and tolerance >= size:
        raise ValueError(f"clean tolerance {tolerance:g} is not smaller than the mesh itself (diagonal {size:g}): every point would merge")

    tri = _vtk.triangles(mesh)
    merge = vtkStaticCleanPolyData()
    merge.SetInputData(tri)
    merge.ToleranceIsAbsoluteOn()
    merge.SetAbsoluteTolerance(float(tolerance))
    merge.RemoveUnusedPointsOff()
    merge.ConvertPolysToLinesOff()
    merge.ConvertLinesToPointsOff()
    merge.ConvertStripsToPolysOff()
    merge.Update()
    merged = pv.wrap(merge.GetOutput())
    collapsed = tri.n_cells - merged.n_cells  # faces VTK dropped because merging repeated an index

    faces = _vtk.faces(merged)
    degenerate = degenerate_faces(merged.points, faces, tolerance)
    keep = ~degenerate
    keep[keep] = ~duplicate_faces(faces[keep])
    kept_faces = faces[keep]

    used = np.zeros(merged.n_points, dtype=bool)
    used[kept_faces.ravel()] = True
    new_index = np.cumsum(used) - 1

    out = pv.PolyData(np.asarray(merged.points)[used], pv.CellArray.from_regular_cells(new_index[kept_faces]))
    _vtk.copy_attributes(merged.point_data, out.point_data, used)
    _vtk.copy_attributes(merged.cell_data, out.cell_data, keep)
    for name, array in mesh.field_data.items():
        out.field_data[name] = array
    counts = {
        "removed_lines_and_vertices": mesh.n_lines + mesh.n_verts,
        "removed_duplicate_points": tri.n_points - merged.n_points,
        "removed_degenerate_faces": collapsed + int(degenerate.sum()),
        "removed_duplicate_faces": int(len(faces) - degenerate.sum() - keep.sum()),
        "removed_unreferenced_points": int(merged.n_points - used.sum()),
    }
    for name, count in counts.items():
        out.field_data[name] = np.array([count], dtype=np.int64)
    return out
