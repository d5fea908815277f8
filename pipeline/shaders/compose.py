"""Compose the shaders of one object from its model, the lights that reach it, and its interpolation.

Only what the scene uses is emitted (STYLE.md, after Filament's and three.js's generators):
the model's terms that its parameters make non-zero, one unrolled block per linked light with
only that light type's code (no spot test without a spot light, no falloff for ``none``), no
ambient code when the ambient light is black, the sRGB encoding only in linear mode, and only
the varyings the interpolation needs.

Everything is written as one function, ``vec3 sp_shade(n, p, v)`` (view space, unclamped
linear sum), evaluated where the interpolation says (the seeds, "Shading interpolation"):

- ``phong``: per fragment, from interpolated normals and positions.
- ``gouraud``: per vertex, in the vertex shader; the colours are interpolated.
- ``flat``: once per face (its right-handed normal, at its centroid), a ``flat`` varying.

``interpolation_space: screen`` makes the varyings ``noperspective`` (the seeds' depth
distortion); the default is perspective-correct. The fragment shader always ends the same
way: clamp the sum to [0, 1], sRGB-encode (linear mode), write ``fragOutput0``.

Parts go into VTK's polydata templates by shader replacement (replace-first): declarations
after ``//VTK::Light::Dec`` of each stage (the tag kept, so VTK's own declarations stay in
front), the vertex work after ``//VTK::CustomEnd::Impl``, and the fragment work instead of
``//VTK::Light::Impl`` (tag dropped, so VTK's lighting never runs). Values that may change
between frames are ``sp_*`` custom uniforms of the stage that shades, declared by VTK itself.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from pipeline.lighting import get_model
from pipeline.lights import Light
from pipeline.shaders.snippets import SRGB_ENCODE_GLSL

#: The vertex attribute holding each (exploded) face's centroid, for flat shading.
CENTROID_ATTRIBUTE = "sp_centroidMC"

# A zero normal from a broken mesh would normalise to NaN: take the view axis instead.
_SAFE_NORMAL_GLSL = """\
vec3 sp_unit_normal(vec3 n) { return dot(n, n) > 0.0 ? normalize(n) : vec3(0.0, 0.0, 1.0); }
"""
_QUALIFIER = {("gouraud", "perspective"): "smooth", ("gouraud", "screen"): "noperspective",
              ("flat", "perspective"): "flat", ("flat", "screen"): "flat"}


@dataclass(frozen=True)
class ComposedShader:
    """GLSL for one object (by stage and place) plus the values of its uniforms."""

    fragment_dec: str  # after the fragment shader's //VTK::Light::Dec
    fragment_impl: str  # replaces //VTK::Light::Impl
    vertex_dec: str = ""  # after the vertex shader's //VTK::Light::Dec
    vertex_impl: str = ""  # after //VTK::CustomEnd::Impl
    shading_stage: str = "fragment"  # where sp_shade runs, hence which custom uniforms hold the values
    uniforms: dict = field(default_factory=dict)  # camera-independent sp_* values
    lights: tuple[Light, ...] = ()  # linked lights, in uniform index order

    def view_uniforms(self, view: np.ndarray, parallel: bool) -> dict:
        """Camera-dependent values: light positions and directions in view space (and, when
        shading per vertex, whether the projection is parallel: VTK tells only the fragment stage)."""
        values: dict = {"sp_parallel": int(parallel)} if self.shading_stage == "vertex" else {}
        for i, light in enumerate(self.lights):
            values |= light.view_uniforms(i, view)
        return values

    @property
    def source(self) -> str:
        """All parts, labelled, for inspection and tests."""
        parts = [("vertex //VTK::Light::Dec", self.vertex_dec), ("vertex //VTK::CustomEnd::Impl", self.vertex_impl),
                 ("fragment //VTK::Light::Dec", self.fragment_dec), ("fragment //VTK::Light::Impl", self.fragment_impl)]
        return "".join(f"// --- {where} ---\n{text}" for where, text in parts if text)


def _shade_function(model, material, lights: tuple[Light, ...], ambient_on: bool) -> str:
    """``vec3 sp_shade(vec3 sp_n, vec3 sp_p, vec3 sp_v)``: the model's sum over the lights."""
    body = ["vec3 sp_shade(vec3 sp_n, vec3 sp_p, vec3 sp_v) {\n", "  vec3 sp_color = sp_base(sp_n, sp_v);\n"]
    for i, light in enumerate(lights):
        body.append(f"  // light {i}: {light.kind}{f' {light.name!r}' if light.name else ''}, {light.frame} frame\n")
        body.append("".join("  " + line + "\n" for line in light.glsl(i).splitlines()))
    body.append("  return sp_color;\n}\n")
    helpers = "".join(dict.fromkeys(light.glsl_helpers() for light in lights))
    return helpers + model.glsl(material, ambient_on) + "".join(body)


def _output(color_space: str) -> tuple[str, str]:
    """Fragment declarations and statements that turn ``sp_color`` into ``fragOutput0``."""
    if color_space == "linear":
        return SRGB_ENCODE_GLSL, "  fragOutput0 = vec4(sp_encode_srgb(clamp(sp_color, 0.0, 1.0)), opacity);\n"
    return "", "  fragOutput0 = vec4(clamp(sp_color, 0.0, 1.0), opacity);\n"


