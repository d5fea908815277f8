"""Colours as users write them (sRGB-encoded) and as shaders use them (linear RGB).

SPEC §2: a colour in a pipeline file is a CSS/matplotlib name, a hex string, an ``[r, g, b]``
triple in 0..1 (all sRGB-encoded, as a user picks them) or ``{temperature: K}``, a blackbody
normalised to luminance 1 (linear by construction). The transfer functions are the
IEC 61966-2-1 piecewise sRGB curve, in NumPy (the same formulas, thresholds and branches as
colour-science's ``cctf_encoding``/``cctf_decoding``, which the tests compare against);
colour-science itself is imported only for what needs more than the curve (blackbodies).
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass, field, replace
from functools import lru_cache
from types import ModuleType

import numpy as np
import pyvista as pv

#: Blackbody temperatures accepted, in kelvin (colour-science's CIE 1931 tables cover these well).
TEMPERATURE_RANGE = (1000.0, 40000.0)


#: Linear value at and below which the sRGB encoding is the straight segment ``12.92 · L``.
ENCODE_THRESHOLD = 0.0031308
#: Encoded value below which decoding is the straight segment (the encoding of
#: ENCODE_THRESHOLD, 0.0404499..., as colour-science uses: 0.04045 itself takes the power).
DECODE_THRESHOLD = 12.92 * ENCODE_THRESHOLD


def _spow(x: np.ndarray, p: float) -> np.ndarray:
    """``sign(x) · |x|^p``: the curve extended oddly to negative values (colour-science's ``spow``)."""
    return np.sign(x) * np.abs(x) ** p


def srgb_to_linear(encoded: np.ndarray) -> np.ndarray:
    """Decode sRGB-encoded values to linear RGB (float64)."""
    v = np.asarray(encoded, dtype=np.float64)
    return np.where(v <= DECODE_THRESHOLD, v / 12.92, _spow((v + 0.055) / 1.055, 2.4))


def linear_to_srgb(linear: np.ndarray) -> np.ndarray:
    """Encode linear RGB with the sRGB curve (float64, no clamping)."""
    l = np.asarray(linear, dtype=np.float64)
    return np.where(l <= ENCODE_THRESHOLD, l * 12.92, 1.055 * _spow(l, 1 / 2.4) - 0.055)


def colour_science() -> ModuleType:
    """colour-science, imported on first use (it costs ~0.5 s: SciPy, matplotlib).

    Without SciPy it warns that SciPy features are unavailable; none used here needs them,
    so that one warning is silenced.
    """
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message='"SciPy" related API features are not available')
        import colour
    return colour


@lru_cache(maxsize=64)
def blackbody_linear(kelvin: float) -> tuple[float, float, float]:
    """Linear sRGB of a blackbody at ``kelvin``, scaled to luminance Y = 1."""
    colour = colour_science()
    xyz = colour.sd_to_XYZ(colour.sd_blackbody(kelvin))
    xyz = xyz / xyz[1]
    rgb = colour.XYZ_to_RGB(xyz, "sRGB", apply_cctf_encoding=False, chromatic_adaptation_transform=None)
    return tuple(float(c) for c in rgb)


@dataclass(frozen=True)
class Color:
    """A colour from a pipeline file, with both encodings at hand."""

    linear: tuple[float, float, float]
    encoded: tuple[float, float, float]
    spec: object = field(default=None, compare=False)  # as written in the file (for schema defaults, reports)

    @classmethod
    def from_encoded(cls, rgb) -> Color:
        enc = tuple(float(c) for c in rgb)
        return cls(linear=tuple(float(c) for c in srgb_to_linear(enc)), encoded=enc)

    @classmethod
    def from_temperature(cls, kelvin: float) -> Color:
        lin = blackbody_linear(float(kelvin))
        return cls(linear=lin, encoded=tuple(float(c) for c in linear_to_srgb(np.clip(lin, 0.0, None))))

    @property
    def written(self) -> tuple[float, float, float]:
        """The colour as written straight to the image (backgrounds, edge lines): encoded and
        clamped to [0, 1] (a blackbody of luminance 1 can have encoded channels above 1)."""
        return tuple(float(np.clip(c, 0.0, 1.0)) for c in self.encoded)

    def pixel(self) -> np.ndarray:
        """:attr:`written` as the 8-bit pixel it becomes."""
        return np.rint(np.asarray(self.written) * 255.0).astype(np.uint8)

    def values(self, color_space: str) -> np.ndarray:
        """The triple that shading uses: linear for ``linear``, encoded for ``display``."""
        return np.array(self.linear if color_space == "linear" else self.encoded, dtype=np.float64)


def parse_color(value) -> Color:
    """Parse a colour as written in a pipeline file; raise ``ValueError`` with what was expected."""
    if isinstance(value, Color):
        return value
    if isinstance(value, str):
        try:
            return replace(Color.from_encoded(pv.Color(value).float_rgb), spec=value)
        except ValueError:
            raise ValueError(
                f"unknown colour {value!r}: expected a CSS/matplotlib name (e.g. 'tan'), "
                "a hex string ('#ff8800'), [r, g, b] in 0..1 or {temperature: K}"
            ) from None
    if isinstance(value, dict):
        if set(value) != {"temperature"}:
            raise ValueError(f"a colour mapping takes exactly one key, 'temperature' (kelvin); got {sorted(value)}")
        kelvin = value["temperature"]
        if isinstance(kelvin, bool) or not isinstance(kelvin, (int, float)):
            raise ValueError(f"temperature must be a number of kelvin, got {kelvin!r}")
        lo, hi = TEMPERATURE_RANGE
        if not lo <= kelvin <= hi:
            raise ValueError(f"temperature must be between {lo:g} and {hi:g} K, got {kelvin:g}")
        return replace(Color.from_temperature(kelvin), spec={"temperature": kelvin})
    if isinstance(value, (list, tuple)):
        if len(value) != 3 or any(isinstance(c, bool) or not isinstance(c, (int, float)) for c in value):
            raise ValueError(f"an RGB colour is a list of three numbers in 0..1, got {value!r}")
        if any(not (0.0 <= c <= 1.0) for c in value):
            raise ValueError(f"RGB components must be in 0..1 (sRGB-encoded), got {list(value)}")
        return replace(Color.from_encoded(value), spec=list(value))
    raise ValueError(f"expected a colour (name, hex, [r, g, b] or {{temperature: K}}), got {value!r}")


def encode_output(linear: np.ndarray, color_space: str) -> np.ndarray:
    """Final pixel values from shaded values: clamp to [0, 1], sRGB-encode (linear mode), 8 bits."""
    clamped = np.clip(np.nan_to_num(linear, nan=0.0), 0.0, 1.0)
    encoded = linear_to_srgb(clamped) if color_space == "linear" else clamped
    return np.rint(encoded * 255.0).astype(np.uint8)


#: ``render.background: transparent``: nothing behind the scene (an RGBA image, alpha 0 there).
TRANSPARENT = Color(linear=(0.0, 0.0, 0.0), encoded=(0.0, 0.0, 0.0), spec="transparent")
