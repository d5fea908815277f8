"""MERL measured BRDF files (Matusik et al. 2003): read, write, index and look up, as BRDFRead.cpp.

A file holds three int32 dimensions ``90 90 180`` (θ_h, θ_d, φ_d bins), then
``3 × 1,458,000`` float64 values in R, G, B blocks, scaled by 1/1500, 1.15/1500 and 1.66/1500.
Entry ``φ_d + 180·θ_d + 16200·θ_h`` with bins ``⌊90·sqrt(θ_h/(π/2))⌋``, ``⌊90·θ_d/(π/2)⌋``,
``⌊180·φ_d/π⌋`` clamped to [0, 179], with φ_d from ``atan2`` in (−π, π] plus π where negative
(so φ_d = π, in the plane of incidence, is bin 179, not 0); negative entries (unmeasured) are 0. The difference angles are those
of ``l`` in the frame of the half vector ``h``: rotated by −φ_h about ``n``, then by −θ_h about
the fixed binormal (not the rotated one: only a θ_d-dependent table shows the difference), i.e. ``y = n × h / ‖n × h‖``, ``x = y × h``.
"""
from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path

import numpy as np

THETA_H, THETA_D, PHI_D = 90, 90, 180
ENTRIES = THETA_H * THETA_D * PHI_D
SCALE = np.array([1.0 / 1500.0, 1.15 / 1500.0, 1.66 / 1500.0])
FILE_SIZE = 3 * 4 + 3 * ENTRIES * 8


class MerlError(ValueError):
    """A file that is not a MERL BRDF; the message says why."""


def read(path: str | os.PathLike) -> np.ndarray:
    """The BRDF of a MERL file as ``(90, 90, 180, 3)`` float64 linear RGB (θ_h, θ_d, φ_d bins), negatives 0."""
    path = Path(path)
    stat = _stat(path)
    return _read_cached(str(path), stat.st_size, stat.st_mtime_ns)


def _stat(path: Path) -> os.stat_result:
    try:
        stat = path.stat()
    except FileNotFoundError:
        raise MerlError(f"measured BRDF file not found: {path}") from None
    except OSError as exc:  # a symlink loop among them
        raise MerlError(f"cannot read measured BRDF file {path}: {exc.strerror or exc}") from None
    if not path.is_file():
        raise MerlError(f"{path} is not a regular file")
    if stat.st_size != FILE_SIZE:
        raise MerlError(
            f"{path} is not a MERL BRDF file: {stat.st_size} bytes, expected {FILE_SIZE} "
            f"(dimensions {THETA_H} {THETA_D} {PHI_D} and three blocks of float64)"
        )
    return stat


@lru_cache(maxsize=4)
def _read_cached(path: str, size: int, mtime_ns: int) -> np.ndarray:
    with open(path, "rb") as f:
        dims = np.frombuffer(f.read(12), dtype="<i4")
        if tuple(dims) != (THETA_H, THETA_D, PHI_D):
            raise MerlError(f"{path} is not a MERL BRDF file: dimensions {' '.join(map(str, dims))}, expected 90 90 180")
        values = np.frombuffer(f.read(), dtype="<f8")
    if len(values) != 3 * ENTRIES:
        raise MerlError(f"{path} is truncated")
    if not np.isfinite(values).all():
        raise MerlError(f"{path} holds non-finite values")
    rgb = values.reshape(3, ENTRIES).T * SCALE
    table = np.maximum(rgb, 0.0).reshape(THETA_H, THETA_D, PHI_D, 3)
    table.setflags(write=False)
    return table


#: The last few tables' texture rows, by the table's identity (the table is kept, so its id is not reused).
_ROWS: dict[int, tuple[np.ndarray, np.ndarray]] = {}


def texture_rows(table: np.ndarray) -> np.ndarray:
    """A table as the shader reads it: ``(8100, 180, 3)`` float32, row ``90·θ_h + θ_d`` (kept for
    the last four tables: a table is converted once, however often its shader is composed)."""
    if id(table) not in _ROWS:
        rows = np.ascontiguousarray(table.reshape(THETA_H * THETA_D, PHI_D, 3), dtype=np.float32)
        rows.setflags(write=False)
        _ROWS[id(table)] = (table, rows)
        while len(_ROWS) > 4:
            del _ROWS[next(iter(_ROWS))]
    return _ROWS[id(table)][1]


