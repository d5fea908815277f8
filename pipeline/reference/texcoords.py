"""Texture coordinates for the float64 reference: exact on a plane primitive whose own
coordinates are used (u along its x, v along its y over [0, 1], under its transform), taken
from the mesh's G-buffer elsewhere; and the texel lookup's per-pixel steps from them."""
from __future__ import annotations

import numpy as np

from pipeline.config import sources as schema
from pipeline.scene.scene import SceneObject
from pipeline.detail.steps import pixel_steps


def has_exact_uv(obj: SceneObject) -> bool:
    """Whether ``obj``'s texture coordinates are known exactly: a plane primitive that no filter
    step gave other coordinates."""
    return isinstance(obj.config.source, schema.Plane) and not any(step.name == "texture_map" for step in obj.config.filters)


def plane_uv(obj: SceneObject, origins: np.ndarray, dirs: np.ndarray) -> np.ndarray:
    """``(N, 2)`` uv where each ray meets the plane's infinite extension (NaN where parallel):
    also off the plane, so that the lookup's steps at its edge come from both sides, as on the GPU."""
    inv = np.linalg.inv(obj.matrix)
    o = origins @ inv[:3, :3].T + inv[:3, 3]
    d = dirs @ inv[:3, :3].T
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -o[:, 2] / d[:, 2]
        local = o + t[:, None] * d
    size = obj.config.source.size
    return np.where(np.isfinite(t)[:, None], local[:, :2] / size + 0.5, np.nan)


def plane_frame(obj: SceneObject, count: int) -> tuple[np.ndarray, np.ndarray]:
    """The plane's ``(∂p/∂u, ∂p/∂v)`` in the world, ``(count, 3)`` each: its x and y edges under
    the object transform (tangents move by the matrix itself)."""
    size = obj.config.source.size
    linear = obj.matrix[:3, :3]
    return tuple(np.broadcast_to(linear @ (size * np.eye(3)[k]), (count, 3)).copy() for k in (0, 1))


def steps_at(uv_image: np.ndarray, selected: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The lookup's ``(∂uv/∂x, ∂uv/∂y)`` at the ``selected`` pixels (a flat mask) of an ``(H, W, 2)`` uv image."""
    dx, dy = pixel_steps(uv_image)
    return dx.reshape(-1, 2)[selected], dy.reshape(-1, 2)[selected]
