"""A scene's lights as ``vtkLight``s, and a renderer's ``vtkLight``s (``pyvista.Light`` included) as
shadepipe lights, through each light type's ``to_vtk`` and ``from_vtk`` (how VTK's frames and
colours map: :mod:`pipeline.lights.vtk_frame`; its kinds, attenuation and cones: the types'
``from_vtk``).

A VTK light that shadepipe made (:func:`vtk_light`, :func:`scene_vtk_lights`) keeps the light
it was made from beside it, and reads back as that light while nothing shadepipe set on it has
changed: so an illuminant, blackbody or spectral colour, a name, and a spot's cone of 90° or
more (which VTK draws as a point light) survive the trip. Any other VTK light, or one changed
since (moved, recoloured), is read from VTK: the first light type in
:data:`~pipeline.lights.LIGHT_TYPES` whose ``from_vtk`` takes it, its colour the VTK light's
sRGB colour (the kept colour when only the light's place or kind changed). Switched-off lights and lights of intensity 0 give nothing and are skipped.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydantic import ValidationError
from vtkmodules.vtkRenderingCore import vtkLight, vtkRenderer

from pipeline.errors import PipelineError, Problem
from pipeline.lights import LIGHT_TYPES, Light
from pipeline.lights.vtk_frame import read_vtk_light

#: Rec. 709 luminance weights of linear RGB: how bright a light's colour is.
LUMINANCE = np.array([0.2126, 0.7152, 0.0722])


@dataclass(frozen=True)
class _Made:
    """The light a ``vtkLight`` was made from, the camera distance it was placed for, and what
    was set on the ``vtkLight`` then (:func:`_settings`)."""

    light: Light
    camera_distance: float
    settings: tuple


def vtk_light(light: Light, camera_distance: float) -> vtkLight:
    """``light.to_vtk(camera_distance)``, with ``light`` kept beside it for :func:`renderer_lights`.

    Kept on the ``vtkLight``'s Python object: VTK's wrappers keep an attribute for as long as
    the VTK object lives, even when Python holds no reference to it in between."""
    out = light.to_vtk(camera_distance)
    out._shadepipe_light = _Made(light, camera_distance, _settings(out))
    return out


def scene_vtk_lights(lights: list[Light], camera) -> list[vtkLight]:
    """A scene's lights for VTK (:func:`vtk_light`) under ``camera`` (a :class:`pipeline.scene.camera.Camera`);
    one headlight of intensity 0 when there are none, so that VTK still hands normals to the shaders."""
    distance = float(np.linalg.norm(np.subtract(camera.focal_point, camera.position)))
    out = [vtk_light(light, distance) for light in lights]
    if not out:
        keep_normals = vtkLight()
        keep_normals.SetLightTypeToHeadlight()
        keep_normals.SetIntensity(0.0)
        out.append(keep_normals)
    return out


def renderer_lights(renderer: vtkRenderer) -> list[Light]:
    """The switched-on lights of ``renderer`` as shadepipe lights, in the renderer's order.

    Camera-frame lights are placed for the renderer's current camera (call once per frame).
    Raises :class:`PipelineError` naming ``renderer.lights[i]`` for a light that no light type
    reads (mixed attenuation terms, position equal to focal point, a colour outside 0..1).
    """
    distance = renderer.GetActiveCamera().GetDistance()
    collection = renderer.GetLights()
    lights, problems = [], []
    for i in range(collection.GetNumberOfItems()):
        light = collection.GetItemAsObject(i)
        if not light.GetSwitch() or light.GetIntensity() == 0.0:
            continue
        try:
            lights.append(_light_of(light, distance))
        except ValueError as exc:
            problems.append(Problem("apply_material", f"renderer.lights[{i}]", _message(exc)))
    if problems:
        raise PipelineError(problems)
    return lights


def _light_of(light: vtkLight, camera_distance: float) -> Light:
    """The shadepipe light that lights like ``light`` under a camera ``camera_distance`` from
    its focal point: the kept one (see the module's docstring), else the first light type that
    reads it. Raises ``ValueError`` when none does, with the first type's reason."""
    made: _Made | None = getattr(light, "_shadepipe_light", None)
    settings = _settings(light)
    if made is not None and made.settings == settings:
        return made.light.moved_by_camera(camera_distance / made.camera_distance)
    # moved or turned but not recoloured: the kept colour (an illuminant, a blackbody) stays
    kept_color = made.light.color if made is not None and made.settings[COLOR_SETTING] == settings[COLOR_SETTING] else None
    reading = read_vtk_light(light, camera_distance, kept_color)
    reasons = []
    for light_type in LIGHT_TYPES.values():
        try:
            found = light_type.from_vtk(light, reading)
        except ValueError as exc:  # of this type, with values it cannot express
            reasons.append(exc)
            continue
        if found is not None:
            return found
    raise reasons[0] if reasons else ValueError(f"no light type reads it (types: {', '.join(LIGHT_TYPES)})")


def brightest_first(lights: list[Light]) -> list[Light]:
    """``lights`` with the brightest (intensity × luminance of its linear colour) moved to the
    front, the others in order; of equally bright lights, the first. A key-light model's key
    among a renderer's lights (PyVista's light kit puts its 0.25 headlight first)."""
    if not lights:
        return lights
    power = [light.intensity * float(LUMINANCE @ np.asarray(light.color.linear, dtype=np.float64)) for light in lights]
    k = int(np.argmax(power))  # the first of equal maxima
    return [lights[k], *lights[:k], *lights[k + 1:]]


def lights_layout(lights: list[Light]) -> tuple:
    """What the composed GLSL depends on (each light's :meth:`~pipeline.lights.Light.glsl_key`);
    lights with the same layout differ only in uniform values, so a change of layout alone
    needs a new shader."""
    return tuple(light.glsl_key() for light in lights)


#: Where the diffuse colour sits in :func:`_settings`.
COLOR_SETTING = 2


def _settings(light: vtkLight) -> tuple:
    """What a light type's ``to_vtk`` sets and a user may change later. VTK itself moves a
    headlight to the camera and sets a camera light's transform every frame: those are left out."""
    matrix = light.GetTransformMatrix()
    transform = None if matrix is None or not light.LightTypeIsSceneLight() else tuple(
        matrix.GetElement(i, j) for i in range(4) for j in range(4))
    return (light.GetLightType(), light.GetSwitch(), light.GetDiffuseColor(), light.GetIntensity(), light.GetPositional(),
            light.GetPosition(), light.GetFocalPoint(), light.GetAttenuationValues(), light.GetConeAngle(),
            light.GetExponent(), transform)


def _message(exc: ValueError) -> str:
    if isinstance(exc, ValidationError):
        return "; ".join(f"{'.'.join(map(str, e['loc']))}: {e['msg']}" for e in exc.errors())
    return str(exc)
