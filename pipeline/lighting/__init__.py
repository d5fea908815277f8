"""Lighting models, one module each (parameters + GLSL + float64 reference), by ``model:`` name,
with the records they read (:mod:`~pipeline.lighting.shading_point`), the contract they keep
(:mod:`~pipeline.lighting.base`) and the one float64 loop that evaluates them
(:mod:`~pipeline.lighting.evaluate`).

May import: pipeline.errors, pipeline.files, pipeline.values, pipeline.detail.
"""
from __future__ import annotations

from pipeline.errors import short
from pipeline.lighting.anisotropic import Anisotropic
from pipeline.lighting.base import LightingModel
from pipeline.lighting.blinn_phong import BlinnPhong
from pipeline.lighting.gooch import Gooch
from pipeline.lighting.gooch_metal import GoochMetal
from pipeline.lighting.lambert import Lambert
from pipeline.lighting.measured import Measured
from pipeline.lighting.phong import Phong
from pipeline.lighting.unlit import Unlit

#: The models, by the name a pipeline file gives in ``material.model``.
MODELS: dict[str, LightingModel] = {
    m.name: m for m in (Lambert(), Phong(), BlinnPhong(), Gooch(), GoochMetal(), Anisotropic(), Measured(), Unlit())
}


def get_model(name: str) -> LightingModel:
    """The registered model called ``name``; ``ValueError`` listing the choices otherwise."""
    try:
        return MODELS[name]
    except KeyError:
        raise ValueError(f"unknown model {short(name)}; choose from {', '.join(MODELS)}") from None
