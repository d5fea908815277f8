"""Camera rays as VTK casts them: world-space origins and unit directions through pixel centres
(vertical view angle, row 0 at the top), and the projection of world points back to
those pixel coordinates.
"""
from __future__ import annotations

import numpy as np

from pipeline.scene.camera import Camera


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
