"""Every unit of a known kind is in its registry, so nothing written is silently left out.

A lighting model, a light type, a surface input, a filter step and a verb are each one module
plus one registry line (README, "Architecture"); a unit whose line is missing would be code no
pipeline file can reach. Found by walking the package's modules, not by a list kept here.
"""
from __future__ import annotations

import importlib
import inspect
import pkgutil

import pytest

import filters
import pipeline.detail
import pipeline.lighting
import pipeline.lights
from pipeline.config.filter_steps import FILTERS, FilterStep
from pipeline.detail.kind import SurfaceInput
from pipeline.detail.registry import SURFACE_INPUTS
from pipeline.lighting import MODELS
from pipeline.lighting.base import LightingModel
from pipeline.lights import LIGHT_TYPES, Light


def defined_in(package, base: type) -> list[type]:
    """The concrete subclasses of ``base`` defined in ``package``'s modules (not imported there)."""
    found = []
    for info in pkgutil.iter_modules(package.__path__):
        module = importlib.import_module(f"{package.__name__}.{info.name}")
        for _, cls in inspect.getmembers(module, inspect.isclass):
            if cls.__module__ == module.__name__ and issubclass(cls, base) and cls is not base and not inspect.isabstract(cls):
                found.append(cls)
    return found


def test_every_lighting_model_is_registered():
    registered = {type(model) for model in MODELS.values()}
    # intermediate bases (specular's shared code) are abstract or registered through a subclass
    concrete = [cls for cls in defined_in(pipeline.lighting, LightingModel) if getattr(cls, "name", None)]
    assert concrete and not [cls.__name__ for cls in concrete if cls not in registered]


def test_every_light_type_is_registered():
    types = defined_in(pipeline.lights, Light)
    assert types and not [cls.__name__ for cls in types if LIGHT_TYPES.get(getattr(cls, "kind", None)) is not cls]


def test_every_surface_input_is_registered():
    kinds = defined_in(pipeline.detail, SurfaceInput)
    assert kinds and not [cls.__name__ for cls in kinds if cls not in SURFACE_INPUTS]


@pytest.mark.parametrize("name", sorted(FILTERS))
def test_every_filter_step_runs_a_filter_of_the_filters_package_and_has_its_field(name):
    kind = FILTERS[name]
    assert kind.run.__module__.split(".")[0] == filters.__name__
    assert name in FilterStep.model_fields
