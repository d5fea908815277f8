"""The material fields of surface detail, one mixin every model that reads ``C_d`` takes: one
optional field per registered kind (:data:`pipeline.detail.registry.SURFACE_INPUTS`), with its
schema and description. Image files are read and checked at load time, so a missing or broken
file is an error at its field."""
from __future__ import annotations

from itertools import combinations

from pydantic import Field, create_model, model_validator

from pipeline.detail.registry import SURFACE_INPUTS
from pipeline.values.fields import StrictModel


class _DetailRules(StrictModel):
    """The rules between the fields: each kind's defaults, and one input replacing each member of the record."""

    @model_validator(mode="before")
    @classmethod
    def _kind_defaults(cls, value):
        if isinstance(value, dict):
            for kind in SURFACE_INPUTS:
                value = kind.material_defaults(value, cls.model_fields)
        return value

    @model_validator(mode="after")
    def _one_replacing_each(self):
        given = [kind for kind in SURFACE_INPUTS if getattr(self, kind.field) is not None]
        for a, b in combinations(given, 2):
            if a.replaces & b.replaces:
                raise ValueError(f"give {a.field} or {b.field}, not both")
        return self


SurfaceDetail = create_model(
    "SurfaceDetail", __base__=_DetailRules, __module__=__name__,
    __doc__="The material fields that fill the shading point before any light (the surface stage).",
    **{kind.field: (kind.Config | None, Field(None, description=kind.description)) for kind in SURFACE_INPUTS},
)
