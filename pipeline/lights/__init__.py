"""Light types (docs/lights.md), one module each: schema, GLSL of one sample and the key that decides
it, float64 reference, and its VTK light and the way back from one (:mod:`~pipeline.lights.base`
says what each provides). ``vtk_frame`` holds what every VTK light shares, ``vtk_lights`` a
scene's lights as VTK lights and a renderer's read back.

A new type is one module and one line: ``LIGHT_TYPES[MyLight.kind] = MyLight`` (here, or from
outside the package before a file using it is loaded); the schema reads the registry when it
validates.

May import: pipeline.errors, pipeline.values, pipeline.lighting.
"""
from pipeline.lights.base import Light
from pipeline.lights.directional import DirectionalLight
from pipeline.lights.point import PointLight
from pipeline.lights.spot import SpotLight

#: Light classes by the ``type:`` a pipeline file gives.
LIGHT_TYPES: dict[str, type[Light]] = {c.kind: c for c in (DirectionalLight, PointLight, SpotLight)}

__all__ = ["Light", "DirectionalLight", "PointLight", "SpotLight", "LIGHT_TYPES"]
