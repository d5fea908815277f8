"""Crease-aware, weighted per-vertex normals.

VTK's ``vtkPolyDataNormals`` does the topology (splitting each vertex into one copy per
smooth group of faces around it) and the uniform weighting; the other weightings are
recomputed on its split mesh by :func:`weighted_vertex_normals`, an array core in the
manner of trimesh's ``weighted_vertex_normals``.
"""
from __future__ import annotations

import numpy as np
import pyvista as pv
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals

from filters import _vtk
from filters.constants import DEGENERATE_FACE, FALLBACK_NORMAL

#: Face weightings of a vertex normal, as accepted by :func:`normals`.
WEIGHTINGS = ("uniform", "area", "angle", "max")


def weighted_vertex_normals(points: np.ndarray, faces: np.ndarray, weighting: str = "angle") -> np.ndarray:
    """Unit vertex normals as the weighted sum of the adjacent face normals.

    points : (n, 3) float
    faces : (m, 3) int, right-handed: the normal of ``(a, b, c)`` is ``(b - a) x (c - a)``
    weighting : ``area`` (face area), ``angle`` (the face's angle at the vertex; Thürmer &
        Wüthrich 1998) or ``max`` (``(e1 x e2) / (|e1|² |e2|²)`` for the two edges at the
        vertex; Max 1999, exact for vertices on a sphere)

    Returns ``(n, 3) float32``. Degenerate faces (see ``constants.DEGENERATE_FACE``) get no
    weight; a vertex with no other face gets a zero row. Edges are formed in the points'
    precision, the rest in float32 and the sums in float64.
    """
    if weighting not in WEIGHTINGS[1:]:
        raise ValueError(f"weighting must be one of area, angle, max; got {weighting!r}")
    n_points = len(points)
    corners = np.ascontiguousarray(faces.T)  # (3, m): corner k of every face
    # edge k runs from corner k to corner k+1: E[k] = p[k+1] - p[k]
    edges = []
    for axis in range(3):
        coordinate = np.ascontiguousarray(points[:, axis])[corners]
        edges.append((coordinate[[1, 2, 0]] - coordinate).astype(np.float32, copy=False))
    ex, ey, ez = edges
    nx = ey[0] * ez[1] - ez[0] * ey[1]  # E[0] x E[1] = (b - a) x (c - a)
    ny = ez[0] * ex[1] - ex[0] * ez[1]
    nz = ex[0] * ey[1] - ey[0] * ex[1]
    twice_area = np.sqrt(nx * nx + ny * ny + nz * nz)
    squared = ex * ex
    squared += ey * ey
    squared += ez * ez  # (3, m): |E[k]|²
    keep = twice_area > DEGENERATE_FACE * squared.max(axis=0)
    degenerate = not keep.all()
    if degenerate:
        for n in (nx, ny, nz):
            n[~keep] = 0.0

    previous = [2, 0, 1]  # the edge arriving at corner k is E[k-1]
    if weighting == "area":
        weights = np.ones(3, dtype=np.float32)[:, None]
    elif weighting == "angle":
        dot = ex * ex[previous]
        dot += ey * ey[previous]
        dot += ez * ez[previous]  # E[k]·E[k-1] = -|E[k]||E[k-1]| cos(angle at k)
        sine_scale = np.where(keep, twice_area, 1.0) if degenerate else twice_area
        weights = np.arctan2(twice_area, -dot)
        weights /= sine_scale  # angle / |n|: the unit face normal times the angle
    else:
        weights = squared * squared[previous]
        if degenerate:
            weights[:, ~keep] = 1.0
        np.divide(1.0, weights, out=weights)

    index = corners.ravel()
    sums = [np.bincount(index, weights=(weights * n).ravel(), minlength=n_points) for n in (nx, ny, nz)]
    length = np.sqrt(sums[0] ** 2 + sums[1] ** 2 + sums[2] ** 2)
    out = np.zeros((n_points, 3), dtype=np.float32)
    for axis, total in enumerate(sums):
        np.divide(total, length, out=out[:, axis], where=length > 0, casting="unsafe")
    return out