def write(path: str | os.PathLike, table: np.ndarray) -> None:
    """Write a ``(90, 90, 180, 3)`` linear RGB BRDF as a MERL file (the inverse of :func:`read`)."""
    table = np.asarray(table, dtype=np.float64).reshape(ENTRIES, 3)
    with open(path, "wb") as f:
        f.write(np.array([THETA_H, THETA_D, PHI_D], dtype="<i4").tobytes())
        f.write((table / SCALE).T.astype("<f8").tobytes())


def half_diff_angles(n: np.ndarray, l: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``θ_h, θ_d, φ_d`` (φ_d in [0, π], as BRDFRead.cpp folds it) of unit ``(N, 3)`` directions;
    where ``h = n`` any binormal ⊥ n serves."""
    h = l + v
    h = h / np.linalg.norm(h, axis=1, keepdims=True)
    theta_h = np.arccos(np.clip(np.einsum("ij,ij->i", n, h), -1.0, 1.0))
    theta_d = np.arccos(np.clip(np.einsum("ij,ij->i", l, h), -1.0, 1.0))
    y = np.cross(n, h)
    length = np.linalg.norm(y, axis=1, keepdims=True)
    fallback = np.cross(n, np.where(np.abs(n[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]]))
    y = np.where(length > 1e-12, y / np.maximum(length, 1e-300), fallback / np.linalg.norm(fallback, axis=1, keepdims=True))
    x = np.cross(y, h)
    phi_d = np.arctan2(np.einsum("ij,ij->i", l, y), np.einsum("ij,ij->i", l, x))
    # atan2 in (−π, π] (a −0 component gives −π: that is π), plus π where negative: [0, π]
    return theta_h, theta_d, np.where(phi_d <= -np.pi, np.pi, np.where(phi_d < 0.0, phi_d + np.pi, phi_d))


def bins(theta_h: np.ndarray, theta_d: np.ndarray, phi_d: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """BRDFRead.cpp's bin indices of the angles."""
    half = np.clip(np.floor(THETA_H * np.sqrt(np.maximum(theta_h, 0.0) / (np.pi / 2))), 0, THETA_H - 1).astype(int)
    diff = np.clip(np.floor(THETA_D * theta_d / (np.pi / 2)), 0, THETA_D - 1).astype(int)
    phi = np.clip(np.floor(PHI_D * phi_d / np.pi), 0, PHI_D - 1).astype(int)  # φ_d = π: 179
    return half, diff, phi


def lookup(table: np.ndarray, n: np.ndarray, l: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``f(l, v)``, ``(N, 3)``: the table's entry for the directions' bins (nearest bin, as BRDFRead.cpp)."""
    return table[bins(*half_diff_angles(n, l, v))]


def bin_centres() -> tuple[np.ndarray, np.ndarray]:
    """Unit ``l`` and ``v`` ``(90, 90, 180, 3)`` at the centre of every bin, for ``n = z``: what
    :func:`tabulate` evaluates an analytic BRDF at."""
    ih, idd, ip = np.meshgrid(np.arange(THETA_H), np.arange(THETA_D), np.arange(PHI_D), indexing="ij")
    theta_h = ((ih + 0.5) / THETA_H) ** 2 * (np.pi / 2)
    theta_d = (idd + 0.5) / THETA_D * (np.pi / 2)
    phi_d = (ip + 0.5) / PHI_D * np.pi
    diff = np.stack([np.sin(theta_d) * np.cos(phi_d), np.sin(theta_d) * np.sin(phi_d), np.cos(theta_d)], axis=-1)
    # undo the rotation by −θ_h about the binormal y (φ_h = 0): h = (sin θ_h, 0, cos θ_h)
    c, s = np.cos(theta_h), np.sin(theta_h)
    l = np.stack([c * diff[..., 0] + s * diff[..., 2], diff[..., 1], -s * diff[..., 0] + c * diff[..., 2]], axis=-1)
    h = np.stack([s, np.zeros_like(s), c], axis=-1)
    v = 2.0 * np.sum(h * l, axis=-1, keepdims=True) * h - l
    return l, v


def tabulate(brdf) -> np.ndarray:
    """A ``(90, 90, 180, 3)`` table of ``brdf(n, l, v) -> (N, 3)`` at the bin centres, ``n = z``;
    0 where either direction is below the surface."""
    l, v = bin_centres()
    l, v = l.reshape(-1, 3), v.reshape(-1, 3)
    n = np.broadcast_to([0.0, 0.0, 1.0], l.shape)
    values = np.where(((l[:, 2] > 0) & (v[:, 2] > 0))[:, None], brdf(n, l, v), 0.0)
    return values.reshape(THETA_H, THETA_D, PHI_D, 3)
