"""Colours as users write them (sRGB-encoded) and as shaders use them (linear RGB).

A colour in a pipeline file (docs/README.md#colours) is a CSS/matplotlib name, a hex string, an ``[r, g, b]``
triple in 0..1 (all sRGB-encoded, as a user picks them) or ``{temperature: K}``, a blackbody
normalised to luminance 1 (linear by construction). Spectral forms: ``{illuminant:
NAME}``, ``{colorchecker: NAME}``, ``{reflectance: {wavelengths, values}}`` and a lamp's
emission ``{spectrum: {wavelengths, values}}`` (zero beyond its samples); each carries
its :class:`~pipeline.values.spectra.Spectrum` for spectral renders and stands for its sRGB colour
otherwise (an emission's at Y = 1, a reflectance's under D65). The transfer functions are the
IEC 61966-2-1 piecewise sRGB curve, in NumPy (the same formulas, thresholds and branches as
colour-science's ``cctf_encoding``/``cctf_decoding``, which the tests compare against);
colour-science itself is imported only for what needs more than the curve (blackbodies).
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from functools import lru_cache

import numpy as np
import pyvista as pv

from pipeline.errors import short
from pipeline.values import spectra
from pipeline.values.lazy_colour import colour_science
from pipeline.values.spectra import Spectrum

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
    spectrum: Spectrum | None = field(default=None, compare=False)  # emissions and reflectances (docs/README.md#spectral)

    @classmethod
    def from_encoded(cls, rgb) -> Color:
        enc = tuple(float(c) for c in rgb)
        return cls(linear=tuple(float(c) for c in srgb_to_linear(enc)), encoded=enc)

    @classmethod
    def from_linear(cls, rgb, **kwargs) -> Color:
        lin = tuple(float(c) for c in rgb)
        return cls(linear=lin, encoded=tuple(float(c) for c in linear_to_srgb(np.clip(lin, 0.0, None))), **kwargs)

    @classmethod
    def from_temperature(cls, kelvin: float) -> Color:
        return cls.from_linear(blackbody_linear(float(kelvin)), spectrum=spectra.blackbody(float(kelvin)))

    @classmethod
    def from_spectrum(cls, spectrum: Spectrum) -> Color:
        """An emission's sRGB colour at Y = 1, or a reflectance's under D65, carrying the spectrum."""
        to_srgb = spectra.emission_srgb if spectrum.kind == "emission" else spectra.reflectance_srgb
        return cls.from_linear(to_srgb(spectrum), spectrum=spectrum)

    @property
    def written(self) -> tuple[float, float, float]:
        """The colour as written straight to the image (backgrounds, edge lines): encoded and
        clamped to [0, 1] (a blackbody of luminance 1 can have encoded channels above 1)."""
        return tuple(float(np.clip(c, 0.0, 1.0)) for c in self.encoded)

    def pixel(self) -> np.ndarray:
        """:attr:`written` as the 8-bit pixel it becomes."""
        return np.rint(np.asarray(self.written) * 255.0).astype(np.uint8)

    def values(self, color_space) -> np.ndarray:
        """The triple that shading uses: linear for ``linear``, encoded for ``display``, three
        bands of a surface colour for a :class:`~pipeline.values.spectra.BandGroup`."""
        if not isinstance(color_space, str):
            return color_space.reflectance(self)
        return np.array(self.linear if color_space == "linear" else self.encoded, dtype=np.float64)


def shading_triple(rgb, color_space) -> np.ndarray:
    """RGB values given in the shading colour space (Gooch's tones, a measured table's entries,
    ``(..., 3)``) as a model uses them: as they are in RGB, uplifted to three bands in a
    spectral :class:`~pipeline.values.spectra.BandGroup`."""
    return np.asarray(rgb, dtype=np.float64) if isinstance(color_space, str) else color_space.uplift(rgb)


#: A string PyVista would read as hex digits: with '#' or '0x', or the digits alone.
_HEX = re.compile(r"(?:#|0[xX])?([0-9a-fA-F]+)")


def parse_color(value) -> Color:
    """Parse a colour as written in a pipeline file; raise ``ValueError`` with what was expected."""
    if isinstance(value, Color):
        return value
    if isinstance(value, str):
        try:
            rgb = pv.Color(value).float_rgb
        except ValueError:
            raise ValueError(
                f"unknown colour {short(value)}: expected a CSS/matplotlib name (e.g. 'tan'), "
                "a hex string ('#ff8800'), [r, g, b] in 0..1 or {temperature: K}"
            ) from None
        digits = _HEX.fullmatch(value.strip())
        if digits and len(digits.group(1)) != 6:  # PyVista reads '#12345' as '#123450', '#1234567' as RGBA
            raise ValueError(f"a hex colour has six digits, '#rrggbb', got {short(value)} ({len(digits.group(1))} digits)")
        return replace(Color.from_encoded(rgb), spec=value)
    if isinstance(value, dict):
        return _parse_mapping(value)
    if isinstance(value, (list, tuple)):
        if len(value) != 3 or any(isinstance(c, bool) or not isinstance(c, (int, float)) for c in value):
            raise ValueError(f"an RGB colour is a list of three numbers in 0..1, got {short(value)}")
        if any(not (0.0 <= c <= 1.0) for c in value):
            raise ValueError(f"RGB components must be in 0..1 (sRGB-encoded), got {short(list(value))}")
        return replace(Color.from_encoded(value), spec=list(value))
    raise ValueError(
        "expected a colour (name, hex, [r, g, b], {temperature: K}, {illuminant: NAME}, {colorchecker: NAME}, "
        f"{{reflectance: {{wavelengths, values}}}} or {{spectrum: {{wavelengths, values}}}}), got {short(value)}"
    )


#: The keys a colour mapping may have (exactly one of them).
COLOR_MAPPINGS = ("temperature", "illuminant", "colorchecker", "reflectance", "spectrum")
#: Most samples a measured reflectance may have.
MAX_REFLECTANCE_SAMPLES = 10_000


def _parse_mapping(value: dict) -> Color:
    if len(value) != 1 or next(iter(value)) not in COLOR_MAPPINGS:
        raise ValueError(f"a colour mapping takes exactly one key, one of {', '.join(COLOR_MAPPINGS)}; got {short(list(value))}")
    key, arg = next(iter(value.items()))
    if key == "temperature":
        if isinstance(arg, bool) or not isinstance(arg, (int, float)):
            raise ValueError(f"temperature must be a number of kelvin, got {short(arg)}")
        lo, hi = TEMPERATURE_RANGE
        if not lo <= arg <= hi:
            raise ValueError(f"temperature must be between {lo:g} and {hi:g} K, got {short(arg)}")
        return replace(Color.from_temperature(arg), spec={"temperature": arg})
    if key == "reflectance":
        return replace(Color.from_spectrum(_reflectance(arg)), spec={"reflectance": arg})
    if key == "spectrum":
        return replace(Color.from_spectrum(_emission(arg)), spec={"spectrum": arg})
    names = spectra.illuminant_names() if key == "illuminant" else spectra.colorchecker_names()
    if not isinstance(arg, str) or arg not in names:
        raise ValueError(f"unknown {key} {short(arg)}: expected one of {', '.join(names)}")
    spectrum = spectra.illuminant(arg) if key == "illuminant" else spectra.colorchecker(arg)
    return replace(Color.from_spectrum(spectrum), spec={key: arg})


def _numbers(value, what: str) -> np.ndarray:
    if not isinstance(value, (list, tuple)) or any(isinstance(c, bool) or not isinstance(c, (int, float)) for c in value):
        raise ValueError(f"{what} must be a list of numbers, got {short(value)}")
    if not 2 <= len(value) <= MAX_REFLECTANCE_SAMPLES:
        raise ValueError(f"{what} must have 2 to {MAX_REFLECTANCE_SAMPLES} entries, got {len(value)}")
    try:
        array = np.array(value, dtype=np.float64)
    except OverflowError:
        raise ValueError(f"{what} must be finite numbers") from None
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{what} must be finite numbers")
    return array


def sampled_spectrum(arg, what: str, overlap: tuple[float, float], top: float | None) -> tuple[np.ndarray, np.ndarray]:
    """``{wavelengths: [nm...], values: [...]}`` checked: paired, strictly increasing, overlapping
    ``overlap`` nm, values in 0..``top``; ``what`` names it in errors. Without ``top`` (an emission,
    whose scale is normalised away: a lamp to Y = 1, a fluorescent emission to Σ ê = 1) the values
    come back divided by their largest, so that no sum of values near 1e308 overflows."""
    if not isinstance(arg, dict) or set(arg) != {"wavelengths", "values"}:
        bound = f"0..{top:g}" if top is not None else ">= 0"
        raise ValueError(f"{what} takes {{wavelengths: [nm, ...], values: [{bound}, ...]}}, got {short(arg)}")
    wavelengths, values = _numbers(arg["wavelengths"], f"{what} wavelengths"), _numbers(arg["values"], f"{what} values")
    if len(wavelengths) != len(values):
        raise ValueError(f"{what} has {len(wavelengths)} wavelengths and {len(values)} values; they must pair up")
    if np.any(np.diff(wavelengths) <= 0):
        raise ValueError(f"{what} wavelengths must increase strictly")
    lo, hi = overlap
    if wavelengths[0] > hi or wavelengths[-1] < lo:
        raise ValueError(f"{what} wavelengths must overlap {lo:g}–{hi:g} nm, got {wavelengths[0]:g}–{wavelengths[-1]:g}")
    if np.any(values < 0) or (top is not None and np.any(values > top)):
        raise ValueError(f"{what} values must be in 0..{top:g}" if top is not None else f"{what} values must be >= 0")
    if top is None and values.max() > 0:
        values = values / values.max()
    return wavelengths, values


def _reflectance(arg) -> Spectrum:
    """``{wavelengths: [nm...], values: [0..1 ...]}``: linear between samples, constant beyond."""
    return spectra.reflectance(*sampled_spectrum(arg, "reflectance", (380, 730), 1.0))


def _emission(arg) -> Spectrum:
    """``{wavelengths: [nm...], values: [>= 0 ...]}``: a lamp, linear between samples, zero beyond."""
    wavelengths, values = sampled_spectrum(arg, "spectrum", spectra.RANGE_LIMITS, None)
    spectrum = spectra.emission(wavelengths, values)
    if not np.any(spectrum.values > 0):
        raise ValueError(f"spectrum has no power between {spectra.RANGE_LIMITS[0]} and {spectra.RANGE_LIMITS[1]} nm")
    return spectrum


def encode_output(linear: np.ndarray, color_space: str) -> np.ndarray:
    """Final pixel values from shaded values: clamp to [0, 1], sRGB-encode (linear mode), 8 bits."""
    clamped = np.clip(np.nan_to_num(linear, nan=0.0), 0.0, 1.0)
    encoded = linear_to_srgb(clamped) if color_space == "linear" else clamped
    return np.rint(encoded * 255.0).astype(np.uint8)


#: ``render.background: transparent``: nothing behind the scene (an RGBA image, alpha 0 there).
TRANSPARENT = Color(linear=(0.0, 0.0, 0.0), encoded=(0.0, 0.0, 0.0), spec="transparent")
#: The default colours of materials, lights, backgrounds and edge lines, as a user writes them.
WHITE = parse_color("white")
BLACK = parse_color("black")
#: A material's default ``color`` (C_d): PyVista's default surface colour (``pv.global_theme.color``),
#: so that an object with every default shows on the default white background.
SURFACE = parse_color("#add8e6")