def compose(
    material,
    lights: list[Light],
    ambient_rgb: np.ndarray,
    two_sided: bool,
    color_space: str,
    interpolation: str = "phong",
    interpolation_space: str = "perspective",
) -> ComposedShader:
    """Compose the shaders of an object with ``material``, lit by ``lights`` (already linked).

    ``ambient_rgb`` is the scene's ambient colour × intensity in the shading colour space.
    """
    model = get_model(material.model)
    ambient_on = bool(np.any(ambient_rgb != 0))
    lights = tuple(lights) if model.uses_lights else ()
    uniforms = model.uniforms(material, color_space)
    if ambient_on and model.uses_lights:
        uniforms["sp_ambient"] = tuple(float(c) for c in ambient_rgb)
    for i, light in enumerate(lights):
        uniforms |= light.static_uniforms(i, color_space)
    out_dec, out_impl = _output(color_space)
    header = f"  // shadepipe: {model.name}, {len(lights)} light(s), {interpolation} ({interpolation_space}), {color_space}\n"

    if not model.uses_lights:  # unlit: no normals, positions or varyings at all
        shade = model.glsl(material, ambient_on)
        return ComposedShader(
            fragment_dec=shade + out_dec,
            fragment_impl=header + "  vec3 sp_color = sp_base(vec3(0.0), vec3(0.0));\n" + out_impl,
            uniforms=uniforms,
        )

    shade = _SAFE_NORMAL_GLSL + _shade_function(model, material, lights, ambient_on)
    if interpolation == "phong":
        return _per_fragment(shade, header, out_dec, out_impl, two_sided, interpolation_space, uniforms, lights)
    return _per_vertex(shade, header, out_dec, out_impl, two_sided, interpolation, interpolation_space, uniforms, lights)


def _per_fragment(shade, header, out_dec, out_impl, two_sided, space, uniforms, lights) -> ComposedShader:
    # VTK has flipped normalVCVSOutput on back faces; one-sided shading undoes that flip (SPEC §4:
    # only two_sided shades back faces with −n).
    flip = "" if two_sided else "  if (!gl_FrontFacing) sp_n = -sp_n;\n"
    if space == "screen":  # VTK's own varyings are perspective-correct: pass screen-space copies
        vertex_dec = "noperspective out vec3 sp_nVC;\nnoperspective out vec3 sp_pVC;\n"
        vertex_impl = "  sp_nVC = normalVCVSOutput;\n  sp_pVC = vertexVCVSOutput.xyz;\n"
        inputs = "noperspective in vec3 sp_nVC;\nnoperspective in vec3 sp_pVC;\n"
        n, p = "gl_FrontFacing ? sp_nVC : -sp_nVC", "sp_pVC"
    else:
        vertex_dec = vertex_impl = inputs = ""
        n, p = "normalVCVSOutput", "vertexVC.xyz"
    impl = (
        header
        + f"  vec3 sp_n = sp_unit_normal({n});\n"
        + flip
        + f"  vec3 sp_p = {p};\n"
        + "  vec3 sp_v = cameraParallel == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-sp_p);\n"
        + "  vec3 sp_color = sp_shade(sp_n, sp_p, sp_v);\n"
        + out_impl
    )
    return ComposedShader(
        fragment_dec=inputs + shade + out_dec, fragment_impl=impl, vertex_dec=vertex_dec, vertex_impl=vertex_impl,
        shading_stage="fragment", uniforms=uniforms, lights=lights,
    )


def _per_vertex(shade, header, out_dec, out_impl, two_sided, interpolation, space, uniforms, lights) -> ComposedShader:
    qualifier = _QUALIFIER[(interpolation, space)]
    varyings = ["sp_front"] + (["sp_back"] if two_sided else [])
    vertex_dec = "".join(f"{qualifier} out vec3 {name};\n" for name in varyings) + shade
    if interpolation == "flat":
        # Exploded faces: every vertex carries its face's normal and centroid (scene.explode_faces).
        vertex_dec = f"in vec3 {CENTROID_ATTRIBUTE};\n" + vertex_dec
        p = f"(MCVCMatrix * vec4({CENTROID_ATTRIBUTE}, 1.0)).xyz"
    else:
        p = "vertexVCVSOutput.xyz"
    vertex_impl = (
        header
        + "  vec3 sp_n = sp_unit_normal(normalVCVSOutput);\n"
        + f"  vec3 sp_p = {p};\n"
        + "  vec3 sp_v = sp_parallel == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-sp_p);\n"
        + "  sp_front = sp_shade(sp_n, sp_p, sp_v);\n"
        + ("  sp_back = sp_shade(-sp_n, sp_p, sp_v);\n" if two_sided else "")
    )
    fragment_dec = "".join(f"{qualifier} in vec3 {name};\n" for name in varyings) + out_dec
    pick = "gl_FrontFacing ? sp_front : sp_back" if two_sided else "sp_front"
    fragment_impl = header + f"  vec3 sp_color = {pick};\n" + out_impl
    return ComposedShader(
        fragment_dec=fragment_dec, fragment_impl=fragment_impl, vertex_dec=vertex_dec, vertex_impl=vertex_impl,
        shading_stage="vertex", uniforms=uniforms, lights=lights,
    )
