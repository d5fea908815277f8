"""Reflectance lobes (docs/cli.md#lobe): a material's float64 ``R`` for one light of ``E = 1``.

The lobe is taken in the surface's own frame: ``n = z``, the light in the plane of incidence
(the x-z plane) at ``l = (sin θi, 0, cos θi)``, the viewer at ``v = (−sin θo, 0, cos θo)``
for θo in −90…90° (the mirror direction is θo = θi), or anywhere on the hemisphere for the
3D lobe. ``R`` is the model's own reference (``reference_base`` + ``reference_light``, as the
reference renderer sums them) with these choices, which :func:`assumptions` reports:

- no ambient light: ``R`` is what the light alone gives (unlit's ``R = C_d`` is its whole
  reflectance and is kept);
- a colour by data takes its colormap's mid-range entry (⌊N/2⌋ of N) as ``C_d``;
- a tangent (anisotropic) or axis (gooch_metal) given as a vector is used as it is, in the
  lobe's frame; one from the mesh (``u``, ``v``, ``curvature``) is taken as ``x``, the plane
  of incidence's axis;
- a fluorescent material's re-radiated light is that of white light (RGB 1, 1, 1) through its
  reduced 3×3 matrix, as an RGB render adds it: ``k_d · max(n·l, 0) · M · (1, 1, 1)``.

All values are linear RGB.
"""
from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from pipeline.config.material import parse_material
from pipeline.errors import PipelineError, Problem, short
from pipeline.lighting import get_model
from pipeline.lighting.evaluate import evaluate, surface_record
from pipeline.lighting.shading_point import LightSample
from pipeline.values.colormap import ColorMap, map_scalars
from pipeline.values.fields import StrictModel
from pipeline.lighting.fluorescence import reduced

NORMAL = np.array([0.0, 0.0, 1.0])
#: The tangent when the material's comes from a mesh: the plane of incidence's axis.
PLANE_AXIS = np.array([1.0, 0.0, 0.0])
COLOR_SPACE = "linear"
_SOURCE = "lobe"


def material_params(material: Mapping | StrictModel) -> StrictModel:
    """A validated material: as given when already one (``config.objects[i].material``), else
    a pipeline file's ``material:`` mapping validated, problems named ``lobe material.…``."""
    return parse_material(material, _SOURCE)


def diffuse_rgb(params: StrictModel) -> np.ndarray:
    """The linear ``C_d`` the lobe uses: the material's colour, or its colormap's mid-range entry."""
    color = get_model(params.model).diffuse_color(params)
    if isinstance(color, ColorMap):
        return map_scalars(color, np.array([0.5]), (0.0, 1.0), COLOR_SPACE)[0]
    return color.values(COLOR_SPACE)


def tangent_vector(params: StrictModel) -> np.ndarray:
    """The tangent the lobe uses: the material's vector (the shading point makes it unit), else
    :data:`PLANE_AXIS`."""
    field = get_model(params.model).tangent(params)
    return np.asarray(field.vector, dtype=np.float64) if field.kind == "vector" else PLANE_AXIS


def assumptions(params: StrictModel) -> list[str]:
    """What the lobe of ``params`` assumes beyond the material itself, one sentence each."""
    model = get_model(params.model)
    needs = model.needs(params)
    notes = []
    if "sp_ambient" in model.shader(params, COLOR_SPACE, ambient_on=True).reads:
        notes.append("ambient light is left out: R is what one light of E = 1 gives")
    color = model.diffuse_color(params) if "color" in needs else None
    if isinstance(color, ColorMap):
        rgb = ", ".join(f"{c:.4g}" for c in diffuse_rgb(params))
        notes.append(f"C_d is the {color.cmap} colormap's mid-range colour (linear {rgb}): the object's colour follows its data")
    if "tangent" in needs and model.tangent(params).kind != "vector":
        notes.append("the tangent is x, the plane of incidence's axis: the material's comes from a mesh")
    if getattr(params, "fluorescence", None) is not None:
        notes.append(f"fluorescence adds white light's re-radiation through the {params.fluorescence.reduction} "
                     "reduced 3x3 matrix, as an RGB render does (render spectrally for a lamp's own spectrum)")
    return notes


