"""Principal curvature directions per vertex (Rusinkiewicz 2004), for tangent-field shading.

pymeshlab's ``compute_curvature_principal_directions_per_vertex`` was measured first and
not used: its default (quadric fitting) aborts the process on meshes with boundaries (a
split mesh from ``normals`` has them at every crease), Taubin's estimate is off by 10°
(median) on a regular torus, and PCA depends on a neighbourhood scale, swapping the two
directions when that is small and taking seconds when it is large.
"""
from __future__ import annotations

import numpy as np
import pyvista as pv

from filters import _vtk
from filters.constants import DEGENERATE_FACE, FLIPPED_NORMALS
from filters.normals import fill_missing_normals, weighted_vertex_normals


def _unit(v: np.ndarray) -> np.ndarray:
    length = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, length, out=np.zeros_like(v), where=length > 0)


def tangent_frames(normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Orthonormal tangents ``(u, v)`` with ``u x v = n`` for unit ``normals`` (n, 3).

    ``u`` is ``n x a`` normalised, ``a`` the coordinate axis least aligned with ``n``.
    """
    axis = np.zeros_like(normals)
    axis[np.arange(len(normals)), np.argmin(np.abs(normals), axis=1)] = 1.0
    u = _unit(np.cross(normals, axis))
    return u, np.cross(normals, u)


def principal_directions(points: np.ndarray, faces: np.ndarray, normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Directions of largest and smallest curvature magnitude per vertex.

    points : (n, 3) float
    faces : (m, 3) int
    normals : (n, 3) unit vertex normals

    Each face's second fundamental form is fitted by least squares to the change of the
    vertex normals along its three edges, turned into each corner's tangent frame and
    averaged with a third of the face area as weight (Rusinkiewicz 2004, "Estimating
    curvatures and their derivatives on triangle meshes"). Degenerate faces get no weight.
    Returns two ``(n, 3) float64`` arrays of unit tangents, ``max x min = n``. Where the
    curvature is the same in every direction (a plane, an exact sphere, a vertex without
    faces) the directions are arbitrary: ``max`` is then the ``u`` of :func:`tangent_frames`.
    """
    p = np.asarray(points, dtype=np.float64)
    n = np.asarray(normals, dtype=np.float64)
    u, v = tangent_frames(n)
    corner = p[faces]  # (m, 3 corners, 3)
    corner_normal = n[faces]
    edge = corner[:, [2, 0, 1]] - corner[:, [1, 2, 0]]  # edge i is opposite corner i
    d_normal = corner_normal[:, [2, 0, 1]] - corner_normal[:, [1, 2, 0]]

    face_u = _unit(edge[:, 0])
    cross = np.cross(edge[:, 0], edge[:, 1])
    twice_area = np.linalg.norm(cross, axis=1)
    keep = twice_area > DEGENERATE_FACE * (edge**2).sum(axis=2).max(axis=1)
    face_n = _unit(cross)
    face_v = np.cross(face_n, face_u)

    # least squares for II = [[e, f], [f, g]]: II (edge.u, edge.v) = (dn.u, dn.v) on each edge
    a = np.einsum("mij,mj->mi", edge, face_u)
    b = np.einsum("mij,mj->mi", edge, face_v)
    c = np.einsum("mij,mj->mi", d_normal, face_u)
    d = np.einsum("mij,mj->mi", d_normal, face_v)
    lhs = np.zeros((len(faces), 3, 3))
    lhs[:, 0, 0] = (a * a).sum(1)
    lhs[:, 1, 1] = (a * a + b * b).sum(1)
    lhs[:, 2, 2] = (b * b).sum(1)
    lhs[:, 0, 1] = lhs[:, 1, 0] = lhs[:, 1, 2] = lhs[:, 2, 1] = (a * b).sum(1)
    rhs = np.stack([(a * c).sum(1), (b * c + a * d).sum(1), (b * d).sum(1)], axis=1)
    lhs[~keep] = np.eye(3)
    rhs[~keep] = 0.0
    e, f, g = np.linalg.solve(lhs, rhs[:, :, None])[:, :, 0].T

    # rotate each corner's vertex frame into the face plane, then read II in it: (m, 3 corners)
    up, vp = u[faces], v[faces]
    fn, fu, fv = face_n[:, None], face_u[:, None], face_v[:, None]
    cos = np.einsum("mij,mij->mi", corner_normal, np.broadcast_to(fn, corner_normal.shape))
    flipped = cos <= FLIPPED_NORMALS
    up[flipped], vp[flipped], cos[flipped] = -up[flipped], -vp[flipped], 1.0
    towards = fn - cos[..., None] * corner_normal
    bisector = (corner_normal + fn) / (1.0 + cos[..., None])
    up -= bisector * (up * towards).sum(axis=2, keepdims=True)
    vp -= bisector * (vp * towards).sum(axis=2, keepdims=True)
    u1, v1 = (up * fu).sum(axis=2), (up * fv).sum(axis=2)
    u2, v2 = (vp * fu).sum(axis=2), (vp * fv).sum(axis=2)
    e, f, g = e[:, None], f[:, None], g[:, None]
    weight = (np.where(keep, twice_area, 0.0) / 6.0)[:, None]
    index, n_points = faces.ravel(), len(p)

    def average(value: np.ndarray) -> np.ndarray:
        return np.bincount(index, weights=(weight * value).ravel(), minlength=n_points) / total

    total = np.bincount(index, weights=np.broadcast_to(weight, faces.shape).ravel(), minlength=n_points)
    total[total == 0] = 1.0
    ku = average(u1 * u1 * e + 2 * u1 * v1 * f + v1 * v1 * g)
    kuv = average(u1 * u2 * e + (u1 * v2 + u2 * v1) * f + v1 * v2 * g)
    kv = average(u2 * u2 * e + 2 * u2 * v2 * f + v2 * v2 * g)

    # eigenvector of the larger eigenvalue of [[ku, kuv], [kuv, kv]] at angle theta from u
    theta = 0.5 * np.arctan2(2.0 * kuv, ku - kv)
    radius = np.hypot(0.5 * (ku - kv), kuv)
    mean = 0.5 * (ku + kv)
    larger_first = np.abs(mean + radius) >= np.abs(mean - radius)
    theta = np.where(larger_first, theta, theta + 0.5 * np.pi)
    maximum = np.cos(theta)[:, None] * u + np.sin(theta)[:, None] * v
    return maximum, np.cross(n, maximum)


def curvature_directions(mesh: pv.PolyData) -> pv.PolyData:
    """Return a copy of ``mesh`` with principal curvature directions per vertex.

    Adds ``point_data["MaxCurvatureDirection"]`` and ``point_data["MinCurvatureDirection"]``:
    float32 unit tangents (perpendicular to the vertex normal), the directions of largest
    and smallest curvature magnitude, with ``max x min = normal``; see
    :func:`principal_directions`. The vertex normals are ``point_data["Normals"]`` when
    present (so the directions are tangent to what is shaded), else angle-weighted normals
    computed here; zero normals are filled as in ``normals``. The directions are never NaN:
    where curvature does not single one out (planes, umbilics, unreferenced points) they are
    arbitrary but deterministic. The mesh is triangulated if needed.

    Raises ``ValueError`` for non-finite point coordinates or a mesh without polygons.
    """
    _vtk.check_finite(np.asarray(mesh.points))
    out = _vtk.triangles(mesh).copy(deep=False)
    if out.n_cells == 0:
        raise ValueError("curvature directions need a mesh with at least one polygon; this one has none")
    points = np.asarray(out.points)
    faces = _vtk.faces(out)
    if "Normals" in out.point_data:
        normals = np.asarray(out.point_data["Normals"], dtype=np.float32).copy()
        length = np.linalg.norm(normals, axis=1, keepdims=True)
        np.divide(normals, length, out=normals, where=length > 0)
    else:
        normals = weighted_vertex_normals(points, faces, "angle")
    fill_missing_normals(normals, faces, points)
    maximum, minimum = principal_directions(points, faces, normals)
    out.point_data["MaxCurvatureDirection"] = maximum.astype(np.float32)
    out.point_data["MinCurvatureDirection"] = minimum.astype(np.float32)
    return out
