"""colour-science, imported on first use: it costs ~0.5 s (SciPy, matplotlib), and most renders
need only the sRGB curve, which :mod:`pipeline.values.colors` computes itself."""
from __future__ import annotations

import warnings
from types import ModuleType


def colour_science() -> ModuleType:
    """The ``colour`` module. Without SciPy it warns that SciPy features are unavailable; none
    used here needs them, so that one warning is silenced."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message='"SciPy" related API features are not available')
        import colour
    return colour
