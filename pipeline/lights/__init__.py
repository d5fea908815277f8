"""Light types (docs/lights.md), one module each: schema, GLSL of one sample, float64 reference.

May import: pipeline.errors, pipeline.values, pipeline.lighting.
"""
from pipeline.lights.base import Light
from pipeline.lights.directional import DirectionalLight
from pipeline.lights.point import PointLight
from pipeline.lights.spot import SpotLight

#: Light classes by the ``type:`` a pipeline file gives.
LIGHT_TYPES: dict[str, type[Light]] = {c.kind: c for c in (DirectionalLight, PointLight, SpotLight)}

__all__ = ["Light", "DirectionalLight", "PointLight", "SpotLight", "LIGHT_TYPES"]
