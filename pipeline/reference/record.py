"""The float64 shading point (:class:`pipeline.lighting.shading_point.ShadingPoint`) of an object at given
points, filled as the shader fills it: normals, viewer directions, the direction field its
model reads and the diffuse colour ``C_d``, from the material or from a colormap whose scalars
are interpolated on the object's mesh; then the object's surface stage (:attr:`SceneObject.inputs`).
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from pipeline.lighting import get_model
from pipeline.lighting.evaluate import surface_record
from pipeline.lighting.shading_point import ShadingPoint
from pipeline.scene.scene import SceneObject
from pipeline.detail.kind import StagePoints
from pipeline.values.colormap import map_scalars, scalars


def shading_point(obj: SceneObject, color_space: str, p: np.ndarray, n: np.ndarray, v: np.ndarray,
                  t: np.ndarray | None = None, scalars: np.ndarray | None = None, at: StagePoints | None = None,
                  spectral: bool = False) -> ShadingPoint:
    """The shading point of ``obj`` at world points ``p``: normals ``n``, viewer directions ``v``,
    the direction field ``t`` (when its model needs one) and ``C_d``, as the shader fills it, then
    the object's surface stage with what it reads ``at`` the points (texture coordinates, the
    lookup's per-pixel steps, the frame ``(∂p/∂u, ∂p/∂v)``; its per-vertex data is interpolated
    here); none: the texel is applied later, per pixel (flat and Gouraud shade without it,
    :mod:`~pipeline.reference.mesh`).
    A colormap's ``scalars`` at the points are interpolated on the object's mesh when not given.
    ``spectral``: a texture's ``C_d`` is the texel alone (linear RGB), which the spectral shading
    uplifts and multiplies by the material colour's bands (:mod:`pipeline.reference.shade`)."""
    params = obj.config.material
    model = get_model(params.model)
    needs = model.needs(params)
    cd = None
    if obj.color_map is not None:
        values = scalars_on_mesh(obj, p) if scalars is None else scalars
        cd = map_scalars(obj.color_map, values, obj.scalar_range, color_space)
    elif "color" in needs and spectral and at is not None and obj.inputs.texture is not None:
        cd = np.ones_like(p)
    elif "color" in needs:
        cd = np.broadcast_to(model.diffuse_color(params).values(color_space), p.shape).copy()
    stage = None
    if at is not None and not obj.inputs.empty:
        vertex = {d.array: point_values_on_mesh(obj, d.array, p) for d in obj.inputs.vertex_data}
        stage = lambda s: obj.inputs.apply(s, color_space, replace(at, vertex=vertex))  # noqa: E731
    return surface_record(model, params, n, p, v, cd, t, stage)


def scalars_on_mesh(obj: SceneObject, p: np.ndarray) -> np.ndarray:
    """The colormap's scalar at points ``p`` near ``obj``'s surface: its point array interpolated
    (barycentric) at the closest point of the closest triangle, or its cell array's value there."""
    cmap = obj.color_map
    if cmap.array not in obj.mesh.point_data:
        cells, _ = obj.mesh.find_closest_cell(p, return_closest_point=True)
        return scalars(np.asarray(obj.mesh.cell_data[cmap.array])[cells], cmap.component)
    return values_on_mesh(obj, scalars(np.asarray(obj.mesh.point_data[cmap.array]), cmap.component), p)


def point_values_on_mesh(obj: SceneObject, array: str, p: np.ndarray) -> np.ndarray:
    """Point array ``array`` of ``obj``'s mesh ``(n_points, k)`` at points ``p`` (:func:`values_on_mesh`)."""
    return values_on_mesh(obj, np.asarray(obj.mesh.point_data[array], dtype=np.float64), p)


def values_on_mesh(obj: SceneObject, values: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Per-point ``values`` ``(n_points,)`` or ``(n_points, k)`` of ``obj``'s mesh interpolated
    (barycentric) at the closest point of the closest triangle to each of ``p``."""
    mesh = obj.mesh
    cells, closest = mesh.find_closest_cell(p, return_closest_point=True)
    tri = mesh.regular_faces[cells]
    corners = np.asarray(mesh.points, dtype=np.float64)[tri]
    e1, e2, q = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0], closest - corners[:, 0]
    d11, d12, d22 = (e1 * e1).sum(1), (e1 * e2).sum(1), (e2 * e2).sum(1)
    q1, q2 = (q * e1).sum(1), (q * e2).sum(1)
    det = np.where(d11 * d22 - d12 * d12 != 0, d11 * d22 - d12 * d12, 1.0)
    b1, b2 = (d22 * q1 - d12 * q2) / det, (d11 * q2 - d12 * q1) / det
    weights = np.stack([1 - b1 - b2, b1, b2], axis=1)
    if values.ndim == 1:
        return (weights * values[tri]).sum(axis=1)
    return np.einsum("ik,ikc->ic", weights, values[tri])
