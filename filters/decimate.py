"""Decimation to a target face count: pymeshlab's quadric edge collapse (Garland & Heckbert
1997), keeping boundaries and creases.

pymeshlab's ``meshing_decimation_quadric_edge_collapse`` keeps boundaries itself
(``preserveboundary``) and refuses collapses that flip a face (``preservenormal``); it has no
crease option, so faces with a corner on a crease edge (dihedral angle above
``crease_angle``) are left out of the selection it collapses (``selected``), and creases
keep their exact vertices. Point arrays (normals a file brought among them) come to the new
vertices from the nearest old vertex, cell arrays to the new faces from the old face with the
nearest centroid.
"""
from __future__ import annotations

import numpy as np
import pyvista as pv

from filters.explode import face_normals


def crease_vertices(points: np.ndarray, faces: np.ndarray, crease_angle: float) -> np.ndarray:
    """``(n,) bool``: vertices on an edge whose two faces meet at more than ``crease_angle`` degrees.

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
    out = np.zeros(len(points), dtype=bool)
    out[edges[:-1][single][sharp].ravel()] = True
    return out


def decimate(mesh: pv.PolyData, faces: int, crease_angle: float = 30.0) -> pv.PolyData:
    """``mesh`` (triangulated) reduced to about ``faces`` triangles; a mesh already at or below it
    is returned as a triangulated copy.

    faces : target face count, at least 4
    crease_angle : degrees; faces touching a sharper edge are kept as they are (180: none)

    Point arrays, normals included, follow each new point's nearest old one.
    """
    import pymeshlab  # its import costs ~0.3 s, and a plain render needs neither
    from scipy.spatial import cKDTree

    if faces < 4:
        raise ValueError(f"faces must be at least 4, got {faces}")
    tri = mesh.triangulate() if not mesh.is_all_triangles else mesh
    triangles = np.asarray(tri.regular_faces, dtype=np.int32)
    if len(triangles) <= faces:
        return tri.copy()
    points = np.asarray(tri.points, dtype=np.float64)
    keep = crease_vertices(points, triangles, crease_angle)[triangles].any(axis=1)
    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(vertex_matrix=points, face_matrix=triangles,
                               f_scalar_array=np.where(keep, 0.0, 1.0)))
    ms.compute_selection_by_condition_per_face(condselect="fq > 0.5")
    ms.meshing_decimation_quadric_edge_collapse(targetfacenum=int(faces), preserveboundary=True, preservenormal=True,
                                                 selected=True, autoclean=True)
    out_mesh = ms.current_mesh()
    new_points, new_faces = out_mesh.vertex_matrix(), out_mesh.face_matrix()
    out = pv.PolyData.from_regular_faces(new_points.astype(tri.points.dtype), new_faces)
    if tri.point_data:
        _, nearest = cKDTree(points).query(new_points)
        for name in tri.point_data.keys():
            out.point_data[name] = np.asarray(tri.point_data[name])[nearest]
    if tri.cell_data:
        _, nearest = cKDTree(points[triangles].mean(axis=1)).query(new_points[new_faces].mean(axis=1))
        for name in tri.cell_data.keys():
            out.cell_data[name] = np.asarray(tri.cell_data[name])[nearest]
    return out