def fill_missing_normals(normals: np.ndarray, faces: np.ndarray, points: np.ndarray) -> int:
    """Give every zero row of ``normals`` (modified in place) the normal of its neighbours.

    normals : (n, 3) float32 unit or zero rows
    faces : (m, 3) int
    points : (n, 3) float

    A vertex with a zero normal takes the normalised sum of the normals of the vertices it
    shares a face with and of the points at exactly its position (the other smooth groups
    of a split vertex), repeated ring by ring outwards. A vertex that still has none (an
    unreferenced point, a component of degenerate faces only) gets
    ``constants.FALLBACK_NORMAL``. Returns how many rows were zero.
    """
    missing = ~normals.any(axis=1)
    count = int(missing.sum())
    if count == 0:
        return 0
    touching = faces[missing[faces].any(axis=1)]
    target = touching[:, [0, 0, 1, 1, 2, 2]].ravel()
    source = touching[:, [1, 2, 0, 2, 0, 1]].ravel()
    candidates = np.flatnonzero(np.isin(points[:, 0], points[missing, 0]))
    _, group = np.unique(points[candidates], axis=0, return_inverse=True)
    group = group.ravel()
    while missing.any():
        known = ~missing
        total = np.zeros((len(normals), 3))
        from_faces = known[source]
        from_points = known[candidates]
        for axis in range(3):
            total[:, axis] = np.bincount(target[from_faces], weights=normals[source[from_faces], axis], minlength=len(normals))
            per_group = np.bincount(group[from_points], weights=normals[candidates[from_points], axis], minlength=group.max() + 1)
            total[candidates, axis] += per_group[group]
        length = np.linalg.norm(total, axis=1)
        found = missing & (length > 0)
        if not found.any():
            break
        normals[found] = total[found] / length[found, None]
        missing &= ~found
    normals[missing] = FALLBACK_NORMAL
    return count


def normals(mesh: pv.PolyData, crease_angle: float = 30.0, weighting: str = "angle") -> pv.PolyData:
    """Return a triangle copy of ``mesh`` with crease-aware vertex normals.

    crease_angle : degrees in [0, 180]. Where the angle between the normals of two faces
        sharing an edge exceeds it, the edge is a crease and its vertices are split: each
        vertex gets one copy per smooth group of faces around it (a cube corner becomes
        three). Non-manifold edges are creases too; 180 never splits.
    weighting : ``uniform`` (unit face normals averaged: VTK's), ``area``, ``angle``
        (Thürmer & Wüthrich 1998, the default) or ``max`` (Max 1999); see
        :func:`weighted_vertex_normals`.

    The normals are float32 unit vectors in ``point_data["Normals"]``, set active; other
    point data is carried to the split copies. Existing normals are recomputed. No normal
    is NaN or zero: a vertex whose faces are all degenerate, or that has none, gets one from
    :func:`fill_missing_normals`; how many did is in ``field_data["fallback_normals"]``.

    Raises ``ValueError`` for an unknown weighting, a crease angle outside [0, 180], or
    non-finite point coordinates.
    """
    if weighting not in WEIGHTINGS:
        raise ValueError(f"normals weighting must be one of {', '.join(WEIGHTINGS)}; got {weighting!r}")
    if not 0.0 <= crease_angle <= 180.0:
        raise ValueError(f"normals crease_angle must be in [0, 180] degrees, got {crease_angle!r}")
    _vtk.check_finite(np.asarray(mesh.points))

    source = _vtk.triangles(mesh).copy(deep=False)
    for data in (source.point_data, source.cell_data):  # else VTK may hand back the old ones
        for name in {data.active_normals_name, "Normals"} & set(data.keys()):
            data.remove(name)
    split = vtkPolyDataNormals()
    split.SetInputData(source)
    split.SetFeatureAngle(float(crease_angle))
    split.SetSplitting(crease_angle < 180.0)
    split.ConsistencyOff()
    split.AutoOrientNormalsOff()
    split.ComputeCellNormalsOff()
    split.Update()
    out = pv.wrap(split.GetOutput())

    faces = _vtk.faces(out)
    points = np.asarray(out.points)
    if weighting == "uniform":
        result = np.asarray(out.point_data["Normals"])  # a view: filled in place
    else:
        result = weighted_vertex_normals(points, faces, weighting)
    filled = fill_missing_normals(result, faces, points)
    if weighting != "uniform":
        out.point_data["Normals"] = result
        out.point_data.active_normals_name = "Normals"
    out.field_data["fallback_normals"] = np.array([filled], dtype=np.int64)
    return out
