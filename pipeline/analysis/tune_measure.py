"""Measuring one candidate for ``tune``: the truth it is held to, a scene drawn through the
input's camera, and the ΔE00 statistics over an object's interior pixels."""
from __future__ import annotations

import numpy as np

from pipeline.analysis.compare_spectral import has_spectra, with_bands
from pipeline.analysis.tune_candidates import BAND_LADDER
from pipeline.config import LoadedConfig
from pipeline.scene.camera import Camera
from pipeline.scene.scene import Scene, load

METRICS = ("p95", "mean", "max")
#: Each metric's position in :func:`object_stats`' tuple.
STAT = {"mean": 0, "p95": 1, "max": 2}


class PinnedScene(Scene):
    """A scene drawn through a given camera (one object of a larger scene, seen as in it)."""

    def __init__(self, scene: Scene, camera: Camera):
        super().__init__(scene.loaded, scene.objects)
        self._camera = camera

    def camera(self, size=None) -> Camera:
        return self._camera


def object_stats(image: np.ndarray, overlay: np.ndarray, truth, k: int) -> tuple[float, float, float]:
    """ΔE00 mean, p95, max of ``image`` against the truth over object ``k``'s interior pixels."""
    from pipeline.reference import delta_e
    from pipeline.reference.metric import interior, summary

    mask = interior(truth.object_index, k, overlay)
    return summary(delta_e(image[mask][None, :, :3], truth.pixels[mask][None])[0] if mask.any() else np.zeros(0))


def with_objects(loaded: LoadedConfig, objects: list) -> LoadedConfig:
    return LoadedConfig(loaded.config.model_copy(update={"objects": objects}), loaded.source, loaded.base_dir, loaded.lines)


def truth_of(loaded: LoadedConfig):
    """The reference every candidate is measured against (see the module's docstring)."""
    from pipeline.reference import render_reference

    truth_config = with_bands(loaded, BAND_LADDER[-1]) if has_spectra(loaded) else loaded
    return render_reference(load(truth_config), viewer="local")


def worst(stats: list[tuple[float, float, float]], metric: str) -> float:
    """The largest object error under ``metric`` (0 for no objects)."""
    return max((s[STAT[metric]] for s in stats), default=0.0)
