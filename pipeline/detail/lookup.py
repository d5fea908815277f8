"""The float64 twin of the surface stage: the texel at each point, the normal a normal or bump
map makes there, and the record they fill.

Texture coordinates come per point; the mipmap filter also needs how far they move from one
pixel to the next, which :func:`pixel_steps` takes from an image of them as the GPU's
``dFdx`` / ``dFdy`` do (differences within 2 × 2 pixel quads).
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from pipeline.lighting.shading_point import ShadingPoint, dot, unit
from pipeline.detail.inputs import BumpInput, NormalMapInput, SurfaceInputs, TextureInput
from pipeline.values.texture import bilinear, bilinear_gradient, mip_level, mipmapped, nearest


def texel_colors(texture: TextureInput, color_space: str, uv: np.ndarray,
                 steps: tuple[np.ndarray, np.ndarray] | None = None) -> np.ndarray:
    """The texels ``(N, 3)`` at ``uv`` ``(N, 2)`` in the shading colour space; ``steps`` are the
    uv changes one pixel to the right and one up (mipmap only; none: level 0)."""
    if texture.filter == "nearest":
        return nearest(texture.texels.values(color_space), uv, texture.wrap)
    if texture.filter == "linear":
        return bilinear(texture.texels.values(color_space), uv, texture.wrap)
    levels = texture.texels.levels(color_space)
    lam = np.zeros(len(uv)) if steps is None else mip_level(steps[0], steps[1], texture.texels.size)
    return mipmapped(levels, uv, texture.wrap, lam)


def apply_inputs(inputs: SurfaceInputs, s: ShadingPoint, color_space: str, uv: np.ndarray | None,
                 steps: tuple[np.ndarray, np.ndarray] | None = None,
                 frame: tuple[np.ndarray, np.ndarray] | None = None) -> ShadingPoint:
    """The record ``s`` after the stage: ``C_d`` times the texel at ``uv``, then ``n`` perturbed
    by a normal or bump map in the ``frame`` ``(∂p/∂u, ∂p/∂v)`` at the points."""
    if inputs.texture is not None:
        s = replace(s, Cd=s.Cd * texel_colors(inputs.texture, color_space, uv, steps))
    if inputs.normal_map is not None:
        s = replace(s, n=normal_mapped(inputs.normal_map, s.n, uv, *frame))
    if inputs.bump is not None:
        s = replace(s, n=bumped(inputs.bump, s.n, uv, *frame))
    return s


def normal_mapped(normal_map: NormalMapInput, n: np.ndarray, uv: np.ndarray, dpdu: np.ndarray, dpdv: np.ndarray) -> np.ndarray:
    """``n`` replaced by the map's tangent-space normal in the frame ``t = ∂p/∂u`` orthogonalised
    against ``n``, ``b = w·(n × t)`` (``w``: the handedness); unchanged where ``t`` is degenerate."""
    t = dpdu - n * dot(n, dpdu)
    ok = np.linalg.norm(t, axis=1) > 0
    t = unit(t)
    w = np.where(dot(np.cross(dpdu, dpdv), n) < 0, -1.0, 1.0)
    m = 2.0 * bilinear(normal_map.texels.linear_data(), uv, "repeat") - 1.0
    m[:, :2] *= normal_map.strength
    mapped = unit(m[:, :1] * t + m[:, 1:2] * w * np.cross(n, t) + m[:, 2:] * n)
    return np.where(ok[:, None], mapped, n)


def bumped(bump: BumpInput, n: np.ndarray, uv: np.ndarray, dpdu: np.ndarray, dpdv: np.ndarray) -> np.ndarray:
    """Blinn's (1978) perturbed normal: ``n' ∝ |D|·n + sign(D)·(h_u (n × p_v) + h_v (p_u × n))`` with
    ``D = n·(p_u × p_v)``, the heights' derivatives ``h_u``, ``h_v``; unchanged where ``D = 0``."""
    dh = bump.scale * bilinear_gradient(bump.texels.linear_data(), uv, "repeat")
    d = dot(n, np.cross(dpdu, dpdv))
    tilted = unit(np.abs(d) * n + np.sign(d) * (dh[:, :1] * np.cross(n, dpdv) + dh[:, 1:] * np.cross(dpdu, n)))
    return np.where(d != 0, tilted, n)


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