def reflectance(params: StrictModel, l: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``R`` ``(N, 3)`` of a validated material with ``n = z``, light direction ``l`` ``(3,)`` of
    ``E = 1`` and viewer directions ``v`` ``(N, 3)`` (unit vectors)."""
    model = get_model(params.model)
    needs = model.needs(params)
    v = np.asarray(v, dtype=np.float64)
    rows = lambda a: np.broadcast_to(a, v.shape).copy()
    s = surface_record(model, params, rows(NORMAL), np.zeros_like(v), v, rows(diffuse_rgb(params)) if "color" in needs else None,
                       rows(tangent_vector(params)) if "tangent" in needs else None)
    # no ambient: only unlit's C_d remains of the base
    result = evaluate(model, params, s, [LightSample(rows(l), np.ones_like(v))], COLOR_SPACE, np.zeros(3))
    fluorescence = getattr(params, "fluorescence", None)
    if fluorescence is not None:  # diffuse: the same for every viewer
        result = result + params.diffuse * max(float(l @ NORMAL), 0.0) * (reduced(fluorescence) @ np.ones(3))
    return np.broadcast_to(result, v.shape).copy()


def plane_direction(theta_deg: np.ndarray) -> np.ndarray:
    """Unit ``(sin θ, 0, cos θ)`` ``(N, 3)``; exactly ``n·v = 0`` at ±90° (float64's cos 90° is
    6e-17, which would count a grazing direction as above the surface)."""
    theta = np.asarray(theta_deg, dtype=np.float64)
    rad = np.radians(theta)
    return np.stack([np.sin(rad), np.zeros_like(rad), np.where(np.abs(theta) == 90, 0.0, np.cos(rad))], axis=-1)


def check_incident(incident_deg: float) -> float:
    """``incident_deg`` as a float, or :class:`PipelineError` unless 0 <= θi < 90."""
    try:
        value = float(incident_deg)
    except (TypeError, ValueError):
        value = float("nan")
    if not 0 <= value < 90:
        raise PipelineError([Problem(_SOURCE, "incident_deg", f"expected degrees in [0, 90), got {short(incident_deg)}")])
    return value


def lobe(material: Mapping | StrictModel, incident_deg: float, theta_out_deg) -> np.ndarray:
    """``R(θo)`` ``(N, 3)`` in the plane of incidence for light at ``incident_deg`` (0 <= θi < 90)
    and viewer angles ``theta_out_deg`` in [−90, 90] (positive: the mirror side)."""
    params = material_params(material)
    incident = check_incident(incident_deg)
    theta = np.atleast_1d(np.asarray(theta_out_deg, dtype=np.float64))
    if theta.ndim != 1 or not np.all(np.abs(theta) <= 90):
        raise PipelineError([Problem(_SOURCE, "theta_out_deg", "expected a sequence of degrees in [-90, 90]")])
    return reflectance(params, plane_direction(incident), plane_direction(-theta))


def hemisphere(material: Mapping | StrictModel, incident_deg: float, step_deg: float = 2.0):
    """The 3D lobe's samples: unit viewer directions ``(M, 3)`` on the hemisphere (the pole,
    then rings every ``step_deg`` of θ down to 90°, each of ``360/step_deg`` directions from
    φ = 0 at +x), the triangles ``(F, 3)`` joining them, and ``R`` ``(M, 3)`` there."""
    params = material_params(material)
    l = plane_direction(check_incident(incident_deg))
    rings, count = round(90 / step_deg), round(360 / step_deg)
    theta = np.repeat(np.arange(1, rings + 1) * (90 / rings), count)
    phi = np.radians(np.tile(np.arange(count) * (360 / count), rings))
    sin, _, cos = plane_direction(theta).T
    directions = np.vstack([NORMAL, np.stack([sin * np.cos(phi), sin * np.sin(phi), cos], axis=1)])
    return directions, _hemisphere_faces(rings, count), reflectance(params, l, directions)


def _hemisphere_faces(rings: int, count: int) -> np.ndarray:
    """Triangles of the pole (point 0) and ``rings`` rings of ``count`` points (ring k from 1 + k·count)."""
    j = np.arange(count)
    nxt = (j + 1) % count
    faces = [np.stack([np.zeros(count, int), 1 + j, 1 + nxt], axis=1)]
    for k in range(rings - 1):
        a, b = 1 + k * count + j, 1 + k * count + nxt
        c, d = b + count, a + count
        faces += [np.stack([a, d, c], axis=1), np.stack([a, c, b], axis=1)]
    return np.vstack(faces)
