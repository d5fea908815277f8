"""Float64 texture lookups (docs/README.md, "Textures"), the same arithmetic as
:mod:`pipeline.detail.texture_glsl`:

- ``wrap: repeat`` takes ``u − ⌊u⌋``; ``clamp`` clamps texel indices to the image.
- ``nearest``: the texel that covers ``(u, v)``.
- ``linear``: bilinear between the four texel centres around ``(u, v)``.
- ``mipmap``: level ``λ = log2 ρ``, ``ρ`` the larger length of the pixel's ``(∂/∂x, ∂/∂y)``
  steps of ``(u·W, v·H)``; bilinear in levels ``⌊λ⌋`` and ``⌊λ⌋ + 1``, blended linearly
  (OpenGL's ``LINEAR_MIPMAP_LINEAR``); ``λ ≤ 0`` is bilinear in level 0.

Texel layout: :mod:`pipeline.detail.texels`. An ``image`` is an ``(H, W, 3)`` array or a
:class:`~pipeline.detail.texels.Decoded` level: only the texels a lookup reads are indexed, so an
8-bit image becomes float64 texel by texel.
"""
from __future__ import annotations

import numpy as np


def _index(i: np.ndarray, n: int, wrap: str) -> np.ndarray:
    """Texel indices ``i`` (at most one past either end) onto ``0 … n−1``."""
    if wrap == "clamp":
        return np.clip(i, 0, n - 1)
    return np.where(i < 0, n - 1, np.where(i >= n, 0, i))


def _wrapped(uv: np.ndarray, wrap: str) -> np.ndarray:
    return uv - np.floor(uv) if wrap == "repeat" else uv


def _cell(st: np.ndarray, w: int, h: int) -> tuple[np.ndarray, np.ndarray]:
    """``⌊st⌋`` kept within one past either end (a clamped uv can be anything), as ints."""
    cell = np.clip(np.floor(st), -1, (w, h)).astype(np.int64)
    return cell[:, 0], cell[:, 1]


def nearest(image: np.ndarray, uv: np.ndarray, wrap: str) -> np.ndarray:
    """The texel of ``image`` ``(H, W, 3)`` covering each ``(u, v)`` of ``uv`` ``(N, 2)``."""
    h, w = image.shape[:2]
    i, j = _cell(_wrapped(uv, wrap) * (w, h), w, h)
    return image[_index(j, h, wrap), _index(i, w, wrap)]


def bilinear(image: np.ndarray, uv: np.ndarray, wrap: str) -> np.ndarray:
    """Bilinear interpolation between the texel centres around each ``(u, v)``."""
    h, w = image.shape[:2]
    st = _wrapped(uv, wrap) * (w, h) - 0.5
    f = st - np.floor(st)
    i0, j0 = _cell(st, w, h)
    i = [_index(i0, w, wrap), _index(i0 + 1, w, wrap)]
    j = [_index(j0, h, wrap), _index(j0 + 1, h, wrap)]
    fu, fv = f[:, :1], f[:, 1:]
    bottom = image[j[0], i[0]] * (1 - fu) + image[j[0], i[1]] * fu
    top = image[j[1], i[0]] * (1 - fu) + image[j[1], i[1]] * fu
    return bottom * (1 - fv) + top * fv


def mip_level(duv_dx: np.ndarray, duv_dy: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """``λ = log2 ρ`` from the uv steps of one pixel along x and y ``(N, 2)`` (``−inf`` where both are zero)."""
    scale = np.asarray(size, dtype=np.float64)
    rho = np.maximum(np.linalg.norm(duv_dx * scale, axis=1), np.linalg.norm(duv_dy * scale, axis=1))
    with np.errstate(divide="ignore"):
        return np.log2(rho)


def mipmapped(levels: list[np.ndarray], uv: np.ndarray, wrap: str, lam: np.ndarray) -> np.ndarray:
    """Trilinear lookup at mip level ``lam`` ``(N,)`` (see the module's docstring)."""
    top = len(levels) - 1
    lam = np.clip(np.nan_to_num(lam, nan=0.0, neginf=0.0), 0.0, top)
    k = np.minimum(np.floor(lam).astype(np.int64), max(top - 1, 0))
    f = (lam - k)[:, None]
    out = np.zeros((len(uv), 3))
    for level in np.unique(k):
        on = k == level
        low = bilinear(levels[level], uv[on], wrap)
        high = bilinear(levels[min(level + 1, top)], uv[on], wrap)
        out[on] = low * (1 - f[on]) + high * f[on]
    return out


def bilinear_gradient(image: np.ndarray, uv: np.ndarray, wrap: str) -> np.ndarray:
    """``(∂h/∂u, ∂h/∂v)`` ``(N, 2)`` of the bilinear interpolation of channel 0 of ``image``
    (per unit of u and v), the derivative of :func:`bilinear`'s surface."""
    h, w = image.shape[:2]
    st = _wrapped(uv, wrap) * (w, h) - 0.5
    fu, fv = (st - np.floor(st)).T
    i0, j0 = _cell(st, w, h)
    i = [_index(i0, w, wrap), _index(i0 + 1, w, wrap)]
    j = [_index(j0, h, wrap), _index(j0 + 1, h, wrap)]
    h00, h10, h01, h11 = (image[j[b], i[a], 0] for b, a in ((0, 0), (0, 1), (1, 0), (1, 1)))
    du = w * ((h10 - h00) * (1 - fv) + (h11 - h01) * fv)
    dv = h * ((h01 - h00) * (1 - fu) + (h11 - h10) * fu)
    return np.stack([du, dv], axis=1)
