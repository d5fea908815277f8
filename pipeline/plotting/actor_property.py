"""The actor's own property as its material's defaults. Every field a material leaves out that
its model has comes from the actor's ``vtkProperty`` when the user set it there (PyVista's
``color=``, ``ambient=``, ``specular=``, ``specular_power=``, ... or ``actor.prop``): a value away
from PyVista's defaults (its theme's colour, ambient 0, diffuse 1, specular 0; the specular
power and colour count while the specular is above 0); a value at PyVista's default leaves the
model's default, so a plain ``add_mesh(mesh)`` actor shades as a pipeline file would. It is read
again before every render, so ``actor.prop.color = "red"`` recolours the next frame; the keys a
material gives win. An ambient coefficient taken from the property has VTK's meaning
(``k_a · C_d`` with no ambient light: a white ambient light of intensity 1 unless ``ambient=``
gives one). A metal material (``metal: true``) takes no specular colour from it, and an actor
with its own texture no colour (the texture is ``C_d``). PyVista's ``ambient=`` cannot be
passed through :func:`pipeline.add_mesh` (its own ``ambient`` is the scene's ambient light): set
``actor.prop.ambient``. A ``pbr=True`` actor is an error: its metallic and roughness have no
field in these models, so nothing would honour them.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any, Callable

import numpy as np
import pyvista as pv
from vtkmodules.vtkRenderingCore import vtkActor, vtkProperty

from pipeline.config.material import MaterialSettings, parse_settings
from pipeline.errors import PipelineError
from pipeline.lighting import MODELS
from pipeline.plotting.arguments import SOURCE
from pipeline.values.colors import parse_color

#: PyVista's property name → the material field it gives.
PROPERTY_FIELDS: dict[str, str] = {
    "color": "color",
    "ambient": "ambient",
    "diffuse": "diffuse",
    "specular": "specular",
    "specular_power": "shininess",
    "specular_color": "specular_color",
}

#: When the user set each property, in words and as a test of the property's values (else it is
#: PyVista's default, and the model's default stands).
SET_WHEN: dict[str, tuple[str, Callable[[dict], bool]]] = {
    "color": ("it is not the theme's colour",
              lambda v: not np.allclose(v["color"], pv.global_theme.color.float_rgb, atol=1e-6)),
    "ambient": ("above 0", lambda v: v["ambient"] > 0),
    "diffuse": ("not 1", lambda v: v["diffuse"] != 1.0),
    "specular": ("above 0", lambda v: v["specular"] > 0),
    "specular_power": ("specular is above 0", lambda v: v["specular"] > 0),
    "specular_color": ("specular is above 0", lambda v: v["specular"] > 0),
}

#: The scene ambient light under an ambient coefficient taken from the property when no
#: ``ambient=`` light is given: VTK's meaning, an ambient term ``k_a · C_d`` without a light.
VTK_AMBIENT = {"color": "white", "intensity": 1.0}


def property_values(prop: vtkProperty) -> dict[str, Any]:
    """The property's values, by PyVista's names, as a pipeline file writes them (colours
    sRGB-encoded ``[r, g, b]``, as VTK holds them)."""
    return {
        "color": list(prop.GetDiffuseColor()),
        "ambient": prop.GetAmbient(),
        "diffuse": prop.GetDiffuse(),
        "specular": prop.GetSpecular(),
        "specular_power": prop.GetSpecularPower(),
        "specular_color": list(prop.GetSpecularColor()),
    }


def taken_names(material: Any, skip: frozenset[str] = frozenset()) -> tuple[str, ...]:
    """The property names whose fields ``material`` leaves out and its model has: a dict naming
    a known model leaves out the keys it lacks, a validated material those it was not given."""
    if isinstance(material, dict):
        model, given = material.get("model"), set(material)
    else:
        model, given = getattr(material, "model", None), set(getattr(material, "model_fields_set", ()))
    if model not in MODELS:
        return ()
    fields = MODELS[model].Params.model_fields
    metal = material.get("metal") if isinstance(material, dict) else getattr(material, "metal", False)
    if metal is True:  # C_s is C_d: no specular colour of the property's
        skip |= {"specular_color"}
    return tuple(name for name, field in PROPERTY_FIELDS.items() if field in fields and field not in given and name not in skip)


def with_property(material: Any, names: tuple[str, ...], values: dict[str, Any]) -> Any:
    """``material`` (a dict or a validated material) with the fields of ``names`` from the
    property ``values``; the material's own win."""
    taken = {PROPERTY_FIELDS[name]: values[name] for name in names}
    if isinstance(material, dict):
        return {**taken, **material}
    return material.model_copy(update={k: parse_color(v) if isinstance(v, list) else v for k, v in taken.items()})


def renamed(exc: PipelineError, names: tuple[str, ...]) -> PipelineError:
    """``exc`` with a problem at a field taken from the property named by that property."""
    by_field = {f"material.{PROPERTY_FIELDS[name]}": name for name in names}
    return PipelineError([replace(p, path=f"actor.prop.{by_field[p.path]}") if p.path in by_field else p
                          for p in exc.problems])


@dataclass
class PropertyDefaults:
    """The settings of an actor's material with the fields it leaves out (``names``, PyVista's)
    read from the actor's property: now, and again whenever those values change."""

    actor: vtkActor
    given: dict
    names: tuple[str, ...]
    values: dict = field(default_factory=dict)  # the property's values the last settings read

    def settings(self) -> MaterialSettings:
        now = property_values(self.actor.GetProperty())
        self.values = {name: now[name] for name in self.names}
        taken = tuple(name for name in self.names if SET_WHEN[name][1](now))
        given = dict(self.given)
        if taken:
            given["material"] = with_property(given["material"], taken, self.values)
        if "ambient" in taken and "ambient" not in self.given:
            given["ambient"] = VTK_AMBIENT
        try:
            return parse_settings(SOURCE, given)
        except PipelineError as exc:
            raise renamed(exc, self.names) from None

    def changed(self) -> bool:
        now = property_values(self.actor.GetProperty())
        return any(now[name] != self.values[name] for name in self.names)
