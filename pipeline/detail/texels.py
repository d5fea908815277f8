"""Texel images (docs/README.md, "Textures"): 8-bit sRGB texels, their decoding, the checker
and noise images, the mip pyramid.

A :class:`Texels` image holds 8-bit sRGB-encoded texels with row 0 at ``v = 0`` (the bottom of
the picture) and column 0 at ``u = 0``. Texel ``(i, j)`` covers ``u ∈ [i/W, (i+1)/W)``,
``v ∈ [j/H, (j+1)/H)``; its centre is at ``((i + ½)/W, (j + ½)/H)``, as in OpenGL. Level
``k + 1`` of the mip pyramid is the mean of 2 × 2 blocks of level ``k`` (the last odd row or
column joins the block before it), down to one texel.

Memory: the image stays 8-bit. Level 0 is decoded per lookup (:class:`Decoded`: a 256-entry
table, float64, only the texels asked for); levels from 1 on are computed in float64, a strip
of :data:`STRIP_ROWS` level-0 rows at a time, and held as float32, as the GPU reads them (a
third of level 0's texels, 4 bytes a channel).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from pipeline.values.colors import Color, srgb_to_linear

#: Texels a side of one checker square.
CHECKER_TEXELS = 64
#: Level-0 rows decoded at a time (float64) while level 1 of the mip pyramid is made.
STRIP_ROWS = 256


class Decoded:
    """Level 0 of an 8-bit image as float64 values through a 256-entry table, decoded per lookup:
    ``decoded[j, i]`` indexes the 8-bit texels, then the table (no float64 copy of the image)."""

    def __init__(self, data: np.ndarray, table: np.ndarray):
        self.data, self.table = data, table

    @property
    def shape(self) -> tuple[int, ...]:
        return self.data.shape

    def __getitem__(self, index) -> np.ndarray:
        return self.table[self.data[index]]

    def float32(self, out: np.ndarray | None = None) -> np.ndarray:
        """The whole level as float32, as the GPU reads it (the float64 values rounded once), into
        ``out`` when given (a strip of :data:`STRIP_ROWS` rows at a time: no whole-level temporary)."""
        out = np.empty(self.data.shape, np.float32) if out is None else out
        table = self.table.astype(np.float32)
        for start in range(0, self.data.shape[0], STRIP_ROWS):
            out[start:start + STRIP_ROWS] = table[self.data[start:start + STRIP_ROWS]]
        return out


def _decode_table(color_space: str) -> np.ndarray:
    """The 256 float64 values of the 8-bit codes in the shading colour space: decoded
    (``linear``), as stored (``display``), or as data (``data``: normal and height maps)."""
    encoded = np.arange(256, dtype=np.float64) / 255.0
    return srgb_to_linear(encoded) if color_space == "linear" else encoded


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

    def linear_data(self) -> Decoded:
        """Texel values as data, float64 ``texel / 255`` per lookup (normal and height maps: not sRGB)."""
        return Decoded(self.data, _decode_table("data"))

    def values(self, color_space: str) -> Decoded:
        """Texel values in the shading colour space, float64 per lookup: decoded (``linear``) or as stored (``display``)."""
        return Decoded(self.data, _decode_table(color_space))

    @cached_property
    def _levels(self) -> dict:
        return {}

    def levels(self, color_space: str) -> list:
        """The mip pyramid of :meth:`values`, level 0 first (:class:`Decoded`), then float32 arrays."""
        if color_space not in self._levels:
            self._levels[color_space] = [self.values(color_space), *mip_levels(self.values(color_space))]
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


def mip_levels(level0: Decoded) -> list[np.ndarray]:
    """Levels ``1 … L−1`` (float32) of an ``(H, W, 3)`` image, each the mean of 2 × 2 blocks of
    the one before, computed in float64; none for a single texel."""
    h = level0.shape[0]
    if max(level0.shape[:2]) == 1:
        return []
    starts = list(range(0, h, STRIP_ROWS))  # STRIP_ROWS is even: strips halve on their own
    if len(starts) > 1 and h - starts[-1] == 1:  # a lone odd last row joins the strip before it
        starts.pop()
    ends = starts[1:] + [h]
    level = np.concatenate([_halve(level0[a:b]) for a, b in zip(starts, ends)])
    levels = [level.astype(np.float32)]
    while max(level.shape[:2]) > 1:
        level = _halve(level)
        levels.append(level.astype(np.float32))
    return levels


def _halve(image: np.ndarray) -> np.ndarray:
    """The mean of 2 × 2 blocks, float64: rows first, then columns."""
    for axis in (0, 1):
        n = image.shape[axis]
        if n == 1:
            continue
        half = n // 2
        lead = (slice(None),) * axis
        summed = image[lead + (slice(0, 2 * half, 2),)] + image[lead + (slice(1, 2 * half, 2),)]
        counts = np.full(half, 2.0)
        if n % 2:  # an odd last row/column joins the block before it
            summed[lead + (slice(half - 1, half),)] += image[lead + (slice(n - 1, n),)]
            counts[-1] = 3.0
        shape = [1] * image.ndim
        shape[axis] = half
        image = summed / counts.reshape(shape)
    return image
