"""Texel images and their float64 lookups (docs/README.md#textures): the checker, sRGB decoding, the mip
pyramid, wrap and the nearest / bilinear / mipmap filters.

A :class:`Texels` image holds 8-bit sRGB-encoded texels with row 0 at ``v = 0`` (the bottom of
the picture) and column 0 at ``u = 0``. Texel ``(i, j)`` covers ``u ∈ [i/W, (i+1)/W)``,
``v ∈ [j/H, (j+1)/H)``; its centre is at ``((i + ½)/W, (j + ½)/H)``, as in OpenGL.

Lookups (the same arithmetic as :mod:`pipeline.detail.texture_glsl`, in float64):

- ``wrap: repeat`` takes ``u − ⌊u⌋``; ``clamp`` clamps texel indices to the image.
- ``nearest``: the texel that covers ``(u, v)``.
- ``linear``: bilinear between the four texel centres around ``(u, v)``.
- ``mipmap``: level ``λ = log2 ρ``, ``ρ`` the larger length of the pixel's ``(∂/∂x, ∂/∂y)``
  steps of ``(u·W, v·H)``; bilinear in levels ``⌊λ⌋`` and ``⌊λ⌋ + 1``, blended linearly
  (OpenGL's ``LINEAR_MIPMAP_LINEAR``); ``λ ≤ 0`` is bilinear in level 0. Level ``k + 1`` is the
  mean of 2 × 2 blocks of level ``k`` (the last odd row or column joins the block before it),
  down to one texel.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from pipeline.values.colors import Color, srgb_to_linear

#: Texels a side of one checker square.
CHECKER_TEXELS = 64


@dataclass(frozen=True, eq=False)
class Texels:
    """An ``(H, W, 3)`` uint8 image of sRGB-encoded texels, row 0 at ``v = 0``."""

    data: np.ndarray

    @classmethod
    def from_picture(cls, pixels: np.ndarray) -> Texels:
        """From an image as files store it, row 0 at the top (``v = 1``)."""
        return cls(np.ascontiguousarray(pixels[::-1]))

    @property
    def size(self) -> tuple[int, int]:
        """``(W, H)``."""
        return self.data.shape[1], self.data.shape[0]

    def linear_data(self) -> np.ndarray:
        """Texel values as data, float64 ``texel / 255`` (normal and height maps: not sRGB)."""
        return self.data.astype(np.float64) / 255.0

    def values(self, color_space: str) -> np.ndarray:
        """Texel values in the shading colour space, float64: decoded (``linear``) or as stored (``display``)."""
        encoded = self.data.astype(np.float64) / 255.0
        return srgb_to_linear(encoded) if color_space == "linear" else encoded

    @cached_property
    def _levels(self) -> dict:
        return {}

    def levels(self, color_space: str) -> list[np.ndarray]:
        """The mip pyramid of :meth:`values`, level 0 first."""
        if color_space not in self._levels:
            self._levels[color_space] = mip_pyramid(self.values(color_space))
        return self._levels[color_space]


def checker(squares: tuple[int, int], colors: tuple[Color, Color]) -> Texels:
    """The checker image: ``CHECKER_TEXELS`` texels a square; square ``(i, j)`` (``i`` along u)
    has colour ``colors[(i + j) % 2]``, as its 8-bit encoding."""
    nu, nv = squares
    i = np.arange(nu * CHECKER_TEXELS) // CHECKER_TEXELS
    j = np.arange(nv * CHECKER_TEXELS) // CHECKER_TEXELS
    parity = (i[None, :] + j[:, None]) % 2
    palette = np.stack([colors[0].pixel(), colors[1].pixel()])
    return Texels(palette[parity])


#: Texels a side of the height image made by :func:`height_noise`.
NOISE_TEXELS = 256


def height_noise(frequency: int, amplitude: float, seed: int) -> Texels:
    """A periodic height image (``NOISE_TEXELS`` a side, 8-bit grey): ``default_rng(seed)``'s
    uniform heights on a ``frequency × frequency`` grid, times ``amplitude``, blended between
    grid points with smoothstep weights (value noise)."""
    grid = np.random.default_rng(seed).uniform(0.0, 1.0, (frequency, frequency)) * amplitude
    x = (np.arange(NOISE_TEXELS) + 0.5) / NOISE_TEXELS * frequency
    i0 = np.floor(x).astype(int) % frequency
    i1 = (i0 + 1) % frequency
    f = x - np.floor(x)
    f = f * f * (3 - 2 * f)
    rows = grid[i0][:, i0] * (1 - f)[None, :] + grid[i0][:, i1] * f[None, :]
    rows_next = grid[i1][:, i0] * (1 - f)[None, :] + grid[i1][:, i1] * f[None, :]
    height = rows * (1 - f)[:, None] + rows_next * f[:, None]
    return Texels(np.repeat(np.rint(height * 255).astype(np.uint8)[..., None], 3, axis=2))


def bilinear_gradient(image: np.ndarray, uv: np.ndarray, wrap: str) -> np.ndarray:
    """``(∂h/∂u, ∂h/∂v)`` ``(N, 2)`` of the bilinear interpolation of channel 0 of ``image``
    (per unit of u and v), the derivative of :func:`bilinear`'s surface."""
    h, w = image.shape[:2]
    st = _wrapped(uv, wrap) * (w, h) - 0.5
    fu, fv = (st - np.floor(st)).T
    i0, j0 = _cell(st, w, h)
    i = [_index(i0, w, wrap), _index(i0 + 1, w, wrap)]
    j = [_index(j0, h, wrap), _index(j0 + 1, h, wrap)]
    c = image[..., 0]
    h00, h10, h01, h11 = c[j[0], i[0]], c[j[0], i[1]], c[j[1], i[0]], c[j[1], i[1]]
    du = w * ((h10 - h00) * (1 - fv) + (h11 - h01) * fv)
    dv = h * ((h01 - h00) * (1 - fu) + (h11 - h10) * fu)
    return np.stack([du, dv], axis=1)


def mip_pyramid(level0: np.ndarray) -> list[np.ndarray]:
    """Levels ``0 … L−1`` of an ``(H, W, 3)`` image, each the mean of 2 × 2 blocks of the one before."""
    levels = [level0]
    while max(levels[-1].shape[:2]) > 1:
        levels.append(_halve(levels[-1]))
    return levels


def _halve(image: np.ndarray) -> np.ndarray:
    for axis in (0, 1):
        n = image.shape[axis]
        if n == 1:
            continue
        half = n // 2
        bins = np.minimum(np.arange(n) // 2, half - 1)  # an odd last row/column joins the block before it
        counts = np.bincount(bins, minlength=half).astype(np.float64)
        summed = np.zeros(image.shape[:axis] + (half,) + image.shape[axis + 1:])
        np.add.at(summed, (slice(None),) * axis + (bins,), image)
        shape = [1] * image.ndim
        shape[axis] = half
        image = summed / counts.reshape(shape)
    return image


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
