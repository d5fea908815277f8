"""Textures in spectral renders (docs/README.md#textures): the texel is uplifted like any RGB colour and
multiplies the material colour's bands, ``C_d(λ) = uplift(texel) × color(λ)``, per pixel (flat
and Gouraud: the shades of texels R, G and B per face or vertex, combined per pixel).

The checker plane of tests/test_textures.py, lit head-on (n·l = 1, no ambient: ``R = C_d``), a
ColorChecker reflectance as ``color``, 12 bands: each square's colour is written out here from
the 1 nm data (Mallett's basis and the patch averaged into bands, times the texel's linear
value, through the bands' sRGB matrix), and the GPU and the float64 reference are compared
with it and with each other, away from square edges (nearest filter: a pixel on an edge may
take either square)."""
from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

import pipeline
from pipeline.reference import render_reference
from pipeline.reference.mesh import render_interpolated
from pipeline.values import spectra
from tests.test_textures import checker_scene, parity, pinhole_uv

BANDS = 12
PATCH = "orange"
TEXELS = ([0.9, 0.35, 0.1], [0.2, 0.6, 0.85])  # sRGB-encoded, coloured: a grey's uplift is flat


def spectral_checker(interpolation: str = "phong") -> dict:
    spec = checker_scene(interpolation)
    spec["render"] |= {"color_space": "linear", "spectral": {"bands": BANDS}}
    spec["objects"][0]["material"]["color"] = {"colorchecker": PATCH}
    spec["objects"][0]["material"]["texture"]["checker"]["colors"] = [list(c) for c in TEXELS]
    return spec


def by_hand(encoded: list[float]) -> np.ndarray:
    """The linear sRGB of a square of texel ``encoded``: Σ_b to_srgb_b · uplift_b(texel) · ρ_b."""
    bands = spectra.Bands(BANDS)
    texel = np.round(np.asarray(encoded, dtype=np.float64) * 255) / 255  # an 8-bit texel
    texel = np.where(texel <= 0.04045, texel / 12.92, ((texel + 0.055) / 1.055) ** 2.4)  # sRGB decode
    uplift = bands.average(bands.take(spectra.uplift_basis())) @ texel
    patch = bands.average(bands.take(spectra.colorchecker(PATCH).values))
    return bands.to_srgb @ (uplift * patch)


def pixel(linear: np.ndarray) -> np.ndarray:
    linear = np.clip(linear, 0, 1)
    return np.round(np.where(linear <= 0.0031308, 12.92 * linear, 1.055 * linear ** (1 / 2.4) - 0.055) * 255)


@pytest.mark.parametrize("interpolation", ["phong", "gouraud", "flat"])
def test_a_spectral_checker_takes_the_uplifted_texel_times_the_colours_bands(interpolation):
    """Flat and Gouraud shade texels R, G and B per face or vertex and combine them per pixel."""
    scene = pipeline.load(spectral_checker(interpolation))
    reference = render_reference(scene)
    gpu = scene.render().astype(int)
    ref = (reference.pixels if interpolation == "phong" else render_interpolated(scene)[0]).astype(int)
    squares = parity(pinhole_uv())
    for k, texel in enumerate(TEXELS):
        inside = ndimage.binary_erosion(squares == k, iterations=1)
        assert inside.sum() > 500
        linear = by_hand(texel)
        # measured: the reference's float64 values within 7e-11 of these (bound 1e-9); the GPU's and the
        # references' pixels 0 levels off on every inner pixel of both squares, for all three
        # interpolations; bound 1 (8-bit rounding). Deliberate mistakes: the texel multiplying the
        # bands un-uplifted is 65 levels off (GPU or reference), the texel left out (the colour's
        # bands alone) 84; per vertex, the RGB rule (rest + (full − rest)·texel) 17.
        assert np.abs(reference.shaded[inside] - linear).max() < 1e-9
        assert np.abs(gpu[inside] - pixel(linear)).max() <= 1, (k, pixel(linear), gpu[inside].mean(axis=0))
        assert np.abs(ref[inside] - pixel(linear)).max() <= 1
    assert (np.abs(gpu - ref).max(axis=-1) > 1).mean() < 0.005  # edge pixels only (measured 0.01 %)
