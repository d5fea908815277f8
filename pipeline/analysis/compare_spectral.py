"""``shadepipe compare`` for a scene with spectra: its RGB render against its spectral one.

A scene has spectra when ``render.spectral`` is on or a colour is a spectrum (an illuminant,
a blackbody, a ColorChecker patch, a measured reflectance). Both renders are made on the GPU,
the file's own and the other one (RGB without ``render.spectral``; spectral with the file's
bands, or :data:`DEFAULT_BANDS`), and per object the report gives ΔE00 mean / p95 / max
between them, and the steady frame time of each: how far RGB is off for these lights and
materials, and what the spectrum costs. A scene with fluorescence is also rendered in RGB with
the naive reduction (:mod:`pipeline.lighting.fluorescence`), and its ΔE00 against the spectral
render stands beside the file's own (``naive mean``, ``naive p95``).
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass

import numpy as np
from pydantic import BaseModel

from pipeline.analysis.compare import measure, timings
from pipeline.config import LoadedConfig
from pipeline.scene.scene import load
from pipeline.values.colors import Color

#: Bands of the spectral render when the file shades in RGB.
DEFAULT_BANDS = 31


@dataclass
class SpectralDifference:
    bands: int
    objects: list[dict]  # label, pixels, mean, p95, max
    rgb_frame_ms: float
    spectral_frame_ms: float

    def table(self) -> str:
        naive = any("naive_mean" in o for o in self.objects)
        rows = [f"RGB against spectral ({self.bands} bands), ΔE00 between the two GPU renders"
                + (" (RGB fluorescence: the reduced 3×3 matrix; naive reduction beside it)" if naive else ""),
                "object               pixels    mean     p95     max" + ("  naive mean  naive p95" if naive else "")]
        rows += [f"{o['label'][:20]:20s} {o['pixels']:6d} {o['mean']:7.3f} {o['p95']:7.3f} {o['max']:7.2f}"
                 + (f" {o['naive_mean']:11.3f} {o['naive_p95']:10.3f}" if "naive_mean" in o else "") for o in self.objects]
        rows.append(f"steady frame: RGB {self.rgb_frame_ms:.2f} ms, spectral {self.spectral_frame_ms:.2f} ms")
        return "\n".join(rows)

    def json(self) -> str:
        return json.dumps(asdict(self), indent=2)


def has_spectra(loaded: LoadedConfig) -> bool:
    """Whether the scene shades spectrally, names a spectrum anywhere or has fluorescence."""
    return (loaded.config.render.spectral is not None or any(c.spectrum is not None for c in _colors(loaded.config))
            or _fluorescent(loaded))


def _fluorescent(loaded: LoadedConfig) -> bool:
    return any(getattr(o.material, "fluorescence", None) is not None for o in loaded.config.objects)


def with_naive_reduction(loaded: LoadedConfig) -> LoadedConfig:
    """The file's config with every fluorescence reduced naively in RGB."""
    def naive(obj):
        fl = getattr(obj.material, "fluorescence", None)
        if fl is None:
            return obj
        material = obj.material.model_copy(update={"fluorescence": fl.model_copy(update={"reduction": "naive"})})
        return obj.model_copy(update={"material": material})

    config = loaded.config.model_copy(update={"objects": [naive(o) for o in loaded.config.objects]})
    return LoadedConfig(config, loaded.source, loaded.base_dir, loaded.lines)


def _colors(node):
    if isinstance(node, Color):
        yield node
    elif isinstance(node, BaseModel):
        for name in type(node).model_fields:
            yield from _colors(getattr(node, name))
    elif isinstance(node, (list, tuple)):
        for item in node:
            yield from _colors(item)


def with_bands(loaded: LoadedConfig, bands: int | None) -> LoadedConfig:
    """The file's config shaded in ``bands`` bands, or in RGB for None."""
    own = loaded.config.render.spectral
    render = loaded.config.render.model_copy(update={"spectral": None})
    if bands is not None:
        spectral = {"bands": bands} | ({"range": list(own.range)} if own is not None else {})
        render = loaded.config.render.model_validate(render.model_dump() | {"spectral": spectral})
    return LoadedConfig(loaded.config.model_copy(update={"render": render}), loaded.source, loaded.base_dir, loaded.lines)


def rgb_against_spectral(loaded: LoadedConfig) -> tuple[SpectralDifference, np.ndarray]:
    """The report and its per-pixel ΔE00 map (NaN off the objects)."""
    from pipeline.reference import delta_e
    from pipeline.reference.metric import interior, summary

    spectral = loaded.config.render.spectral
    bands = spectral.bands if spectral is not None else DEFAULT_BANDS
    rgb_scene, spectral_scene = load(with_bands(loaded, None)), load(with_bands(loaded, bands))
    rgb, overlay = measure(rgb_scene)
    spec, _ = measure(spectral_scene)
    (rgb_timing, spectral_timing), _ = timings([rgb_scene, spectral_scene])
    rgb_ms, spec_ms = rgb_timing.frame_ms, spectral_timing.frame_ms
    de = delta_e(rgb[..., :3], spec[..., :3])
    de_naive = None
    if _fluorescent(loaded):
        naive, _ = measure(load(with_naive_reduction(with_bands(loaded, None))))
        de_naive = delta_e(naive[..., :3], spec[..., :3])
    owner = _object_index(rgb_scene)
    de_map = np.full(de.shape, np.nan)
    objects = []
    for k, label in enumerate(obj.label for obj in rgb_scene.objects):
        mask = interior(owner, k, overlay)
        values = de[mask]
        de_map[mask] = values
        stats = summary(values)
        row = {"label": label, "pixels": int(values.size), "mean": stats[0], "p95": stats[1], "max": stats[2]}
        if de_naive is not None and values.size:
            row |= {"naive_mean": float(de_naive[mask].mean()), "naive_p95": float(np.percentile(de_naive[mask], 95))}
        objects.append(row)
    return SpectralDifference(bands, objects, rgb_ms, spec_ms), de_map


def _object_index(scene) -> np.ndarray:
    """Which object each pixel shows (the reference's ray cast or G-buffer), -1 for none."""
    from pipeline.reference import render_reference

    return render_reference(scene).object_index
