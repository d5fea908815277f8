"""Compose the fragment shader of one object from its model and the lights that reach it.

Only what the scene uses is emitted (STYLE.md, after Filament's and three.js's generators):
the model's terms that its parameters make non-zero, one unrolled block per linked light with
only that light type's code (no spot test without a spot light, no falloff for ``none``), no
ambient code when the ambient light is black, and the sRGB encoding only in linear mode.

The result replaces two tags of VTK's polydata fragment template:
``//VTK::Light::Dec`` (kept, our functions follow VTK's light declarations) and
``//VTK::Light::Impl`` (replaced whole, so VTK's own lighting never runs). Values that may
change between frames are ``sp_*`` custom uniforms, declared by VTK itself.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from pipeline.lighting import get_model
from pipeline.lights import Light
from pipeline.shaders.snippets import SRGB_ENCODE_GLSL

# VTK has normalised normalVCVSOutput and flipped it on back faces; one-sided shading undoes
# the flip (SPEC §4: only two_sided shades back faces with −n). A zero normal from a broken
# mesh would normalise to NaN: VTK's normalize(0) is guarded by taking the view axis instead.
_SURFACE_GLSL = """\
  vec3 sp_n = normalVCVSOutput;
  if (!(dot(sp_n, sp_n) > 0.0)) sp_n = vec3(0.0, 0.0, 1.0);
{flip}  vec3 sp_p = vertexVC.xyz;
  vec3 sp_v = cameraParallel == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-sp_p);
"""
_ONE_SIDED_GLSL = "  if (!gl_FrontFacing) sp_n = -sp_n;\n"


@dataclass(frozen=True)
class ComposedShader:
    """GLSL for one object plus the values of its uniforms."""

    declarations: str  # functions, placed after VTK's light declarations
    light_impl: str  # replaces //VTK::Light::Impl
    uniforms: dict = field(default_factory=dict)  # camera-independent sp_* uniform values
    lights: tuple[Light, ...] = ()  # linked lights, in uniform index order

    def view_uniforms(self, view: np.ndarray) -> dict:
        """Camera-dependent uniform values (light positions and directions in view space)."""
        values: dict = {}
        for i, light in enumerate(self.lights):
            values |= light.view_uniforms(i, view)
        return values

    @property
    def source(self) -> str:
        """Both parts, for inspection and tests."""
        return self.declarations + "\n// --- //VTK::Light::Impl ---\n" + self.light_impl


def compose(material, lights: list[Light], ambient_rgb: np.ndarray, two_sided: bool, color_space: str) -> ComposedShader:
    """Compose the shader of an object with ``material``, lit by ``lights`` (already linked).

    ``ambient_rgb`` is the scene's ambient colour × intensity in the shading colour space.
    """
    model = get_model(material.model)
    ambient_on = bool(np.any(ambient_rgb != 0))
    lights = tuple(lights) if model.uses_lights else ()
    decl = model.glsl(material, ambient_on)
    helpers = dict.fromkeys(light.glsl_helpers() for light in lights)
    decl = "".join(helpers) + decl
    uniforms = model.uniforms(material, color_space)
    if ambient_on:
        uniforms["sp_ambient"] = tuple(float(c) for c in ambient_rgb)

    body = [f"  // shadepipe: {model.name}, {len(lights)} light(s), {color_space} colour space\n"]
    if model.uses_lights:
        body.append(_SURFACE_GLSL.format(flip="" if two_sided else _ONE_SIDED_GLSL))
        body.append("  vec3 sp_color = sp_base(sp_n, sp_v);\n")
    else:
        body.append("  vec3 sp_color = sp_base(vec3(0.0), vec3(0.0));\n")
    for i, light in enumerate(lights):
        body.append(f"  // light {i}: {light.kind}{f' {light.name!r}' if light.name else ''}, {light.frame} frame\n")
        body.append("".join("  " + line + "\n" for line in light.glsl(i).splitlines()))
        uniforms |= light.static_uniforms(i, color_space)
    body.append("  sp_color = clamp(sp_color, 0.0, 1.0);\n")
    if color_space == "linear":
        decl += SRGB_ENCODE_GLSL
        body.append("  fragOutput0 = vec4(sp_encode_srgb(sp_color), opacity);\n")
    else:
        body.append("  fragOutput0 = vec4(sp_color, opacity);\n")
    return ComposedShader(declarations=decl, light_impl="".join(body), uniforms=uniforms, lights=lights)
