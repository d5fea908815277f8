"""Lighting models, one module each (parameters + GLSL + float64 reference), by ``model:`` name."""
from __future__ import annotations

from pipeline.errors import short
from pipeline.lighting.base import LightingModel
from pipeline.lighting.blinn_phong import BlinnPhong
from pipeline.lighting.lambert import Lambert
from pipeline.lighting.phong import Phong
from pipeline.lighting.unlit import Unlit

#: The implemented models, by the name a pipeline file gives in ``material.model``.
MODELS: dict[str, LightingModel] = {m.name: m for m in (Lambert(), Phong(), BlinnPhong(), Unlit())}
#: Names SPEC §4 lists whose implementation has not landed yet; the schema rejects them clearly.
PLANNED_MODELS = ("gooch", "gooch_metal", "anisotropic", "measured")


def get_model(name: str) -> LightingModel:
    """The registered model called ``name``; ``ValueError`` listing the choices otherwise."""
    try:
        return MODELS[name]
    except KeyError:
        if name in PLANNED_MODELS:
            raise ValueError(f"model {short(name)} is not implemented yet; available: {', '.join(MODELS)}") from None
        raise ValueError(f"unknown model {short(name)}; choose from {', '.join(MODELS)}") from None
