"""The per-pixel figure a GPU image and its reference are compared by: CIEDE2000 between two
8-bit sRGB images, computed with colour-science.
"""
from __future__ import annotations

import numpy as np

from pipeline.values.lazy_colour import colour_science


def delta_e(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Per-pixel CIEDE2000 between two 8-bit sRGB images (colour-science)."""
    colour = colour_science()
    lab = [colour.XYZ_to_Lab(colour.sRGB_to_XYZ(np.asarray(x, dtype=np.float64) / 255.0)) for x in (a, b)]
    return colour.delta_E(lab[0], lab[1], method="CIE 2000")
