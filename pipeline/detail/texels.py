"""Texel images (docs/README.md, "Textures"): 8-bit sRGB texels, their decoding, the checker
and noise images, the mip pyramid.

A :class:`Texels` image holds 8-bit sRGB-encoded texels with row 0 at ``v = 0`` (the bottom of
the picture) and column 0 at ``u = 0``. Texel ``(i, j)`` covers ``u ∈ [i/W, (i+1)/W)``,
``v ∈ [j/H, (j+1)/H)``; its centre is at ``((i + ½)/W, (j + ½)/H)``, as in OpenGL. Level
``k + 1`` of the mip pyramid is the mean of 2 × 2 blocks of level ``k`` (the last odd row or
column joins the block before it), down to one texel.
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
