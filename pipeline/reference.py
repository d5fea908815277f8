"""Float64 reference renderer: ray-cast analytic primitives, shade with the models' NumPy references.

Exact geometry and exact normals, the same camera rays as VTK's (pixel centres, vertical view
angle), the same conventions (SPEC §2, §4). It renders what a finely tessellated GPU image
converges to, so the two can be compared per pixel (CIEDE2000, :func:`delta_e`).
Supported sources: sphere, cube and plane primitives under any object transform.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pipeline.camera import Camera
from pipeline.colors import colour_science, encode_output
from pipeline.config import schema
from pipeline.lighting import get_model
from pipeline.scene import Scene, SceneObject

#: Intersections closer than this (relative to the ray parameter scale) are ignored.
_T_MIN = 1e-9


@dataclass
class ReferenceImage:
    """A reference render: 8-bit pixels, the unclamped shaded values, and which pixels hit what."""

    pixels: np.ndarray  # (H, W, 3) uint8, as the GPU image is stored
    shaded: np.ndarray  # (H, W, 3) float64, before clamping and encoding (NaN on background)
    object_index: np.ndarray  # (H, W) int, -1 for background
    points: np.ndarray  # (H, W, 3) world-space hit points (NaN on background)


def camera_rays(cam: Camera, width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """World-space ray origins and unit directions through pixel centres, row 0 at the top."""
    view = cam.view_matrix()
    x_axis, y_axis, z_axis = view[0, :3], view[1, :3], view[2, :3]
    aspect = width / height
    ndc_x = (2.0 * (np.arange(width) + 0.5) / width) - 1.0
    ndc_y = 1.0 - (2.0 * (np.arange(height) + 0.5) / height)
    gx, gy = np.meshgrid(ndc_x, ndc_y)
    gx, gy = gx.reshape(-1, 1), gy.reshape(-1, 1)
    if cam.parallel:
        s = cam.parallel_scale
        origins = cam.position + gx * s * aspect * x_axis + gy * s * y_axis
        dirs = np.broadcast_to(-z_axis, origins.shape).copy()
    else:
        t = np.tan(np.radians(cam.view_angle) / 2)
        dirs = -z_axis + gx * t * aspect * x_axis + gy * t * y_axis
        dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
        origins = np.broadcast_to(cam.position, dirs.shape).copy()
    return origins, dirs


def project_points(cam: Camera, width: int, height: int, points: np.ndarray) -> np.ndarray:
    """Pixel coordinates ``(column, row)`` of world points, row 0 at the top (inverse of :func:`camera_rays`)."""
    view = cam.view_matrix()
    q = np.asarray(points, dtype=np.float64) @ view[:3, :3].T + view[:3, 3]
    aspect = width / height
    if cam.parallel:
        ndc_x, ndc_y = q[:, 0] / (cam.parallel_scale * aspect), q[:, 1] / cam.parallel_scale
    else:
        t = np.tan(np.radians(cam.view_angle) / 2)
        ndc_x, ndc_y = q[:, 0] / (-q[:, 2] * t * aspect), q[:, 1] / (-q[:, 2] * t)
    return np.stack([(ndc_x + 1) * width / 2 - 0.5, (1 - ndc_y) * height / 2 - 0.5], axis=1)


def intersect(obj: SceneObject, origins: np.ndarray, dirs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Ray parameter ``t`` (inf where missed) and world normals of one object's exact surface."""
    inv = np.linalg.inv(obj.matrix)
    o = origins @ inv[:3, :3].T + inv[:3, 3]
    d = dirs @ inv[:3, :3].T  # not renormalised: t stays the world-space ray parameter
    src = obj.config.source
    if isinstance(src, schema.Sphere):
        t, n_obj = _sphere(o, d, src.radius)
    elif isinstance(src, schema.Cube):
        t, n_obj = _box(o, d, src.size / 2)
    elif isinstance(src, schema.Plane):
        t, n_obj = _plane(o, d, src.size / 2)
    else:
        raise NotImplementedError(f"the reference renderer has no exact {type(src).__name__.lower()} (sphere, cube, plane)")
    n = n_obj @ inv[:3, :3]  # inverse transpose: n_world = M^-T n_obj
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    return t, n


