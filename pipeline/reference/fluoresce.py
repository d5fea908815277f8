"""Float64 fluorescence (docs/README.md#fluorescence), written apart from the shader path: re-radiation at 1 nm.

Spectral scenes: for every light, its spectrum at 1 nm over the rendered range (an emission
normalised to Y = 1 at 1 nm, a dark lamp to D65's radiant power over 300–780 nm at Y = 1; any other colour D65
seen through its reflectance), re-radiated by the double sum

    F(λo) = Σ_λi q · a(λi) · ê(λo) · E(λi)   over λi < λo,   ê = e / Σ e,

then ``k_d · max(n·l, 0)`` times its XYZ ``Σ_λo F(λo)·(x̄, ȳ, z̄)(λo)`` in linear sRGB. So the
GPU's bands and this differ only by band averaging. RGB scenes: the reduced 3×3 matrix of the
material (:func:`pipeline.lighting.fluorescence.reduced`, the RGB model's own parameter) times
each light's RGB irradiance.
"""
from __future__ import annotations

import numpy as np

from pipeline.lighting.shading_point import ShadingPoint
from pipeline.values import spectra
from pipeline.values.colors import WHITE
from pipeline.lighting.fluorescence import reduced
from pipeline.values.rows import dot
from pipeline.values.spectra import grid_rows


def _light_1nm(color, lo: int, hi: int) -> np.ndarray:
    """A light colour's spectrum at 1 nm over ``lo``–``hi``, per unit intensity."""
    take = grid_rows(lo, hi)
    y_bar = spectra.observer()[take, 1]
    d65 = spectra.illuminant("D65").values[take]
    d65 = d65 / (d65 @ y_bar)
    spectrum = color.spectrum
    if spectrum is None or spectrum.kind != "emission":
        if spectrum is not None:
            return d65 * spectrum.values[take]
        return d65 * (spectra.uplift_basis()[take] @ np.asarray(color.linear))
    s_all, d65_all, y_all = spectrum.values, spectra.illuminant("D65").values, spectra.observer()[:, 1]
    efficacy, daylight = (s_all @ y_all) / s_all.sum(), (d65_all @ y_all) / d65_all.sum()
    if efficacy >= spectra.DARK_EFFICACY * daylight:
        y = s_all[take] @ y_bar
        return s_all[take] / y if y > 0 else np.zeros_like(y_bar)
    # a dark lamp: D65's radiant power over 300–780 nm, D65 at Y = 1 over the range
    return s_all[take] * d65_all.sum() / s_all.sum() / (d65_all[take] @ y_bar)


def _reradiated_srgb(fl, light_1nm: np.ndarray, lo: int, hi: int) -> np.ndarray:
    """Linear sRGB of what ``fl`` re-radiates from ``light_1nm``: the double sum, written out."""
    take = grid_rows(lo, hi)
    a, e = fl.absorption.values[take], fl.emission.values[take]
    e_hat = e / e.sum()
    absorbed = fl.quantum_yield * a * light_1nm
    out = np.array([e_hat[o] * absorbed[:o].sum() for o in range(len(e_hat))])  # λi < λo
    xyz = out @ spectra.observer()[take]
    return spectra.xyz_to_srgb() @ xyz


def fluorescence(scene, obj, s: ShadingPoint, cam) -> np.ndarray:
    """Float64 linear sRGB that ``obj``'s fluorescence adds at the surface points ``s``, ``(N, 3)``."""
    params = obj.config.material
    fl, bands = params.fluorescence, scene.bands
    camera_to_world = np.linalg.inv(cam.view_matrix())
    total = np.zeros_like(s.n)
    for light in obj.lights:
        unit_light = light.model_copy(update={"color": WHITE, "intensity": 1.0})
        geometry = unit_light.sample(s.p, "linear", camera_to_world)
        weight = params.diffuse * geometry.E[:, :1] * np.maximum(dot(s.n, geometry.l), 0.0)
        if bands is None:
            rgb = reduced(fl) @ np.asarray(light.radiance(scene.color_space))
        else:
            rgb = light.intensity * _reradiated_srgb(fl, _light_1nm(light.color, bands.lo, bands.hi), bands.lo, bands.hi)
        total += weight * rgb
    return total
