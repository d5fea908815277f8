"""Spectra and spectral bands (docs/README.md#spectral), from colour-science's 1 nm data.

A :class:`Spectrum` is 1 nm samples over :data:`GRID` (300–780 nm): an *emission* (an
illuminant, a blackbody, a lamp's ``{spectrum: {wavelengths, values}}``) or a *reflectance* (a
ColorChecker patch, a user's measurement). :class:`Bands` splits the rendered range
(``render.spectral.range``, 380–730 nm unless the file says otherwise) into N equal bands; each band's light, reflectance and observer value is
the average of its 1 nm samples. Shading then works on band values exactly as it works on
R, G, B, three bands at a time (:class:`BandGroup`), and a pixel's value is

    XYZ = Σ_b R_b · Ŝ_b · (x̄, ȳ, z̄)_b,   Ŝ_b = S_b / Σ_b' S_b' · ȳ_b'

(each light's spectrum normalised so that a white reflector lit head-on by intensity 1 gives
Y = 1; CIE 1931 2°, zero below 360 nm), then linear sRGB by the sRGB matrix, no chromatic
adaptation. A lamp with almost no visible power (a UV lamp: luminous efficacy over 300–780
nm below :data:`DARK_EFFICACY` of D65's) cannot be brought to Y = 1; it gets the radiant power
over 300–780 nm of D65 at Y = 1 instead, so intensity 1 is as many watts as daylight's (and a
range that leaves out some of its light leaves out that light).

- A surface colour is a reflectance spectrum's band average, or an RGB colour (or an
  emission's sRGB colour) uplifted by Mallett & Yuksel (2019), colour-science's
  ``RGB_to_sd_Mallett2019``: three basis spectra weighted by linear sRGB, so the uplift is
  linear (one 3×3 matrix per band group, also in the shader) and its colour under D65 is the
  RGB colour again (``tests/test_spectral.py`` measures the round trip).
- A light colour is an emission spectrum normalised as above; any other colour is D65 seen
  through that colour's reflectance, so white light is D65 and every RGB light keeps its
  sRGB colour.

colour-science is imported only when a spectrum or a spectral render is asked for.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property, lru_cache
from typing import Literal

import numpy as np

from pipeline.values.lazy_colour import colour_science

#: The 1 nm wavelengths of the visible range (bands over 380–730 nm by default).
WAVELENGTHS = np.arange(380, 731, dtype=np.float64)
#: The 1 nm wavelengths every spectrum is sampled at: what ``render.spectral.range`` may span
#: (down to 300 nm; up to 780 nm, where D65's data end: band values are relative to D65).
GRID = np.arange(300, 781, dtype=np.float64)
#: Default and bounds of ``render.spectral.range``, nm.
VISIBLE, RANGE_LIMITS = (380, 730), (300, 780)
#: An emission whose luminous efficacy is below this fraction of D65's is normalised by its
#: radiant power, not its luminance (module docstring).
DARK_EFFICACY = 0.01
#: The least share of the observer's luminance sensitivity (Σ ȳ over 300–780 nm) that
#: ``render.spectral.range`` must hold: below it a picture normalised to Y = 1 is noise.
MIN_SEEN = 0.01
#: Band counts accepted by ``render.spectral.bands``.
BAND_RANGE = (3, 96)
OBSERVER = "CIE 1931 2 Degree Standard Observer"
COLORCHECKER = "ColorChecker N Ohta"


def grid_rows(lo: int, hi: int) -> slice:
    """The rows of samples at :data:`GRID` from ``lo`` to ``hi`` nm, both included."""
    return slice(lo - int(GRID[0]), hi - int(GRID[0]) + 1)


@dataclass(frozen=True, eq=False)
class Spectrum:
    """1 nm samples at :data:`WAVELENGTHS` of an emission or a reflectance."""

    kind: Literal["emission", "reflectance"]
    values: np.ndarray  # (481,) float64 at GRID
    label: str = ""

    @property
    def visible(self) -> np.ndarray:
        """The samples at :data:`WAVELENGTHS` (380–730 nm)."""
        return self.values[380 - 300:731 - 300]


def _aligned(sd, beyond: str = "zero") -> np.ndarray:
    """A colour-science distribution at :data:`GRID` (its own interpolator). Inside 380–730 nm
    beyond its data it is constant (colour-science's extrapolation, as before ranges existed);
    outside 380–730 nm beyond its data it is zero (an emission) or constant (``beyond="constant"``)."""
    colour = colour_science()
    values = np.asarray(sd.copy().align(colour.SpectralShape(300, 780, 1)).values, dtype=np.float64)
    if beyond == "zero":
        outside = ((GRID < sd.shape.start) | (GRID > sd.shape.end)) & ((GRID < 380) | (GRID > 730))
        values[outside] = 0.0
    return values


@lru_cache(maxsize=1)
def observer() -> np.ndarray:
    """CIE 1931 2° colour-matching functions at :data:`GRID`, ``(481, 3)`` (zero below 360 nm)."""
    return _aligned(colour_science().MSDS_CMFS[OBSERVER])


def seen_share(lo: int, hi: int) -> float:
    """The share of Σ ȳ (CIE 1931 2°, over :data:`GRID`) that lies from ``lo`` to ``hi`` nm."""
    y = observer()[:, 1]
    return float(y[grid_rows(lo, hi)].sum() / y.sum())


@lru_cache(maxsize=1)
def xyz_to_srgb() -> np.ndarray:
    """The XYZ → linear sRGB matrix (colour-science's, as for blackbody colours)."""
    return np.asarray(colour_science().RGB_COLOURSPACES["sRGB"].matrix_XYZ_to_RGB, dtype=np.float64)


@lru_cache(maxsize=1)
def uplift_basis() -> np.ndarray:
    """Mallett & Yuksel's (2019) sRGB basis spectra at :data:`GRID`, ``(481, 3)`` (constant beyond
    380 and 780 nm: a surface's colour extends into the UV as its violet end)."""
    return _aligned(colour_science().recovery.MSDS_BASIS_FUNCTIONS_sRGB_MALLETT2019, beyond="constant")


def illuminant_names() -> list[str]:
    return list(colour_science().SDS_ILLUMINANTS)


def colorchecker_names() -> list[str]:
    return list(colour_science().SDS_COLOURCHECKERS[COLORCHECKER])


@lru_cache(maxsize=64)
def illuminant(name: str) -> Spectrum:
    """A CIE illuminant from colour-science's ``SDS_ILLUMINANTS``."""
    return Spectrum("emission", _aligned(colour_science().SDS_ILLUMINANTS[name]), name)


@lru_cache(maxsize=64)
def blackbody(kelvin: float) -> Spectrum:
    return Spectrum("emission", _aligned(colour_science().sd_blackbody(kelvin)), f"{kelvin:g} K")


@lru_cache(maxsize=32)
def colorchecker(name: str) -> Spectrum:
    """A patch of the ColorChecker (N Ohta's measurements)."""
    return Spectrum("reflectance", _aligned(colour_science().SDS_COLOURCHECKERS[COLORCHECKER][name], "constant"), name)


def reflectance(wavelengths, values) -> Spectrum:
    """A measured reflectance, linear between its samples, constant beyond its ends."""
    return Spectrum("reflectance", np.interp(GRID, wavelengths, values), "reflectance")


def emission(wavelengths, values) -> Spectrum:
    """A lamp's measured emission, linear between its samples, zero beyond its ends."""
    return Spectrum("emission", np.interp(GRID, wavelengths, values, left=0.0, right=0.0), "spectrum")


def uplift(linear_rgb) -> np.ndarray:
    """1 nm reflectance of linear sRGB colours ``(..., 3)`` → ``(..., 351)`` over 380–730 nm (Mallett 2019)."""
    return np.asarray(linear_rgb, dtype=np.float64) @ uplift_basis()[380 - 300:731 - 300].T


def sd_object(values: np.ndarray):
    """A colour-science ``SpectralDistribution`` of 1 nm samples at :data:`WAVELENGTHS`."""
    return colour_science().SpectralDistribution(dict(zip(WAVELENGTHS, values)))


def _observer_sd():
    colour = colour_science()
    return colour.MSDS_CMFS[OBSERVER].copy().align(colour.SpectralShape(380, 730, 1))


def dark_power(values_grid: np.ndarray) -> float | None:
    """For a dark lamp (luminous efficacy over :data:`GRID` below :data:`DARK_EFFICACY` of
    D65's), its radiant power over :data:`GRID` relative to D65's; None for any other emission
    (it is normalised to Y = 1)."""
    y_bar, d65 = observer()[:, 1], illuminant("D65").values
    power = float(values_grid.sum())
    if power <= 0 or values_grid @ y_bar >= DARK_EFFICACY * power * (d65 @ y_bar) / d65.sum():
        return None
    return power / float(d65.sum())


def emission_srgb(spectrum: Spectrum) -> np.ndarray:
    """The linear sRGB colour of an emission at Y = 1 (colour-science's 1 nm integral over 380–730
    nm); a dark lamp (:func:`dark_power`) at D65's radiant power instead."""
    xyz = colour_science().sd_to_XYZ(sd_object(spectrum.visible), _observer_sd(), method="Integration")
    if xyz[1] <= 0:
        return np.zeros(3)
    relative = dark_power(spectrum.values)
    if relative is None:
        return xyz_to_srgb() @ (xyz / xyz[1])
    y_bar = observer()[380 - 300:731 - 300, 1]
    luminance = spectrum.visible @ y_bar / (relative * (illuminant("D65").visible @ y_bar))
    return xyz_to_srgb() @ (xyz / xyz[1] * luminance)


def reflectance_srgb(spectrum: Spectrum) -> np.ndarray:
    """The linear sRGB colour of a reflectance under D65 (a white reflector: Y = 1), over 380–730 nm."""
    colour = colour_science()
    d65 = sd_object(illuminant("D65").visible)
    xyz = colour.sd_to_XYZ(sd_object(spectrum.visible), _observer_sd(), d65, method="Integration")
    return xyz_to_srgb() @ (xyz / 100.0)


@dataclass(frozen=True)
class Bands:
    """N equal bands over ``lo``–``hi`` nm (380–730 unless ``render.spectral.range`` says
    otherwise); every per-band value is the mean of its 1 nm samples.

    Band values are kept *relative to D65*: a light's value is ``Ŝ_b / D65̂_b`` (both
    normalised to Y = 1) and the conversion weighs each band by ``D65̂_b``, so

        XYZ = Σ_b R_b · (Ŝ_b / D65̂_b) · D65̂_b · (x̄, ȳ, z̄)_b = Σ_b R_b · Ŝ_b · (x̄, ȳ, z̄)_b

    exactly the sum docs/README.md#spectral gives, while white light is 1 in every band (as white is 1 in R, G, B)
    and a colour no light spectrum multiplies (unlit, Gooch's tones) is seen under D65, as in RGB.
    D65 has power everywhere in :data:`GRID` (0.034 at 300 nm), so every band has a D65 value.
    """

    n: int
    lo: int = VISIBLE[0]
    hi: int = VISIBLE[1]

    @property
    def wavelengths(self) -> np.ndarray:
        """The 1 nm wavelengths of the range."""
        return np.arange(self.lo, self.hi + 1, dtype=np.float64)

    def take(self, values_grid: np.ndarray) -> np.ndarray:
        """The rows of samples at :data:`GRID` ``(481, ...)`` that fall in the range."""
        return np.asarray(values_grid)[grid_rows(self.lo, self.hi)]

    @cached_property
    def members(self) -> np.ndarray:
        """The band of each 1 nm sample (``hi`` belongs to the last band)."""
        width = float(self.hi - self.lo)
        return np.minimum(((self.wavelengths - self.lo) * self.n / width).astype(int), self.n - 1)

    @property
    def edges(self) -> np.ndarray:
        return self.lo + (self.hi - self.lo) * np.arange(self.n + 1) / self.n

    @cached_property
    def counts(self) -> np.ndarray:
        """1 nm samples per band."""
        return np.bincount(self.members, minlength=self.n).astype(np.float64)

    def average(self, values_1nm: np.ndarray) -> np.ndarray:
        """Band means of 1 nm samples over the range ``(hi − lo + 1, ...)`` → ``(n, ...)``."""
        v = np.asarray(values_1nm, dtype=np.float64)
        sums = np.zeros((self.n,) + v.shape[1:])
        np.add.at(sums, self.members, v)
        return sums / self.counts.reshape((-1,) + (1,) * (v.ndim - 1))

    @cached_property
    def cmf(self) -> np.ndarray:
        """(x̄, ȳ, z̄) per band, ``(n, 3)``."""
        return self.average(self.take(observer()))

    def normalised(self, spectrum_grid: np.ndarray) -> np.ndarray:
        """Band values of an emission (samples at :data:`GRID`) scaled so that Σ_b Ŝ_b·ȳ_b = 1 (a
        white reflector: Y = 1); a dark lamp to D65's radiant power instead (:func:`dark_power`)."""
        s = self.average(self.take(spectrum_grid))
        relative = dark_power(np.asarray(spectrum_grid))
        if relative is None:
            y = float(s @ self.cmf[:, 1])
            return s / y if y > 0 else np.zeros_like(s)  # no light in the range: black, never NaN
        d65 = self.average(self.take(illuminant("D65").values))
        return s / (relative * float(d65 @ self.cmf[:, 1]))

    @cached_property
    def daylight(self) -> np.ndarray:
        """D65̂_b, D65 normalised to Y = 1."""
        return self.normalised(illuminant("D65").values)

    @cached_property
    def to_srgb(self) -> np.ndarray:
        """Band values → linear sRGB, ``(3, n)``: the sRGB matrix times the observer seen under D65̂."""
        return xyz_to_srgb() @ (self.cmf * self.daylight[:, None]).T

    @cached_property
    def uplift(self) -> np.ndarray:
        """Linear sRGB → band reflectance, ``(n, 3)``."""
        return self.average(self.take(uplift_basis()))

    @property
    def groups(self) -> tuple[BandGroup, ...]:
        """The bands three at a time; the last group is padded with bands that count for nothing."""
        return tuple(BandGroup(self, k) for k in range(-(-self.n // 3)))


@dataclass(frozen=True)
class BandGroup:
    """Three consecutive bands, used in place of R, G, B by the models, the lights and the shader."""

    bands: Bands
    index: int

    def _take(self, per_band: np.ndarray) -> np.ndarray:
        """This group's three rows of a per-band array; padding bands repeat the last band (so
        that a value equal in every band is equal in every group: it can stay a uniform)."""
        rows = np.arange(3 * self.index, 3 * self.index + 3)
        return per_band[np.minimum(rows, self.bands.n - 1)]

    @property
    def to_srgb(self) -> np.ndarray:
        """This group's three bands → linear sRGB, ``(3, 3)``; padding bands count for nothing."""
        m = self._take(self.bands.to_srgb.T).T
        m[:, np.arange(3 * self.index, 3 * self.index + 3) >= self.bands.n] = 0.0
        return m

    @property
    def uplift_matrix(self) -> np.ndarray:
        """Linear sRGB → this group's band values, ``(3, 3)``."""
        return self._take(self.bands.uplift)

    def uplift(self, linear_rgb: np.ndarray) -> np.ndarray:
        """Linear sRGB ``(..., 3)`` → this group's band values ``(..., 3)``."""
        return np.asarray(linear_rgb, dtype=np.float64) @ self.uplift_matrix.T

    def reflectance(self, color) -> np.ndarray:
        """A :class:`~pipeline.values.colors.Color` as a reflectance (an object's colour) in this group's bands."""
        spectrum = color.spectrum
        if spectrum is not None and spectrum.kind == "reflectance":
            return self._take(self.bands.average(self.bands.take(spectrum.values)))
        return self.uplift(np.asarray(color.linear))

    def emission(self, color) -> np.ndarray:
        """A :class:`~pipeline.values.colors.Color` as a light colour in this group's bands, relative to
        D65 (an RGB colour or a reflectance: D65 seen through that colour)."""
        spectrum = color.spectrum
        if spectrum is not None and spectrum.kind == "emission":
            b = self.bands
            return self._take(b.normalised(spectrum.values) / b.daylight)
        return self.reflectance(color)
