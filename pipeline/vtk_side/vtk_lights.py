"""A renderer's own lights (``pyvista.Light`` / ``vtkLight``) as shadepipe lights (docs/lights.md), and back.

How VTK's lights map (vtkOpenGLPolyDataMapper's lighting code, VTK 9.7):

- switched-off lights and lights of intensity 0 give nothing and are skipped;
- colour: VTK lights with ``diffuse colour · intensity`` for both its diffuse and specular
  terms (a light's ambient and specular colours are not used by VTK's shaders), so that is
  what is read; in ``color_space: linear`` the colour is taken as sRGB-encoded, as a
  pipeline file's;
- a headlight sits at the camera, looking at its focal point; camera lights are given in
  VTK's camera-light frame (camera at (0, 0, 1) looking at the origin, scaled by the camera's
  distance): both become ``frame: camera`` lights, re-read every frame;
- scene lights are in world coordinates (through the light's own transform matrix, if any);
- not positional → ``directional`` travelling from the position towards the focal point;
- positional with a cone angle below 90° → ``spot`` (cone angle, exponent; axis from the
  position to the focal point), otherwise ``point``;
- attenuation ``1/(c + l·r + q·r²)`` maps exactly only when a single term is non-zero:
  ``(c, 0, 0)`` → ``none``, ``(0, l, 0)`` → ``inverse``, ``(0, 0, q)`` → ``inverse_square``,
  with the intensity divided by that term. Mixed terms have no shadepipe falloff: an input error.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from pydantic import ValidationError
from vtkmodules.vtkRenderingCore import vtkLight, vtkRenderer

from pipeline.errors import PipelineError, Problem
from pipeline.lights import LIGHT_TYPES, Light
from pipeline.values.colors import Color, parse_color

_FALLOFFS = ("none", "inverse", "inverse_square")  # by the index of VTK's one non-zero attenuation term
#: VTK draws a positional light with a cone angle below this as a spot light, else as a point light.
VTK_SPOT_LIMIT_DEG = 90.0


def renderer_lights(renderer: vtkRenderer) -> list[Light]:
    """The switched-on lights of ``renderer`` as shadepipe lights, in the renderer's order.

    Camera-frame lights are placed for the renderer's current camera (call once per frame).
    Raises :class:`PipelineError` naming ``renderer.lights[i]`` for a light with no shadepipe
    equivalent (mixed attenuation terms, position equal to focal point).
    """
    camera = renderer.GetActiveCamera()
    collection = renderer.GetLights()
    lights, problems = [], []
    for i in range(collection.GetNumberOfItems()):
        light = collection.GetItemAsObject(i)
        if not light.GetSwitch() or light.GetIntensity() == 0.0:
            continue
        try:
            lights.append(_shadepipe_light(light, camera.GetDistance()))
        except ValueError as exc:
            problems.append(Problem("apply_material", f"renderer.lights[{i}]", _message(exc)))
    if problems:
        raise PipelineError(problems)
    return lights


#: Rec. 709 luminance weights of linear RGB: how bright a light's colour is.
LUMINANCE = np.array([0.2126, 0.7152, 0.0722])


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
    """What the composed GLSL depends on (kinds and falloffs); lights with the same layout
    differ only in uniform values, so a change of layout alone needs a new shader."""
    return tuple((light.kind, getattr(light, "falloff", None)) for light in lights)


def _shadepipe_light(light: vtkLight, camera_distance: float) -> Light:
    if light.LightTypeIsHeadlight():
        # at the camera (the view-space origin), looking at the focal point (along −z)
        position, focal_point, frame = np.zeros(3), np.array([0.0, 0.0, -camera_distance]), "camera"
    elif light.LightTypeIsCameraLight():
        # VTK's camera-light frame → view space: translate by (0, 0, −1), scale by the distance
        shift = np.array([0.0, 0.0, 1.0])
        position = camera_distance * (np.asarray(light.GetPosition()) - shift)
        focal_point = camera_distance * (np.asarray(light.GetFocalPoint()) - shift)
        frame = "camera"
    else:
        position = np.asarray(light.GetTransformedPosition())
        focal_point = np.asarray(light.GetTransformedFocalPoint())
        frame = "world"
    axis = focal_point - position
    if not np.any(axis):
        raise ValueError("position equals focal point, so the light has no direction")
    spec: dict = {"color": _color(light.GetDiffuseColor()), "intensity": float(light.GetIntensity()), "frame": frame}
    if not light.GetPositional():
        return LIGHT_TYPES["directional"].model_validate(spec | {"type": "directional", "direction": list(axis)})
    terms = np.asarray(light.GetAttenuationValues(), dtype=np.float64)
    nonzero = np.flatnonzero(terms)
    if len(nonzero) != 1 or terms[nonzero[0]] < 0:
        raise ValueError(
            f"attenuation values {tuple(terms)} have no shadepipe falloff: give exactly one non-zero, positive "
            "term ((1, 0, 0) none, (0, 1, 0) inverse, (0, 0, 1) inverse_square, or a multiple)"
        )
    spec |= {"position": list(position), "falloff": _FALLOFFS[nonzero[0]],
             "intensity": spec["intensity"] / float(terms[nonzero[0]])}
    if light.GetConeAngle() < VTK_SPOT_LIMIT_DEG:
        return LIGHT_TYPES["spot"].model_validate(spec | {
            "type": "spot", "direction": list(axis), "cone_angle": float(light.GetConeAngle()),
            "exponent": float(light.GetExponent()),
        })
    return LIGHT_TYPES["point"].model_validate(spec | {"type": "point"})


@lru_cache(maxsize=256)
def _color(rgb: tuple[float, float, float]) -> Color:
    """A VTK light colour as a shadepipe colour; cached, as lights are read every frame and
    the sRGB decoding costs most of a read."""
    return parse_color(list(rgb))


def _message(exc: ValueError) -> str:
    if isinstance(exc, ValidationError):
        return "; ".join(f"{'.'.join(map(str, e['loc']))}: {e['msg']}" for e in exc.errors())
    return str(exc)


def vtk_light(light: Light, camera_distance: float) -> vtkLight:
    """The VTK light that lights like ``light`` (shadepipe's sRGB-encoded colour, VTK's legacy
    shading): the inverse of the mapping above, so ``renderer_lights`` reads it back. A
    camera-frame point or spot light is placed for a camera ``camera_distance`` from its
    focal point (VTK scales camera-light positions with that distance). VTK has no spot light
    with a cone of 90° or more: such a spot becomes a point light (its exponent is lost)."""
    out = vtkLight()
    out.SetColor(*light.color.encoded)
    out.SetIntensity(light.intensity)
    if light.frame == "camera":
        out.SetLightTypeToCameraLight()
        to_vtk = lambda p: np.asarray(p, dtype=np.float64) / camera_distance + np.array([0.0, 0.0, 1.0])  # noqa: E731
    else:
        out.SetLightTypeToSceneLight()
        to_vtk = lambda p: np.asarray(p, dtype=np.float64)  # noqa: E731
    if light.kind == "directional":
        out.SetPositional(False)
        out.SetPosition(*to_vtk(-np.asarray(light.direction) * camera_distance))
        out.SetFocalPoint(*to_vtk(np.zeros(3)))
        return out
    out.SetPositional(True)
    out.SetPosition(*to_vtk(light.position))
    out.SetAttenuationValues(*np.eye(3)[_FALLOFFS.index(light.falloff)])
    if light.kind == "spot":
        axis = np.asarray(light.direction) / np.linalg.norm(light.direction)
        out.SetFocalPoint(*to_vtk(np.asarray(light.position) + axis * camera_distance))
        out.SetConeAngle(light.cone_angle)
        out.SetExponent(light.exponent)
    else:
        out.SetConeAngle(180.0)  # a positional light with a cone of 90° or more is a point light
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
