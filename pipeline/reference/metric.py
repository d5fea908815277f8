"""The per-pixel figure a GPU image and its reference are compared by: CIEDE2000 between two
8-bit sRGB images, computed with colour-science; the pixels of an object it is taken over, and
the figures it is summed up in.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage

from pipeline.values.lazy_colour import colour_science

#: Pixels nearer an object's silhouette than this mix in what lies behind it, so ΔE00 skips them.
MARGIN = 2


def delta_e(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Per-pixel CIEDE2000 between two 8-bit sRGB images (colour-science)."""
    return ciede2000(lab(a), lab(b))


def lab(image: np.ndarray) -> np.ndarray:
    """CIE L*a*b* (D65) of 8-bit sRGB values, ``(..., 3)``."""
    colour = colour_science()
    return colour.XYZ_to_Lab(colour.sRGB_to_XYZ(np.asarray(image, dtype=np.float64) / 255.0))


def ciede2000(lab_a: np.ndarray, lab_b: np.ndarray) -> np.ndarray:
    """CIEDE2000 between L*a*b* values, ``(..., 3)`` each (colour-science)."""
    return colour_science().delta_E(lab_a, lab_b, method="CIE 2000")


def interior(owner: np.ndarray, k: int, overlay: np.ndarray) -> np.ndarray:
    """The pixels object ``k``'s ΔE00 is taken over: at least :data:`MARGIN` pixels inside
    where ``owner`` (per-pixel object index) is ``k``, and not under an overlay (``overlay``:
    edges, scalar bars)."""
    return ndimage.binary_erosion(owner == k, iterations=MARGIN) & ~overlay


def summary(values: np.ndarray) -> tuple[float, float, float]:
    """ΔE00 mean, 95th percentile and max of ``values``; zeros when there are none."""
    if not values.size:
        return 0.0, 0.0, 0.0
    return float(values.mean()), float(np.percentile(values, 95)), float(values.max())