def _sphere(o, d, radius):
    a = np.einsum("ij,ij->i", d, d)
    b = np.einsum("ij,ij->i", o, d)
    c = np.einsum("ij,ij->i", o, o) - radius * radius
    disc = b * b - a * c
    hit = disc >= 0
    sq = np.sqrt(np.where(hit, disc, 0.0))
    t0, t1 = (-b - sq) / a, (-b + sq) / a
    t = np.where(t0 > _T_MIN, t0, np.where(t1 > _T_MIN, t1, np.inf))
    t = np.where(hit, t, np.inf)
    p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
    return t, p / radius


def _box(o, d, half):
    with np.errstate(divide="ignore", invalid="ignore"):
        inv_d = 1.0 / d
        t_lo, t_hi = (-half - o) * inv_d, (half - o) * inv_d
    t_near = np.nanmax(np.minimum(t_lo, t_hi), axis=1)
    t_far = np.nanmin(np.maximum(t_lo, t_hi), axis=1)
    hit = (t_near <= t_far) & (t_far > _T_MIN)
    t = np.where(hit, np.where(t_near > _T_MIN, t_near, t_far), np.inf)
    p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
    axis = np.argmax(np.abs(p) / half, axis=1)
    n = np.zeros_like(p)
    n[np.arange(len(p)), axis] = np.sign(p[np.arange(len(p)), axis])
    return t, n


def _plane(o, d, half):
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -o[:, 2] / d[:, 2]
    p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
    inside = (np.abs(p[:, 0]) <= half) & (np.abs(p[:, 1]) <= half) & (t > _T_MIN)
    n = np.zeros_like(p)
    n[:, 2] = 1.0
    return np.where(inside, t, np.inf), n


def shade(scene: Scene, obj: SceneObject, p: np.ndarray, n: np.ndarray, v: np.ndarray, cam: Camera) -> np.ndarray:
    """Float64 shaded values of ``obj`` at world points ``p`` with normals ``n``, viewer direction ``v``."""
    model = get_model(obj.config.material.model)
    params, cs = obj.config.material, scene.color_space
    facing = np.einsum("ij,ij->i", n, v)[:, None]
    if obj.config.two_sided:
        n = np.where(facing < 0, -n, n)
    result = model.reference_base(params, cs, scene.ambient_rgb(), n, v)
    if model.uses_lights:
        camera_to_world = np.linalg.inv(cam.view_matrix())
        for light in obj.lights:
            l, E = light.sample(p, cs, camera_to_world)
            result = result + model.reference_light(params, cs, n, l, v, E)
    return result


def render_reference(scene: Scene, size: tuple[int, int] | None = None) -> ReferenceImage:
    """Ray-cast ``scene`` in float64 at ``size`` (default: the scene's)."""
    w, h = scene.size(size)
    cam = scene.camera((w, h))
    origins, dirs = camera_rays(cam, w, h)
    best_t = np.full(len(dirs), np.inf)
    best_obj = np.full(len(dirs), -1)
    normals = np.zeros_like(dirs)
    for k, obj in enumerate(scene.objects):
        t, n = intersect(obj, origins, dirs)
        closer = t < best_t
        best_t[closer], best_obj[closer], normals[closer] = t[closer], k, n[closer]
    shaded = np.full_like(dirs, np.nan)
    points = np.full_like(dirs, np.nan)
    for k, obj in enumerate(scene.objects):
        sel = best_obj == k
        if not sel.any():
            continue
        p = origins[sel] + best_t[sel, None] * dirs[sel]
        points[sel] = p
        v = -dirs[sel]
        shaded[sel] = shade(scene, obj, p, normals[sel], v, cam)
    pixels = np.empty((len(dirs), 3), dtype=np.uint8)
    pixels[:] = scene.config.render.background.pixel()
    hit = best_obj >= 0
    pixels[hit] = encode_output(shaded[hit], scene.color_space)
    return ReferenceImage(pixels.reshape(h, w, 3), shaded.reshape(h, w, 3), best_obj.reshape(h, w), points.reshape(h, w, 3))


def delta_e(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Per-pixel CIEDE2000 between two 8-bit sRGB images (colour-science)."""
    colour = colour_science()
    lab = [colour.XYZ_to_Lab(colour.sRGB_to_XYZ(np.asarray(x, dtype=np.float64) / 255.0)) for x in (a, b)]
    return colour.delta_E(lab[0], lab[1], method="CIE 2000")
