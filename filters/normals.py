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
from filters.constants import DEGENERATE_FACE, FALLBACK_NORMAL, NORMALS_BLOCK

#: Face weightings of a vertex normal, as accepted by :func:`normals`.
WEIGHTINGS = ("uniform", "area", "angle", "max")


def weighted_vertex_normals(
    points: np.ndarray, faces: np.ndarray, weighting: str = "angle", out: np.ndarray | None = None
) -> np.ndarray:
    """Unit vertex normals as the weighted sum of the adjacent face normals.

    points : (n, 3) float
    faces : (m, 3) int, right-handed: the normal of ``(a, b, c)`` is ``(b - a) x (c - a)``
    weighting : ``area`` (face area), ``angle`` (the face's angle at the vertex; Thürmer &
        Wüthrich 1998) or ``max`` (``(e1 x e2) / (|e1|² |e2|²)`` for the two edges at the
        vertex; Max 1999, exact for vertices on a sphere)
    out : (n, 3) float32, optional; written in place and returned

    Returns ``(n, 3) float32``. Degenerate faces (see ``constants.DEGENERATE_FACE``) get no
    weight; a vertex with no other face gets a zero row. Edges are formed in the points'
    precision and measured in units of the first block's longest edge (so neither the mesh's
    scale nor its distance from the origin matters), the rest is float32 and each block's sums
    float64. Faces are taken in blocks of ``NORMALS_BLOCK`` with reused buffers, so the work
    stays in cache and no full-size temporaries are allocated.
    """
    if weighting not in WEIGHTINGS[1:]:
        raise ValueError(f"weighting must be one of area, angle, max; got {weighting!r}")
    if out is None:
        out = np.empty((len(points), 3), dtype=np.float32)
    out[:] = 0.0
    block = min(NORMALS_BLOCK, max(len(faces), 1))
    unit = None  # the longest edge component of the first block, the length unit of all blocks
    coords = np.empty((3, block), dtype=points.dtype)  # one coordinate of the three corners
    edges = np.empty((3, 3, block), dtype=np.float32)  # axis, k: E[k] = p[k+1] - p[k]
    squared = np.empty((3, block), dtype=np.float32)  # |E[k]|²
    weights = np.empty((3, block), dtype=np.float32)
    scratch = np.empty((3, block), dtype=np.float32)
    normal = np.empty((3, block), dtype=np.float32)  # face normal (b - a) x (c - a), per axis
    area = np.empty(block, dtype=np.float32)  # twice the face area, |normal|
    spare = np.empty(block, dtype=np.float32)
    contribution = np.empty((3, block), dtype=np.float64)
    corners = np.empty((3, block), dtype=np.intp)

    for start in range(0, len(faces), block):
        m = min(block, len(faces) - start)
        ids, co, ed, sq, w = corners[:, :m], coords[:, :m], edges[:, :, :m], squared[:, :m], weights[:, :m]
        tmp, nrm, ar, sp, con = scratch[:, :m], normal[:, :m], area[:m], spare[:m], contribution[:, :m]
        np.copyto(ids, faces[start : start + m].T)
        for axis in range(3):
            np.take(points[:, axis], ids, out=co)
            for k in range(3):
                np.subtract(co[(k + 1) % 3], co[k], out=ed[axis, k], casting="unsafe")
        if unit is None:  # in this unit |normal|² and max's |e|⁴ stay inside float32's range
            longest = float(max(ed.max(), -ed.min()))
            unit = np.float32(1.0 / longest if longest > 0 else 1.0)
        ed *= unit
        for axis in range(3):  # normal = E[0] x E[1]
            a, b = (axis + 1) % 3, (axis + 2) % 3
            np.multiply(ed[a, 0], ed[b, 1], out=nrm[axis])
            np.multiply(ed[b, 0], ed[a, 1], out=sp)
            nrm[axis] -= sp
        np.multiply(nrm, nrm, out=tmp)
        np.sum(tmp, axis=0, out=ar)
        np.sqrt(ar, out=ar)
        np.multiply(ed[0], ed[0], out=sq)
        for axis in (1, 2):
            np.multiply(ed[axis], ed[axis], out=tmp)
            sq += tmp
        np.max(sq, axis=0, out=sp)
        sp *= DEGENERATE_FACE
        degenerate = ar <= sp
        any_degenerate = degenerate.any()
        if any_degenerate:
            nrm[:, degenerate] = 0.0

        if weighting == "area":
            w[:] = 1.0
        elif weighting == "angle":
            for k in range(3):  # E[k]·E[k-1] = -|E[k]||E[k-1]| cos(angle at corner k)
                np.multiply(ed[0, k], ed[0, k - 1], out=tmp[k])
                for axis in (1, 2):
                    np.multiply(ed[axis, k], ed[axis, k - 1], out=sp)
                    tmp[k] += sp
            np.negative(tmp, out=tmp)
            np.arctan2(ar, tmp, out=w)
            if any_degenerate:
                ar[degenerate] = 1.0
            w /= ar  # angle / |normal|: the unit face normal times the angle
        else:
            for k in range(3):
                np.multiply(sq[k], sq[k - 1], out=w[k])
            if any_degenerate:
                w[:, degenerate] = 1.0
            np.divide(1.0, w, out=w)

        low, high = int(ids.min()), int(ids.max()) + 1
        ids -= low
        index = ids.ravel()  # a view for a full block, a copy for the last
        for axis in range(3):
            np.multiply(w, nrm[axis], out=con)
            out[low:high, axis] += np.bincount(index, weights=con.ravel(), minlength=high - low)

    length = np.sqrt(np.einsum("ij,ij->i", out, out, dtype=np.float64))  # |out|² can leave float32's range
    np.divide(out, length[:, None], out=out, where=length[:, None] > 0)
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
    zero = np.flatnonzero(normals[:, 0] == 0)  # cheaper than a norm of every row
    zero = zero[(normals[zero, 1] == 0) & (normals[zero, 2] == 0)]
    if len(zero) == 0:
        return 0
    missing = np.zeros(len(normals), dtype=bool)
    missing[zero] = True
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
            by_face = normals[source[from_faces], axis]
            total[:, axis] = np.bincount(target[from_faces], weights=by_face, minlength=len(normals))
            by_point = normals[candidates[from_points], axis]
            total[candidates, axis] += np.bincount(group[from_points], weights=by_point, minlength=group.max() + 1)[group]
        length = np.linalg.norm(total, axis=1)
        found = missing & (length > 0)
        if not found.any():
            break
        normals[found] = total[found] / length[found, None]
        missing &= ~found
    normals[missing] = FALLBACK_NORMAL
    return len(zero)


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

    Raises ``ValueError`` for an unknown weighting, a crease angle outside [0, 180],
    non-finite point coordinates, or a mesh without polygons.
    """
    if weighting not in WEIGHTINGS:
        raise ValueError(f"normals weighting must be one of {', '.join(WEIGHTINGS)}; got {weighting!r}")
    if not 0.0 <= crease_angle <= 180.0:
        raise ValueError(f"normals crease_angle must be in [0, 180] degrees, got {crease_angle!r}")
    _vtk.check_finite(np.asarray(mesh.points))

    source = _vtk.triangles(mesh).copy(deep=False)
    if source.n_cells == 0:
        raise ValueError("normals need a mesh with at least one polygon; this one has none")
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
    result = np.asarray(out.point_data["Normals"])  # VTK's float32 uniform normals, a view
    if weighting != "uniform":
        weighted_vertex_normals(points, faces, weighting, out=result)
    filled = fill_missing_normals(result, faces, points)
    out.field_data["fallback_normals"] = np.array([filled], dtype=np.int64)
    return out
