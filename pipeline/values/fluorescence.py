"""Fluorescence (docs/README.md#fluorescence): the material field ``material.fluorescence``.

``material.fluorescence: {absorption, emission, quantum_yield}`` re-radiates absorbed light at
longer wavelengths (Kasha's rule: the emission's shape does not depend on what excited it):

    D(λo, λi) = q · a(λi) · ê(λo)   for λo > λi (Stokes: never to shorter wavelengths), else 0,
    ê = e / Σ e   over the rendered range at 1 nm,

(and the emission's maximum must lie above the absorption's: an input error otherwise), so a
surface lit by ``E(λ)`` re-radiates ``F(λo) = Σ_λi D(λo, λi) · E(λi)`` (1 nm sums), diffusely:
``k_d · max(n·l, 0) · F`` per light, beside the ``k_d · C_d · E`` it reflects. Energy is
conserved: ``Σ F = q · Σ a·E ≤ Σ a·E``, and ``k_d·C_d(λ) + a(λ) ≤ 1`` is checked (absorbed
light is not also reflected).

The matrices this field is shaded through (the bands' D, the RGB reductions) are
:mod:`pipeline.lighting.fluorescence`.
"""
from __future__ import annotations

from typing import Annotated, Literal

import numpy as np
from pydantic import Field, PlainSerializer, PlainValidator, WithJsonSchema, model_validator

from pipeline.values import spectra
from pipeline.values.colors import Color, sampled_spectrum
from pipeline.values.fields import StrictModel
from pipeline.values.spectra import GRID, RANGE_LIMITS, Spectrum

#: Slack of the ``k_d·C_d + a ≤ 1`` check: Mallett's basis sums to 1 within 1e-5 (measured).
CONSERVATION_SLACK = 1e-4


def _spectrum_field(kind: str, top: float | None):
    def parse(value) -> Spectrum:
        if isinstance(value, Spectrum):
            return value
        wavelengths, values = sampled_spectrum(value, kind, RANGE_LIMITS, top)
        sampled = np.interp(GRID, wavelengths, values, left=0.0, right=0.0)
        if not np.any(sampled > 0):
            raise ValueError(f"{kind} is zero everywhere between {RANGE_LIMITS[0]} and {RANGE_LIMITS[1]} nm")
        return Spectrum("reflectance" if top is not None else "emission", sampled, kind)

    values = {"type": "number", "minimum": 0} | ({"maximum": top} if top is not None else {})
    schema = {"type": "object", "additionalProperties": False, "required": ["wavelengths", "values"],
              "description": f"{kind} spectrum, linear between its samples and zero beyond them (300–780 nm)",
              "properties": {"wavelengths": {"type": "array", "items": {"type": "number"}, "minItems": 2},
                             "values": {"type": "array", "items": values, "minItems": 2}}}
    def dump(spectrum: Spectrum) -> dict:  # its 1 nm samples: parses back to the same spectrum
        return {"wavelengths": GRID.tolist(), "values": spectrum.values.tolist()}

    return Annotated[Spectrum, PlainValidator(parse), PlainSerializer(dump), WithJsonSchema(schema)]


class FluorescenceParams(StrictModel):
    """``material.fluorescence``: what the surface absorbs and re-emits at longer wavelengths."""

    absorption: _spectrum_field("absorption", 1.0) = Field(description="a(λ), the fraction absorbed, 0..1")
    emission: _spectrum_field("emission", None) = Field(
        description="e(λ), the shape of the re-emitted light (normalised to sum 1 over the rendered range)")
    quantum_yield: float = Field(ge=0, le=1, allow_inf_nan=False, description="q, the fraction of absorbed power re-emitted")
    reduction: Literal["non_orthogonal", "naive"] = Field(
        "non_orthogonal", description="RGB renders: the 3×3 reduced matrix's upsampling basis (naive: for comparison)")

    @model_validator(mode="after")
    def _stokes_shift(self):
        """The emission band lies to the red of the absorption band (its maximum at a longer wavelength)."""
        absorbed, emitted = GRID[np.argmax(self.absorption.values)], GRID[np.argmax(self.emission.values)]
        if emitted <= absorbed:
            raise ValueError(f"the emission peaks at {emitted:g} nm, not above the absorption's peak at {absorbed:g} nm: "
                             "fluorescence re-emits at longer wavelengths (a Stokes shift)")
        return self


class Fluorescent(StrictModel):
    """Mixin of the parameters of every model with a diffuse term: the optional ``fluorescence``."""

    fluorescence: FluorescenceParams | None = Field(
        None, description="re-radiation to longer wavelengths, added to the diffuse term (README.md#fluorescence)")

    @model_validator(mode="after")
    def _absorbed_is_not_reflected(self):
        if self.fluorescence is None:
            return self
        if not isinstance(self.color, Color):
            raise ValueError("fluorescence needs a single material colour, not a colormap")
        excess = self.diffuse * reflectance_1nm(self.color) + self.fluorescence.absorption.values - 1.0
        if excess.max() > CONSERVATION_SLACK:
            at = int(np.argmax(excess))
            raise ValueError(f"fluorescence: diffuse·color + absorption is {excess[at] + 1:.3g} at {GRID[at]:g} nm; it must be <= 1 "
                             "(absorbed light is not also reflected): lower the colour or the absorption there")
        return self


def reflectance_1nm(color: Color) -> np.ndarray:
    """A surface colour's reflectance at :data:`~pipeline.values.spectra.GRID`: its spectrum, or
    its linear RGB uplifted (Mallett 2019)."""
    if color.spectrum is not None and color.spectrum.kind == "reflectance":
        return color.spectrum.values
    return spectra.uplift_basis() @ np.asarray(color.linear)
