"""The float64 twin's per-pixel steps of texture coordinates, for the mipmap filter.

Texture coordinates come per point; the mipmap filter also needs how far they move from one
pixel to the next, which :func:`pixel_steps` takes from an image of them as the GPU's
``dFdx`` / ``dFdy`` do (differences within 2 × 2 pixel quads).
"""
from __future__ import annotations

import numpy as np


def pixel_steps(uv: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(∂uv/∂x, ∂uv/∂y)`` per pixel of an ``(H, W, 2)`` image (row 0 at the top; NaN where no
    surface is): the difference across the pixel's 2 × 2 quad, as GL's ``dFdx``/``dFdy`` (x to the
    right, y up), or across its other neighbour where the quad's is not on the surface; zero
    where neither is."""
    h, w = uv.shape[:2]
    return _steps(uv, axis=1, n=w, pair_start=np.arange(w) & ~1), -_steps(uv, axis=0, n=h, pair_start=_up_pairs(h))


def _up_pairs(h: int) -> np.ndarray:
    """For each row (from the top), the upper row of its quad: GL pairs rows from the bottom."""
    gl_row = h - 1 - np.arange(h)
    return h - 1 - ((gl_row & ~1) + 1)


def _steps(uv: np.ndarray, axis: int, n: int, pair_start: np.ndarray) -> np.ndarray:
    def difference(first: np.ndarray) -> np.ndarray:  # uv[first + 1] − uv[first], NaN off the image
        inside = ((first >= 0) & (first + 1 < n)).reshape((-1, 1) if axis == 0 else (1, -1))[..., None]
        ahead = np.take(uv, np.clip(first + 1, 0, n - 1), axis=axis)
        return np.where(inside, ahead - np.take(uv, np.clip(first, 0, n - 1), axis=axis), np.nan)

    index = np.arange(n)
    quad, forward, backward = difference(pair_start), difference(index), difference(index - 1)
    out = np.where(np.isfinite(quad), quad, np.where(np.isfinite(forward), forward, backward))
    return np.nan_to_num(out, nan=0.0)
