"""Float64 reference renderer: ray-cast analytic primitives, shade with the models' NumPy references.

Exact geometry and exact normals, the same camera rays as VTK's (pixel centres, vertical view
angle), the same conventions (docs/README.md, docs/models.md). It renders what a finely tessellated GPU image
converges to, so the two can be compared per pixel (CIEDE2000, :func:`pipeline.reference.metric.delta_e`).
Exact sources: every primitive (sphere, cube, plane, cylinder, cone, torus) under any object
transform; every other object is shaded from float G-buffers of its own mesh (gbuffer.py).
This module picks the method per object and puts the image together; the rays, intersections,
direction fields, shading point and shading are in their own modules.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pipeline.lighting.facing import shaded_normals
from pipeline.reference.gbuffer import render_gbuffer
from pipeline.reference.intersect import PRIMITIVES, intersect
from pipeline.reference.rays import camera_rays
from pipeline.reference.record import shading_point
from pipeline.reference.shade import shade
from pipeline.reference.tangents import exact_tangents
from pipeline.reference.texcoords import has_exact_uv, plane_frame, plane_uv, steps_at
from pipeline.scene.scene import Scene, SceneObject
from pipeline.detail.inputs import UV_ARRAY
from pipeline.detail.kind import StagePoints
from pipeline.values.colors import encode_output

@dataclass
class ReferenceImage:
    """A reference render: 8-bit pixels, the unclamped shaded values, and which pixels hit what."""

    pixels: np.ndarray  # (H, W, 3) uint8, as the GPU image is stored
    shaded: np.ndarray  # (H, W, 3) float64, before clamping and encoding (NaN on background)
    object_index: np.ndarray  # (H, W) int, -1 for background
    points: np.ndarray  # (H, W, 3) world-space hit points (NaN on background)
    methods: list[str]  # per object: "exact" (ray-cast primitive) or "gbuffer" (its mesh, see gbuffer.py)


def has_exact(obj: SceneObject) -> bool:
    """Whether ``obj`` is a primitive, not reshaped by its filters, whose surface and direction
    field the ray-caster knows exactly."""
    if not isinstance(obj.config.source, PRIMITIVES) or any(step.kind.changes_shape for step in obj.config.filters):
        return False
    if UV_ARRAY in obj.mesh.point_data and not has_exact_uv(obj):  # a surface stage reads texture coordinates
        return False
    if obj.inputs.vertex_data:  # known on the mesh only
        return False
    try:
        exact_tangents(obj, np.zeros((1, 3)), np.array([[0.0, 0.0, 1.0]]))
    except NotImplementedError:
        return False
    return True


def render_reference(scene: Scene, size: tuple[int, int] | None = None, viewer: str | None = None) -> ReferenceImage:
    """Render ``scene`` in float64 at ``size`` (default: the scene's), with the scene's viewer
    model unless ``viewer`` says otherwise (``local`` is the truth an infinite viewer approximates).

    Primitives are ray-cast exactly; other objects (mesh files, data sets, a direction field
    known only on the mesh) come from float G-buffers of their meshes
    (:mod:`pipeline.reference.gbuffer`); the nearer surface along each ray wins."""
    viewer = viewer or scene.config.camera.viewer
    w, h = scene.size(size)
    cam = scene.camera((w, h))
    origins, dirs = camera_rays(cam, w, h)
    methods = ["exact" if has_exact(obj) else "gbuffer" for obj in scene.objects]
    buffered = [obj for obj, m in zip(scene.objects, methods) if m == "gbuffer"]
    gb = render_gbuffer(scene, buffered, (w, h)) if buffered else None
    best_t = np.full(len(dirs), np.inf)
    best_obj = np.full(len(dirs), -1)
    normals = np.zeros_like(dirs)
    for k, obj in enumerate(scene.objects):
        if methods[k] == "exact":
            t, n = intersect(obj, origins, dirs)
        else:
            on = gb.object_index.reshape(-1) == obj.index
            points = gb.points.reshape(-1, 3)
            t = np.where(on, np.einsum("ij,ij->i", np.where(on[:, None], points, 0.0) - origins, dirs), np.inf)
            n = gb.normals.reshape(-1, 3)
        closer = t < best_t
        best_t[closer], best_obj[closer], normals[closer] = t[closer], k, n[closer]
    shaded = np.full_like(dirs, np.nan)
    points = np.full_like(dirs, np.nan)
    for k, obj in enumerate(scene.objects):
        sel = best_obj == k
        if not sel.any():
            continue
        tangents, values, uv, steps, frame = None, None, None, None, None
        if methods[k] == "exact":
            p = origins[sel] + best_t[sel, None] * dirs[sel]
        else:
            p = gb.points.reshape(-1, 3)[sel]
            tangents = None if gb.tangents is None else gb.tangents.reshape(-1, 3)[sel]
            values = None if gb.scalars is None else gb.scalars.reshape(-1)[sel]
        if obj.inputs.needs_uv:  # exact on a plane, else from the mesh's G-buffer
            on = gb.object_index.reshape(-1) == obj.index if methods[k] == "gbuffer" else None
            uv_all = plane_uv(obj, origins, dirs) if on is None else np.where(on[:, None], gb.uv.reshape(-1, 2), np.nan)
            uv, steps = uv_all[sel], steps_at(uv_all.reshape(h, w, 2), sel)
            if on is None:
                frame = plane_frame(obj, int(sel.sum()))
            elif gb.frame is not None:
                frame = tuple(a.reshape(-1, 3)[sel] for a in gb.frame)
        points[sel] = p
        v = -dirs[sel] if viewer == "local" else np.broadcast_to(cam.view_matrix()[2, :3], p.shape).copy()
        n = shaded_normals(normals[sel], np.einsum("ij,ij->i", normals[sel], v) < 0, obj.config.two_sided)
        if methods[k] == "exact" or "Tangent" not in obj.mesh.point_data:  # a constant vector field, or none
            tangents = exact_tangents(obj, p, n)
        at = StagePoints(uv, steps, frame)
        shaded[sel] = shade(scene, obj, shading_point(obj, scene.color_space, p, n, v, tangents, values, at,
                                                      spectral=scene.bands is not None), cam)
    pixels = np.empty((len(dirs), 3), dtype=np.uint8)
    pixels[:] = scene.config.render.background.pixel()
    hit = best_obj >= 0
    pixels[hit] = encode_output(shaded[hit], scene.color_space)
    return ReferenceImage(pixels.reshape(h, w, 3), shaded.reshape(h, w, 3), best_obj.reshape(h, w),
                          points.reshape(h, w, 3), methods)
