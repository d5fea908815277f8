"""Principal curvatures and their directions per vertex (Rusinkiewicz 2004), for colouring and tangent fields.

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


def principal_curvatures(
    points: np.ndarray, faces: np.ndarray, normals: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Principal curvatures ``k1 >= k2`` and their directions per vertex.

    points : (n, 3) float
    faces : (m, 3) int
    normals : (n, 3) unit vertex normals

    Each face's second fundamental form is fitted by least squares to the change of the
    vertex normals along its three edges, turned into each corner's tangent frame and
    averaged with a third of the face area as weight (Rusinkiewicz 2004, "Estimating
    curvatures and their derivatives on triangle meshes"). Degenerate faces get no weight.
    Curvature is positive where the surface bends away from its normal (a sphere with outward
    normals has ``k1 = k2 = 1/r``). Returns ``k1, k2`` ``(n,) float64`` and the unit tangents
    ``maximum`` (direction of ``k1``) and ``minimum`` (of ``k2``), ``(n, 3) float64``, with
    ``maximum x minimum = n``. Directions are line fields (``d`` and ``−d`` are the same
    direction); :func:`orient` gives them one sign. Where the curvature is the same in every
    direction (a plane, an exact sphere, a vertex without faces) they are arbitrary.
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
    maximum = np.cos(theta)[:, None] * u + np.sin(theta)[:, None] * v
    return mean + radius, mean - radius, maximum, np.cross(n, maximum)


def orient(minimum: np.ndarray, normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One sign for a principal direction field, so that interpolating it between vertices
    never cancels: ``minimum`` is flipped to agree with its dominant direction (the leading
    eigenvector of ``Σ d dᵀ``, its largest component made positive), and ``maximum`` is
    ``minimum x n`` (so ``maximum x minimum = n`` still holds). Returns ``(maximum, minimum)``."""
    moments = minimum.T @ minimum
    dominant = np.linalg.eigh(moments)[1][:, -1]
    dominant *= np.sign(dominant[np.argmax(np.abs(dominant))])
    minimum = np.where((minimum @ dominant)[:, None] < 0, -minimum, minimum)
    return np.cross(minimum, normals), minimum


def curvature(mesh: pv.PolyData) -> pv.PolyData:
    """Return a copy of ``mesh`` with principal curvatures and directions per vertex.

    Adds point arrays ``k1`` and ``k2`` (the principal curvatures, ``k1 >= k2``),
    ``mean_curvature`` (``(k1 + k2)/2``), ``gaussian_curvature`` (``k1·k2``), all float64, and
    ``curvature_max``, ``curvature_min``: float32 unit tangents (perpendicular to the vertex
    normal) along ``k1`` and ``k2``, oriented by :func:`orient`, with ``max x min = normal``;
    see :func:`principal_curvatures`. The vertex normals are ``point_data["Normals"]`` when
    present (so the directions are tangent to what is shaded), else angle-weighted normals
    computed here; zero normals are filled as in ``normals``. The directions are never NaN:
    where curvature does not single one out (planes, umbilics, unreferenced points) they are
    arbitrary but deterministic. The mesh is triangulated if needed.

    Raises ``ValueError`` for non-finite point coordinates or a mesh without polygons.
    """
    _vtk.check_finite(np.asarray(mesh.points))
    out = _vtk.triangles(mesh).copy(deep=False)
    if out.n_cells == 0:
        raise ValueError("curvature needs a mesh with at least one polygon; this one has none")
    points = np.asarray(out.points)
    faces = _vtk.faces(out)
    if "Normals" in out.point_data:
        normals = np.asarray(out.point_data["Normals"], dtype=np.float32).copy()
        length = np.linalg.norm(normals, axis=1, keepdims=True)
        np.divide(normals, length, out=normals, where=length > 0)
    else:
        normals = weighted_vertex_normals(points, faces, "angle")
    fill_missing_normals(normals, faces, points)
    k1, k2, _, minimum = principal_curvatures(points, faces, normals)
    maximum, minimum = orient(minimum, normals.astype(np.float64))
    out.point_data["k1"], out.point_data["k2"] = k1, k2
    out.point_data["mean_curvature"] = 0.5 * (k1 + k2)
    out.point_data["gaussian_curvature"] = k1 * k2
    out.point_data["curvature_max"] = maximum.astype(np.float32)
    out.point_data["curvature_min"] = minimum.astype(np.float32)
    return out
