"""A material on its own, and the settings the Python API takes beside it, validated as a
pipeline file's ``objects[].material`` and scene settings are, with problems named by the
argument they came from (``apply_material material.shininess: must be >= 0.0, got -1``).

:data:`MATERIAL` is the schema's own material union (one parameter class per model of
:data:`pipeline.lighting.MODELS`, tagged by ``model``), so a material given from Python is
the very object a pipeline file's is. Relative ``file:`` paths in it are resolved against
``base_dir`` (default: the working directory), NumPy values are taken as the numbers they hold.
"""
from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any, Literal

import pydantic
from pydantic import Field, TypeAdapter, field_validator, model_validator

from pipeline.config.filter_steps import FilterStep
from pipeline.config.load import format_path, plain_data, problems_of
from pipeline.config.schema import (
    HEADLIGHT,
    MAX_LIGHTS,
    OUTLINED_MODELS,
    PAPER_KEY_LIGHT,
    AmbientConfig,
    EdgesConfig,
    LightConfig,
    Material,
    bounded,
    light_link_problems,
)
from pipeline.errors import PipelineError, Problem
from pipeline.lighting import MODELS, get_model
from pipeline.lights import Light
from pipeline.values.fields import StrictModel
from pipeline.lighting.fluorescence import reradiation
from pipeline.values.spectra import VISIBLE

#: The material union, as ``objects[].material`` validates it.
MATERIAL: TypeAdapter = TypeAdapter(Material)


def parse_material(value: Any, source: str, path: str = "material", base_dir: Path | None = None) -> Material:
    """``value`` (a pipeline file's ``material:`` mapping, or an already validated material)
    as a material shaded in linear light; :class:`PipelineError` with every problem at
    ``path``.field otherwise."""
    if isinstance(value, tuple(model.Params for model in MODELS.values())):
        return value
    data = plain_data(value, source)
    try:
        material = MATERIAL.validate_python(data, context={"base_dir": base_dir or Path.cwd()})
    except pydantic.ValidationError as exc:
        raise PipelineError(problems_of(exc, data, source, root=Material, at=(path,))) from None
    problems = fluorescence_problems(material, "linear", source, path)
    if problems:
        raise PipelineError(problems)
    return material


def fluorescence_problems(material: Material, color_space: str, source: str, path: str = "material") -> list[Problem]:
    """A fluorescent material shades in linear light, and its emission needs power in the visible
    range the Python API renders (a pipeline file checks against its own ``render.spectral``)."""
    fl = getattr(material, "fluorescence", None)
    if fl is None:
        return []
    if color_space != "linear":
        return [Problem(source, f"{path}.fluorescence", "shades in linear light: it needs color_space 'linear'")]
    try:
        reradiation(fl, *VISIBLE)
    except ValueError as exc:
        return [Problem(source, f"{path}.fluorescence", str(exc))]
    return []


class MaterialSettings(StrictModel):
    """What :func:`pipeline.apply_material` and :func:`pipeline.add_mesh` take beside the actor
    and the mesh, each field as a pipeline file writes it (``color_space`` is its
    ``render.color_space``; ``lights`` None: the file's default)."""

    color_space: Literal["linear", "display"] = "linear"
    ambient: AmbientConfig = AmbientConfig()
    lights: list[LightConfig] | None = None
    filters: list[FilterStep] = Field(default_factory=list)
    two_sided: bool = True
    material: Material
    edges: EdgesConfig = EdgesConfig()

    @field_validator("lights", mode="before")
    @classmethod
    def _bounded(cls, value):
        return bounded(value, "lights", MAX_LIGHTS)

    @model_validator(mode="before")
    @classmethod
    def _illustration_edges(cls, value):
        """Outlined models (gooch, gooch_metal) draw silhouettes and creases unless ``edges`` says
        otherwise, as a pipeline file's objects do (a material given validated included)."""
        if isinstance(value, dict) and isinstance(value.get("edges", {}), dict):
            material = value.get("material")
            model = material.get("model") if isinstance(material, dict) else getattr(material, "model", None)
            if model in OUTLINED_MODELS:
                value = {**value, "edges": {"silhouette": True, "crease": True, **value.get("edges", {})}}
        return value

    def object_lights(self) -> list[Light]:
        """The lights given, else a pipeline file's default: one camera-frame headlight, or for a
        key-light model (gooch, gooch_metal) the paper's key light."""
        if self.lights is not None:
            return list(self.lights)
        return [PAPER_KEY_LIGHT if get_model(self.material.model).lights == "key" else HEADLIGHT]


def parse_settings(source: str, given: Mapping[str, Any], base_dir: Path | None = None) -> MaterialSettings:
    """The fields of :class:`MaterialSettings` a caller was given, ``material`` among them,
    validated together; :class:`PipelineError` with every problem, each at its argument's name
    (``material.shininess``, ``lights[1].name``)."""
    data = plain_data(dict(given), source)
    links = [Problem(source, format_path(path), message) for path, message in light_link_problems(data)]
    try:
        settings = MaterialSettings.model_validate(data, context={"base_dir": base_dir or Path.cwd()})
    except pydantic.ValidationError as exc:
        raise PipelineError(problems_of(exc, data, source, root=MaterialSettings) + links) from None
    problems = links + fluorescence_problems(settings.material, settings.color_space, source)
    if problems:
        raise PipelineError(problems)
    return settings
