"""Fluorescence's re-radiation matrix D (:mod:`pipeline.values.fluorescence` defines it and
checks the field) at 1 nm, in spectral bands, and reduced to 3×3 for RGB renders.

- Spectral renders: :func:`band_matrix` is D averaged to the bands (out: the mean over the
  band's 1 nm samples; in: the sum, as a band value stands for each of its samples), in the
  bands' relative-to-D65 units (:class:`~pipeline.values.spectra.Bands`).
- RGB renders: a 3×3 *reduced* matrix ``M = S · D · B`` (:func:`reduced`) with ``S`` the 3×N
  sensor (CIE 1931 2° → linear sRGB, the light normalised as in spectral mode) and ``B`` an
  N×3 upsampling basis with ``S · B = I``. Two bases:

  - ``non_orthogonal`` (the default): ``B = diag(D65̂) · U · (S · diag(D65̂) · U)⁻¹``, U the
    Mallett & Yuksel (2019) reflectance basis: a light's RGB becomes D65 seen through a
    reflectance, so D65 (RGB white) upsamples to D65 exactly and under D65 the RGB render's
    re-radiation equals the spectral one (the illuminant-weighted reduction, after Fichet,
    Belcour & Barla 2024, "Non-orthogonal reduction for rendering fluorescent materials in
    non-spectral engines"; we could not read the paper itself, and a published summary
    describes its upsampling as the observer's dual basis, i.e. ``naive`` below).
  - ``naive``: ``B = Sᵀ (S Sᵀ)⁻¹``, the orthogonal projection on the observer's span.

  ``benchmarks/fluorescence_bench.py`` measures both against the 1 nm truth per illuminant.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from pipeline.values import spectra
from pipeline.values.fluorescence import FluorescenceParams
from pipeline.values.spectra import Bands, grid_rows


def has_power(fl: FluorescenceParams, lo: int, hi: int) -> bool:
    """Whether the emission has power in ``lo``–``hi`` nm (else nothing could be re-emitted there)."""
    return bool(fl.emission.values[grid_rows(lo, hi)].sum() > 0)


def reradiation(fl: FluorescenceParams, lo: int, hi: int) -> np.ndarray:
    """D(λo, λi) at 1 nm over ``lo``–``hi``, ``(N, N)`` (rows: out, columns: in)."""
    if not has_power(fl, lo, hi):
        raise ValueError(f"the emission has no power in the rendered range {lo}–{hi} nm")
    take = grid_rows(lo, hi)
    a, e = fl.absorption.values[take], fl.emission.values[take]
    return np.tril(fl.quantum_yield * np.outer(e / e.sum(), a), k=-1)


def band_matrix(fl: FluorescenceParams, bands: Bands) -> np.ndarray:
    """D in the bands, ``(n, n)``: out band values from in band values, both relative to D65."""
    d = reradiation(fl, bands.lo, bands.hi)
    summed_in = np.zeros((d.shape[0], bands.n))
    np.add.at(summed_in.T, bands.members, d.T)
    mean_out = bands.average(summed_in)
    return mean_out * bands.daylight[None, :] / bands.daylight[:, None]


@lru_cache(maxsize=4)
def sensor(lo: int = 380, hi: int = 730) -> np.ndarray:
    """S, ``(3, N)``: 1 nm radiance → linear sRGB (CIE 1931 2° through the sRGB matrix)."""
    return spectra.xyz_to_srgb() @ Bands(1, lo, hi).take(spectra.observer()).T


def upsampling(kind: str, lo: int = 380, hi: int = 730) -> np.ndarray:
    """B, ``(N, 3)``, with ``S · B = I``: the module docstring's two bases."""
    s = sensor(lo, hi)
    if kind == "naive":
        return s.T @ np.linalg.inv(s @ s.T)
    grid = Bands(1, lo, hi)
    d65 = grid.take(spectra.illuminant("D65").values)
    d65 = d65 / (d65 @ grid.take(spectra.observer())[:, 1])
    basis = grid.take(spectra.uplift_basis())
    basis = basis / basis.sum(axis=1, keepdims=True)  # white is 1 exactly, so D65 upsamples to D65
    weighted = d65[:, None] * basis
    return weighted @ np.linalg.inv(s @ weighted)


def reduced(fl: FluorescenceParams, kind: str | None = None, lo: int = 380, hi: int = 730) -> np.ndarray:
    """The 3×3 reduced re-radiation matrix ``S · D · B`` for linear sRGB light (``kind``: the
    material's ``reduction`` unless given)."""
    return sensor(lo, hi) @ reradiation(fl, lo, hi) @ upsampling(kind or fl.reduction, lo, hi)
