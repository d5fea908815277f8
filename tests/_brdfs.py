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


def asymmetric_table() -> np.ndarray:
    """:func:`difference_angle_table` with a ``cos φ_d`` term in place of ``sin² φ_d``: no
    symmetry φ_d → π − φ_d, which no real table breaks but a wrong fold of negative φ_d (−φ_d
    instead of φ_d + π) would hide behind."""
    ih, idd, ip = np.meshgrid(np.arange(90), np.arange(90), np.arange(180), indexing="ij")
    cos_h = np.cos(((ih + 0.5) / 90) ** 2 * np.pi / 2)[..., None]
    cos_d = np.cos((idd + 0.5) / 90 * np.pi / 2)[..., None]
    phi_d = ((ip + 0.5) / 180 * np.pi)[..., None]
    return (0.12 + np.array([0.25, 0.12, 0.05]) * cos_d**3 + np.array([0.0, 0.1, 0.3]) * cos_h**8
            + np.array([0.12, 0.0, -0.1]) * np.cos(phi_d)) / np.pi


def brdfread_bins(theta_in: float, fi_in: float, theta_out: float, fi_out: float) -> tuple[int, int, int]:
    """The (θ_h, θ_d, φ_d) bins MERL's BRDFRead.cpp looks up for these angles: its
    ``std_coords_to_half_diff_coords`` and ``*_index`` functions ported literally, operation by
    operation in float64 (``int()`` truncates as C's cast does; acos arguments clamped, where C
    would give NaN)."""
    import math

    def normalize(v):
        return v / math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])

    def rotate_vector(vector, axis, angle):
        cos_ang, sin_ang = math.cos(angle), math.sin(angle)
        out = vector * cos_ang
        temp = (axis[0] * vector[0] + axis[1] * vector[1] + axis[2] * vector[2]) * (1.0 - cos_ang)
        out = out + axis * temp
        cross = np.array([axis[1] * vector[2] - axis[2] * vector[1], axis[2] * vector[0] - axis[0] * vector[2],
                          axis[0] * vector[1] - axis[1] * vector[0]])
        return out + cross * sin_ang

    def direction(theta, fi):
        proj = math.sin(theta)
        return normalize(np.array([proj * math.cos(fi), proj * math.sin(fi), math.cos(theta)]))

    vin, vout = direction(theta_in, fi_in), direction(theta_out, fi_out)
    half = normalize((vin + vout) / 2.0)
    theta_half, fi_half = math.acos(min(max(half[2], -1.0), 1.0)), math.atan2(half[1], half[0])
    temp = rotate_vector(vin, np.array([0.0, 0.0, 1.0]), -fi_half)
    diff = rotate_vector(temp, np.array([0.0, 1.0, 0.0]), -theta_half)
    theta_diff, fi_diff = math.acos(min(max(diff[2], -1.0), 1.0)), math.atan2(diff[1], diff[0])

    if theta_half <= 0.0:
        half_index = 0
    else:
        half_index = min(max(int(math.sqrt(theta_half / (math.pi / 2.0) * 90 * 90)), 0), 89)
    diff_index = min(max(int(theta_diff / (math.pi * 0.5) * 90), 0), 89)
    if fi_diff < 0.0:
        fi_diff += math.pi
    phi_index = min(max(int(fi_diff / math.pi * 360 / 2), 0), 179)
    return half_index, diff_index, phi_index
