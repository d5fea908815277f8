"""Faces as separate triangles, each carrying its own normal and centroid (for flat shading)."""
from __future__ import annotations

import numpy as np
import pyvista as pv

from filters.constants import UNIT_DIRECTION_ARRAYS


def _unit_rows(a: np.ndarray) -> np.ndarray:
    length = np.linalg.norm(a, axis=1, keepdims=True)
    return np.divide(a, length, out=np.zeros_like(a, dtype=np.float64), where=length > 0)


def face_normals(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Unit right-handed normals ``(p1 − p0) × (p2 − p0)`` of ``(n, 3)`` triangles; zero where degenerate."""
    p = np.asarray(points, dtype=np.float64)[triangles]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return np.divide(n, length, out=np.zeros_like(n), where=length > 0)


def explode_faces(mesh: pv.PolyData) -> pv.PolyData:
    """Return a copy of ``mesh`` in which no two triangles share a point, for flat shading.

    Every point gets ``point_data["Normals"]`` (its face's unit normal, float32) and
    ``point_data["Centroid"]`` (its face's centroid); every other point array of ``mesh``
    carries its value at the face's centroid (the mean of the three corners; unit direction arrays,
    :data:`~filters.constants.UNIT_DIRECTION_ARRAYS`, renormalised; 8-bit colours rounded, still
    8-bit; other integers as float64), so a vertex shader sees the face's own values at each of its corners and
    evaluates the face once; the active texture coordinates stay per corner (a texture varies
    across the face) and active. Cell arrays are kept per triangle, and numeric ones are also
    given at each face's corners as point arrays of the same name (unless a point array has
    it), so a vertex shader sees cell colours too. Polygons are triangulated first; lines and
    vertices dropped. The active scalars stay the input's, as point data (none when it had
    none), so ``plotter.add_mesh(explode_faces(mesh))`` is not coloured by its normals.
    """
    tri = mesh.triangulate() if not mesh.is_all_triangles else mesh
    triangles = tri.regular_faces if tri.n_cells else np.empty((0, 3), dtype=np.int64)
    points = np.asarray(tri.points, dtype=np.float64)
    corners = points[triangles].reshape(-1, 3)
    centroids = np.repeat(points[triangles].mean(axis=1), 3, axis=0)
    normals = np.repeat(face_normals(points, triangles), 3, axis=0)
    faces = np.arange(len(corners)).reshape(-1, 3)
    out = pv.PolyData(corners, np.hstack([np.full((len(faces), 1), 3), faces]).ravel())
    uv_name = tri.point_data.active_texture_coordinates_name
    for name in tri.point_data.keys():
        if name == "Normals":
            continue
        values = np.asarray(tri.point_data[name])
        if name == uv_name:
            out.point_data[name] = values[triangles].reshape(-1, values.shape[1])
            out.point_data.active_texture_coordinates_name = name
            continue
        if values.dtype.kind not in "fiu":  # strings and other non-numeric arrays have no mean
            continue
        at_centroid = values[triangles].mean(axis=1)
        if name in UNIT_DIRECTION_ARRAYS:
            at_centroid = _unit_rows(at_centroid)
        if values.dtype == np.uint8:  # colours (VTK draws unsigned char arrays as colours, 0–255): still colours
            at_centroid = np.rint(at_centroid)
        out.point_data[name] = np.repeat(at_centroid, 3, axis=0).astype(values.dtype if values.dtype.kind == "f" or values.dtype == np.uint8 else np.float64)
    for name in tri.cell_data.keys():
        if name != "Normals":
            values = np.asarray(tri.cell_data[name])
            out.cell_data[name] = values
            if name not in out.point_data and values.dtype.kind in "fiu":  # the face's value at its corners
                out.point_data[name] = np.repeat(values, 3, axis=0)
    out.point_data["Normals"] = normals.astype(np.float32)
    out.point_data["Centroid"] = centroids.astype(np.float32)
    out.point_data.active_normals_name = "Normals"
    active = tri.point_data.active_scalars_name or tri.cell_data.active_scalars_name
    out.point_data.active_scalars_name = active if active in out.point_data else None  # not the normals: no colours
    return out
