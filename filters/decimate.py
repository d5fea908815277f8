"""Decimation to a target face count: pymeshlab's quadric edge collapse (Garland & Heckbert
1997) of the welded mesh, keeping boundaries and creases.

Primitives and many files duplicate vertices along seams (a cylinder's rim for its caps and
side, a sphere's seam for its texture coordinates): to the collapse each duplicate is a
boundary, so the mesh is welded first (points closer than :data:`WELD` of its diagonal merge,
as ``clean`` merges them). pymeshlab's ``meshing_decimation_quadric_edge_collapse`` keeps
boundaries itself (``preserveboundary``) and refuses collapses that flip a face
(``preservenormal``); a crease needs no option of its own, since the quadric of a vertex on it
holds the planes of both sides, so a collapse moves along the crease, not across it (Garland &
Heckbert 1997). Faces with a corner on a crease are left out of the selection it collapses
first (``selected``), so creases keep their exact vertices where the target allows; when that
stops short of the target, the collapse goes on over the whole mesh. Point arrays come to the new vertices
from the nearest old vertex, cell arrays to the new faces from the old face with the nearest
centroid. Normals are dropped when the weld merged points (as ``clean`` drops them: a merged
rim point would keep a cap's or the side's normal, and the cylinder streaks black and white), so
a later ``normals`` step or the scene computes them with the object's crease angle; a mesh
that was already welded keeps its own (a scan's measured normals), from the nearest old vertex.
"""
from __future__ import annotations

import numpy as np
import pyvista as pv

from filters.clean import clean
from filters.explode import face_normals

#: Points closer than this fraction of the bounding-box diagonal are one vertex to the collapse.
WELD = 1e-6
#: A result may have at most this many times the target's faces; more is a target it cannot honour.
SLACK = 1.5
#: Seconds per input face (weld, creases, pymeshlab's copy) and per face removed (the collapse),
#: fitted to spheres of 130,048 faces to 1,000 (4.2 s) and to 100,000 (1.9 s) and of 293,376 to
#: 1,000 (10.8 s) on 2 cores shared with other work (benchmarks/RESULTS.md, scene work).
SECONDS_PER_FACE, SECONDS_PER_REMOVED = 1e-5, 2.7e-5
#: Most seconds one decimate may take by :func:`decimate_seconds`.
MAX_SECONDS = 10.0


def decimate_seconds(n_faces: int, faces: int) -> float:
    """Estimated seconds to decimate ``n_faces`` triangles to ``faces`` (0 when already at or
    below it); ``ValueError`` past :data:`MAX_SECONDS`."""
    if n_faces <= faces:
        return 0.0
    seconds = n_faces * SECONDS_PER_FACE + (n_faces - faces) * SECONDS_PER_REMOVED
    if seconds > MAX_SECONDS:
        raise ValueError(f"decimating {n_faces} faces to {faces} takes about {seconds:.0f} s, more than "
                         f"{MAX_SECONDS:g} s: decimate the mesh once beforehand and read the result")
    return seconds


def crease_edges(points: np.ndarray, faces: np.ndarray, crease_angle: float) -> np.ndarray:
    """``(k, 2) int``: edges whose two faces meet at more than ``crease_angle`` degrees.

    points : (n, 3) float; faces : (m, 3) int. Edges with one face (boundaries) or more than
    two are not creases here.
    """
    normals = face_normals(points, faces)
    edges = np.sort(faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    owner = np.repeat(np.arange(len(faces)), 3)
    order = np.lexsort((edges[:, 1], edges[:, 0]))
    edges, owner = edges[order], owner[order]
    same = np.all(edges[1:] == edges[:-1], axis=1)
    single = same & np.r_[~same[1:], True] & np.r_[True, ~same[:-1]]  # exactly two faces share the edge
    first, second = owner[:-1][single], owner[1:][single]
    cos = np.einsum("ij,ij->i", normals[first], normals[second])
    sharp = cos < np.cos(np.radians(crease_angle))
    return edges[:-1][single][sharp]


def crease_vertices(points: np.ndarray, faces: np.ndarray, crease_angle: float) -> np.ndarray:
    """``(n,) bool``: vertices on a crease (:func:`crease_edges`)."""
    out = np.zeros(len(points), dtype=bool)
    out[crease_edges(points, faces, crease_angle).ravel()] = True
    return out


def decimate(mesh: pv.PolyData, faces: int, crease_angle: float = 30.0) -> pv.PolyData:
    """``mesh`` welded and reduced to about ``faces`` triangles; a mesh already at or below it
    is returned as a triangulated copy.

    faces : target face count, at least 4
    crease_angle : degrees; edges sharper than this are creases (180: none), whose faces are
        collapsed last

    Point arrays follow each new point's nearest old one; normals only when nothing was welded.

    Raises ``ValueError`` when the work is more than :data:`MAX_SECONDS` by
    :func:`decimate_seconds` (checked first), and when the result has more than :data:`SLACK`
    times ``faces``: the message says how many faces it reached.
    """
    import pymeshlab  # its import costs ~0.3 s, and a plain render needs neither
    from scipy.spatial import cKDTree

    if faces < 4:
        raise ValueError(f"faces must be at least 4, got {faces}")
    tri = mesh.triangulate() if not mesh.is_all_triangles else mesh
    if tri.n_cells <= faces:
        return tri.copy()
    decimate_seconds(tri.n_cells, faces)
    welded = clean(tri, WELD * _diagonal(tri))
    points = np.asarray(welded.points, dtype=np.float64)
    triangles = np.asarray(welded.regular_faces, dtype=np.int32)
    keep = crease_vertices(points, triangles, crease_angle)[triangles].any(axis=1)
    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(vertex_matrix=points, face_matrix=triangles, f_scalar_array=np.where(keep, 0.0, 1.0)))
    ms.compute_selection_by_condition_per_face(condselect="fq > 0.5")
    for selected in (True, False):  # creases kept where the target allows, else the quadrics alone keep them
        ms.meshing_decimation_quadric_edge_collapse(targetfacenum=int(faces), preserveboundary=True, preservenormal=True,
                                                     selected=selected, autoclean=True)
        if ms.current_mesh().face_number() <= faces:
            break
    out_mesh = ms.current_mesh()
    new_points, new_faces = out_mesh.vertex_matrix(), out_mesh.face_matrix()
    if len(new_faces) > SLACK * faces:
        raise ValueError(f"decimate reached {len(new_faces)} faces, not about {faces}: it keeps boundaries and never "
                         f"flips a face; ask for at least {len(new_faces)} faces")
    out = pv.PolyData.from_regular_faces(new_points.astype(tri.points.dtype), new_faces)
    if welded.point_data:
        _, nearest = cKDTree(points).query(new_points)
        for name in welded.point_data.keys():
            out.point_data[name] = np.asarray(welded.point_data[name])[nearest]
    if welded.cell_data:
        _, nearest = cKDTree(points[triangles].mean(axis=1)).query(new_points[new_faces].mean(axis=1))
        for name in welded.cell_data.keys():
            out.cell_data[name] = np.asarray(welded.cell_data[name])[nearest]
    return out


def _diagonal(mesh: pv.PolyData) -> float:
    """Length of ``mesh``'s bounding-box diagonal."""
    lo, hi = np.asarray(mesh.bounds, dtype=np.float64).reshape(3, 2).T
    return float(np.linalg.norm(hi - lo))
