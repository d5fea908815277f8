"""MERL-format tables written from analytic BRDFs, for the measured-model tests and examples."""
from __future__ import annotations

import numpy as np

from pipeline.values.colors import srgb_to_linear


def lambert_table(encoded_rgb) -> np.ndarray:
    """``C/π`` everywhere: renders as lambert with colour ``C`` (sRGB-encoded as in a file)."""
    return np.broadcast_to(srgb_to_linear(encoded_rgb) / np.pi, (90, 90, 180, 3)).copy()


def difference_angle_table() -> np.ndarray:
    """A table that changes with θ_h, θ_d and φ_d, each in its own way, so that a wrong
    difference-angle rotation or a swapped axis shows in the picture. The φ_d term, sin² φ_d,
    keeps the symmetry φ_d → π − φ_d that reciprocity and isotropy give real tables, and
    changes under a swap of the half-vector frame's axes (φ_d → π/2 − φ_d)."""
    ih, idd, ip = np.meshgrid(np.arange(90), np.arange(90), np.arange(180), indexing="ij")
    cos_h = np.cos(((ih + 0.5) / 90) ** 2 * np.pi / 2)[..., None]
    cos_d = np.cos((idd + 0.5) / 90 * np.pi / 2)[..., None]
    phi_d = ((ip + 0.5) / 180 * np.pi)[..., None]
    return (0.08 + np.array([0.25, 0.12, 0.05]) * cos_d**3 + np.array([0.0, 0.1, 0.3]) * cos_h**8
            + np.array([0.15, 0.0, 0.1]) * np.sin(phi_d) ** 2) / np.pi
