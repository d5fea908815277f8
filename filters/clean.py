"""Mesh cleaning: merge coincident points, drop degenerate and repeated faces, triangulate."""
from __future__ import annotations

import numpy as np
import pyvista as pv
from vtkmodules.vtkFiltersCore import vtkStaticCleanPolyData

from filters import _vtk
from filters.constants import DEGENERATE_FACE, NORMALS_BLOCK


def degenerate_faces(points: np.ndarray, faces: np.ndarray, tolerance: float = 0.0) -> np.ndarray:
    """Mask of degenerate triangles.

    points : (n, 3) float
    faces : (m, 3) int
    tolerance : absolute, world units

    A face is degenerate when two of its indices repeat or when its height over its longest
    edge is at most ``max(tolerance, DEGENERATE_FACE * longest edge)`` (zero-area, collinear,
    or thinner than the merge tolerance). Returns ``(m,) bool``.

    Float64 throughout; faces are taken in blocks of ``NORMALS_BLOCK`` with reused buffers
    (no full-size temporaries), each quantity formed in the same order of operations as
    ``numpy.cross`` and ``numpy.linalg.norm`` would.
    """
    columns = np.array(np.asarray(points).T, dtype=np.float64)  # (3, n), one row per axis
    out = np.empty(len(faces), dtype=bool)
    block = min(NORMALS_BLOCK, max(len(faces), 1))
    corners = np.empty((3, block), dtype=np.intp)
    coords = np.empty((3, 3, block))  # axis, corner
    ab, ac, cb = (np.empty((3, block)) for _ in range(3))  # b - a, c - a, c - b per axis
    cross, squared, tmp = np.empty((3, block)), np.empty((3, block)), np.empty(block)
    for start in range(0, len(faces), block):
        m = min(block, len(faces) - start)
        ids, co, e1, e2, e3 = corners[:, :m], coords[:, :, :m], ab[:, :m], ac[:, :m], cb[:, :m]
        cr, sq, t = cross[:, :m], squared[:, :m], tmp[:m]
        np.copyto(ids, faces[start : start + m].T)
        for axis in range(3):
            np.take(columns[axis], ids, out=co[axis])
        np.subtract(co[:, 1], co[:, 0], out=e1)
        np.subtract(co[:, 2], co[:, 0], out=e2)
        np.subtract(co[:, 2], co[:, 1], out=e3)
        for axis in range(3):  # cross = (b - a) x (c - a)
            i, j = (axis + 1) % 3, (axis + 2) % 3
            np.multiply(e1[i], e2[j], out=cr[axis])
            np.multiply(e1[j], e2[i], out=t)
            cr[axis] -= t
        for k, e in enumerate((cr, e1, e3)):  # |cross|², |b - a|², |c - b|²
            np.multiply(e[0], e[0], out=sq[k])
            for axis in (1, 2):
                np.multiply(e[axis], e[axis], out=t)
                sq[k] += t
        twice_area = np.sqrt(sq[0], out=sq[0])
        np.maximum(sq[1], sq[2], out=sq[1])
        np.multiply(e2[0], e2[0], out=sq[2])  # |a - c|²
        for axis in (1, 2):
            np.multiply(e2[axis], e2[axis], out=t)
            sq[2] += t
        longest = np.sqrt(np.maximum(sq[1], sq[2], out=sq[1]), out=sq[1])
        np.multiply(longest, DEGENERATE_FACE, out=t)
        np.maximum(t, tolerance, out=t)
        t *= longest
        np.less_equal(twice_area, t, out=out[start : start + m])
    repeated = (faces[:, 0] == faces[:, 1]) | (faces[:, 1] == faces[:, 2]) | (faces[:, 2] == faces[:, 0])
    return out | repeated


def duplicate_faces(faces: np.ndarray) -> np.ndarray:
    """Mask of faces whose vertex set (in any order or orientation) already occurred earlier.

    faces : (m, 3) int. Returns ``(m,) bool``; the first occurrence is kept.

    Each face becomes one int64 key of its sorted indices (packed when they fit, else its
    two smaller indices packed and sorted by with the largest); one sort finds whether any
    key repeats, and only then a stable sort finds the first of each.
    """
    if len(faces) == 0:
        return np.zeros(0, dtype=bool)
    f = faces.astype(np.int64, copy=False)
    lo = np.minimum(np.minimum(f[:, 0], f[:, 1]), f[:, 2])
    hi = np.maximum(np.maximum(f[:, 0], f[:, 1]), f[:, 2])
    mid = f[:, 0] + f[:, 1] + f[:, 2] - lo - hi
    n = int(hi.max()) + 1
    if n <= _PACK_ONE:  # one key: (lo · n + mid) · n + hi
        key = (lo * n + mid) * n + hi
        if not np.any(np.diff(np.sort(key)) == 0):
            return np.zeros(len(faces), dtype=bool)
        order = np.argsort(key, kind="stable")
        same = key[order[1:]] == key[order[:-1]]
    else:  # two keys: lo · n + mid, then hi
        pair = lo * n + mid
        order = np.lexsort((hi, pair))  # stable
        same = (pair[order[1:]] == pair[order[:-1]]) & (hi[order[1:]] == hi[order[:-1]])
    repeated = np.zeros(len(faces), dtype=bool)
    repeated[order[1:][same]] = True
    return repeated


#: Largest point count whose sorted index triples pack into one int64 key (n³ < 2⁶³).
_PACK_ONE = 2_097_151


def _diagonal(points: np.ndarray) -> float:
    """Length of the bounding-box diagonal of ``(n, 3)`` points (0 for none), in float64."""
    if len(points) == 0:
        return 0.0
    lo, hi = points.min(axis=0).astype(np.float64), points.max(axis=0).astype(np.float64)
    return float(np.linalg.norm(hi - lo))


def clean(mesh: pv.PolyData, tolerance: float = 0.0) -> pv.PolyData:
    """Return an all-triangle copy of ``mesh`` fit for shading.

    Steps, in order: triangulate polygons and strips (lines and vertex cells are dropped);
    merge points closer than ``tolerance`` (absolute, world units; 0 merges exactly
    coincident points, keeping the first point's data; VTK's ``vtkStaticCleanPolyData``);
    drop degenerate faces (repeated indices, zero-area, collinear, or thinner than
    ``tolerance``; see :func:`degenerate_faces`); drop repeated faces (same three points in
    any order); drop unreferenced points. Point and cell data follow the kept points and faces,
    except point normals when any point merged: a merged point would keep one corner's normal
    (half of a cube's faces black), so they are dropped and shading computes them anew.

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
    points = np.asarray(mesh.points)
    _vtk.check_finite(points)
    if tolerance > 0 and tolerance >= (size := _diagonal(points)):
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

    if keep.all() and used.all() and merged.n_cells == len(faces):  # nothing to drop: VTK's output is the result
        out = merged
    else:
        new_index = np.cumsum(used) - 1
        out = pv.PolyData(np.asarray(merged.points)[used], pv.CellArray.from_regular_cells(new_index[kept_faces]))
        _vtk.copy_attributes(merged.point_data, out.point_data, used)
        _vtk.copy_attributes(merged.cell_data, out.cell_data, keep)
    if merged.n_points < tri.n_points:  # a merged point's normal is one of its corners': stale
        out.point_data.pop("Normals", None)
    out.field_data.clear()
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
