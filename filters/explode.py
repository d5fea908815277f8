"""Faces as separate triangles, each carrying its own normal and centroid (for flat shading)."""
from __future__ import annotations

import numpy as np
import pyvista as pv


def face_normals(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Unit right-handed normals ``(p1 − p0) × (p2 − p0)`` of ``(n, 3)`` triangles; zero where degenerate."""
    p = np.asarray(points, dtype=np.float64)[triangles]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return np.divide(n, length, out=np.zeros_like(n), where=length > 0)


def explode_faces(mesh: pv.PolyData) -> pv.PolyData:
    """Return a copy of ``mesh`` in which no two triangles share a point.

    Every point gets ``point_data["Normals"]`` (its face's unit normal, float32) and
    ``point_data["Centroid"]`` (its face's centroid), so a vertex shader sees the face's own
    values at each of its corners. Polygons are triangulated first; lines and vertices dropped.
    """
    tri = mesh.triangulate() if not mesh.is_all_triangles else mesh
    triangles = tri.regular_faces if tri.n_cells else np.empty((0, 3), dtype=np.int64)
    points = np.asarray(tri.points, dtype=np.float64)
    corners = points[triangles].reshape(-1, 3)
    centroids = np.repeat(points[triangles].mean(axis=1), 3, axis=0)
    normals = np.repeat(face_normals(points, triangles), 3, axis=0)
    faces = np.arange(len(corners)).reshape(-1, 3)
    out = pv.PolyData(corners, np.hstack([np.full((len(faces), 1), 3), faces]).ravel())
    out.point_data["Normals"] = normals.astype(np.float32)
    out.point_data["Centroid"] = centroids.astype(np.float32)
    out.point_data.active_normals_name = "Normals"
    return out
