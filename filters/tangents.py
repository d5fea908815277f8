"""Tangent fields from texture coordinates: the direction in which ``u`` or ``v`` grows."""
from __future__ import annotations

from typing import Literal

import numpy as np
import pyvista as pv

from filters import _vtk


def texture_tangents(mesh: pv.PolyData, coordinate: Literal["u", "v"]) -> pv.PolyData:
    """Return a copy of ``mesh`` with ``point_data["Tangent"]``: per vertex, the unit direction
    in which texture coordinate ``coordinate`` grows.

    Per triangle the gradient direction of the surface position with respect to ``u`` (or
    ``v``) solves ``[e1 e2] = [dp/du dp/dv] [[du1 du2], [dv1 dv2]]`` on its two edges
    (Lengyel 2001); each vertex averages the unit face directions of its triangles weighted by
    area. Triangles whose texture coordinates are degenerate (zero area in uv) give no weight;
    a vertex with none gets a zero tangent (the shader then picks a fallback). float32.

    Raises ``ValueError`` when the mesh has no texture coordinates.
    """
    uv = mesh.active_texture_coordinates
    if uv is None:
        arrays = ", ".join(mesh.point_data.keys()) or "none"
        raise ValueError(f"tangent {coordinate!r} needs texture coordinates, and this mesh has none (point arrays: {arrays})")
    out = _vtk.triangles(mesh).copy(deep=False)
    faces = _vtk.faces(out)
    points = np.asarray(out.points, dtype=np.float64)
    uv = np.asarray(out.active_texture_coordinates, dtype=np.float64)
    p, t = points[faces], uv[faces]
    e1, e2 = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
    d1, d2 = t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]
    det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]
    if coordinate == "u":  # dp/du = (e1 dv2 − e2 dv1) / det
        grad = e1 * d2[:, 1:2] - e2 * d1[:, 1:2]
    else:  # dp/dv = (e2 du1 − e1 du2) / det
        grad = e2 * d1[:, 0:1] - e1 * d2[:, 0:1]
    grad *= np.sign(det)[:, None]
    length = np.linalg.norm(grad, axis=1, keepdims=True)
    area = 0.5 * np.linalg.norm(np.cross(e1, e2), axis=1, keepdims=True)
    weighted = np.divide(grad, length, out=np.zeros_like(grad), where=length > 0) * area
    index = faces.ravel()
    per_corner = np.repeat(weighted, 3, axis=0)
    total = np.stack([np.bincount(index, per_corner[:, k], minlength=len(points)) for k in range(3)], axis=1)
    norm = np.linalg.norm(total, axis=1, keepdims=True)
    out.point_data["Tangent"] = np.divide(total, norm, out=np.zeros_like(total), where=norm > 0).astype(np.float32)
    return out
