"""Compose the shaders of one object from its model, the lights that reach it, and its interpolation.

Only what the scene uses is emitted (after Filament's and three.js's generators):
the model's terms that its parameters make non-zero, the surface members it declares
(:mod:`pipeline.lighting.shading_point`), one sample function per light it is handed with only that
light type's code (no spot test without a spot light, no falloff for ``none``), no ambient
code when the ambient light is black, the sRGB encoding only in linear mode, and only the
varyings, vertex attributes and tables the interpolation and the model need.

The composer owns the loop over lights and every line around the model's and lights' own
units (:class:`~pipeline.lighting.base.ModelShader`, the contract): ``vec3 sp_shade(sp_ShadingPoint
s)`` is the model's ``sp_base(s)`` plus ``sp_light(s, sp_sample_i(s.p))`` for each light handed
to it (every linked light, or the key light alone, as the model declares). A model whose light
adds ``E · Σ colour · weight`` (lambert, phong, blinn_phong: ``terms``) is summed as VTK sums
its own lights: ``Σ E · weight`` per term, times the colour once. The helpers of
:data:`~pipeline.lighting.base.COMPOSER_NAMES` are emitted only when a unit reads them. The
sum is evaluated where the interpolation says (Gouraud 1971, Phong 1975):

- ``phong``: per fragment, from interpolated normals and positions.
- ``gouraud``: per vertex, in the vertex shader; the colours are interpolated.
- ``flat``: once per face (its right-handed normal, at its centroid), a ``flat`` varying.

The surface stage (:mod:`pipeline.detail`: a texture as ``C_d``) fills the record between the
geometry and the model, in :class:`~pipeline.shaders.stages.StageCode`.

``interpolation_space: screen`` makes the varyings ``noperspective`` (screen-space
distortion, docs/README.md#textures); the default is perspective-correct. The fragment shader always ends the same
way: clamp the sum to [0, 1], sRGB-encode (linear mode), write ``fragOutput0``.

A spectral render (docs/README.md#spectral) shades the bands three at a time: ``sp_shade_bands`` runs
``sp_shade`` once per band group ``sp_g`` and sums each group's values through its
bands-to-sRGB matrix. The models' GLSL is unchanged: every value that differs between groups
(colours, light colours) becomes a ``const`` array indexed by ``sp_g``, under the uniform's
own name by ``#define``; values equal in every group stay uniforms.

Parts go into VTK's polydata templates by shader replacement (replace-first): declarations
after ``//VTK::Light::Dec`` of each stage (the tag kept, so VTK's own declarations stay in
front), the vertex work after ``//VTK::CustomEnd::Impl``, and the fragment work instead of
``//VTK::Light::Impl`` (tag dropped, so VTK's lighting never runs). Values that may change
between frames are ``sp_*`` custom uniforms of the stage that shades, declared by VTK itself.
"""
from __future__ import annotations

import numpy as np

from pipeline.lighting import get_model
from pipeline.lighting.base import ModelShader
from pipeline.lighting.frame import FRAME_GLSL
from pipeline.lighting.shading_point import shading_point_glsl
from pipeline.lighting.srgb_glsl import SRGB_DECODE_GLSL
from pipeline.lights import Light
from pipeline.lights.base import light_color, vec3
from pipeline.shaders.bands import banded, shade_bands
from pipeline.shaders.composed import ComposedShader
from pipeline.shaders.fluorescence import fluorescence_glsl, has_fluorescence
from pipeline.shaders.snippets import SAFE_POW_GLSL, SRGB_ENCODE_EXTENSION, SRGB_ENCODE_GLSL
from pipeline.shaders.stages import StageCode
from pipeline.detail.inputs import SurfaceInputs, declared_inputs
from pipeline.detail.texture import TextureInput
from pipeline.values.colormap import ColorMap
from pipeline.values.spectra import Bands

# A zero normal from a broken mesh would normalise to NaN: take the view axis instead. VTK's
# fragment template has already normalised normalVCVSOutput (and flipped it on back faces,
# VTK 9.7), so it is only checked: NaN where it was zero fails the test.
NORMAL_GLSL = """\
vec3 sp_unit_normal(vec3 n) { return dot(n, n) > 0.0 ? normalize(n) : vec3(0.0, 0.0, 1.0); }
vec3 sp_checked_normal(vec3 n) { return dot(n, n) > 0.0 ? n : vec3(0.0, 0.0, 1.0); }
"""
#: The composer's GLSL helpers (COMPOSER_NAMES) that are functions, in the order they are
#: emitted. A zero direction field stays zero under sp_unit (the model that reads it picks a
#: fallback). sp_uplift is emitted with the band code; sp_ambient is a uniform.
_HELPERS = {
    "sp_pow": SAFE_POW_GLSL,
    "sp_unit": "vec3 sp_unit(vec3 a) { return dot(a, a) > 0.0 ? normalize(a) : vec3(0.0); }\n",
}


def handed_lights(model, lights: list[Light]) -> tuple[Light, ...]:
    """The lights whose samples the model receives: all linked ones, the key light (the first), or none."""
    if model.lights == "none":
        return ()
    if model.lights == "key":
        if not lights:
            raise ValueError(f"{model.name} shades from a key light, and no light reaches this object")
        return (lights[0],)
    return tuple(lights)


def _shade_function(unit: ModelShader, lights: tuple[Light, ...], fluoresce: str = "") -> str:
    """Light sample functions, the model's unit, and ``vec3 sp_shade(sp_ShadingPoint s)`` summing them
    (plus ``sp_fluoresce(s)`` when ``fluoresce``, its GLSL, is given)."""
    has_base = unit.base
    labels = [f"{light.kind}{f' {light.name!r}' if light.name else ''}, {light.frame} frame" for light in lights]
    terms = unit.terms if lights else ()
    body = ["vec3 sp_shade(sp_ShadingPoint s) {\n"]
    if terms:
        sums = [f"sp_sum{k}" for k in range(len(terms))]
        body.append(f"  vec3 {', '.join(f'{name} = vec3(0.0)' for name in sums)};\n")
        for i, label in enumerate(labels):
            added = " ".join(f"{name} += L.E * {weight}(s, L);" for name, (_, weight) in zip(sums, terms))
            body.append(f"  {{ sp_LightSample L = sp_sample_{i}(s.p); {added} }}  // {label}\n")
        summed = [f"({color}) * {name}" for name, (color, _) in zip(sums, terms)]
        summed += ["sp_fluoresce(s)"] if fluoresce else []
        body.append(f"  return {' + '.join((['sp_base(s)'] if has_base else []) + summed)};\n}}\n")
    else:
        body.append(f"  vec3 sp_color = {'sp_base(s)' if has_base else 'vec3(0.0)'};\n")
        body += [f"  sp_color += sp_light(s, sp_sample_{i}(s.p));  // {label}\n" for i, label in enumerate(labels)]
        body.append("  return sp_color" + (" + sp_fluoresce(s)" if fluoresce else "") + ";\n}\n")
    samples = "".join(light.glsl(i) for i, light in enumerate(lights))
    return samples + fluoresce + unit.glsl + "".join(body)


def _output(color_space: str, edges: bool) -> tuple[str, str, tuple[str, ...]]:
    """Fragment declarations and statements that turn ``sp_color`` into ``fragOutput0``, and
    the extensions they require. ``edges``: the actor shows its edges (PyVista's
    ``show_edges``): VTK computes ``emix`` (how much of the fragment is edge) before the
    lighting, and its own lighting turns the edge into the edge colour, unlit; so does this."""
    edge_dec, edge_impl = "", ""
    if edges:
        edge = "sp_decode_srgb(edgeColor)" if color_space == "linear" else "edgeColor"
        edge_dec = SRGB_DECODE_GLSL if color_space == "linear" else ""
        edge_impl = f"  sp_color = mix(sp_color, {edge}, emix * edgeOpacity);  // show_edges\n"
    if color_space == "linear":
        return (edge_dec + SRGB_ENCODE_GLSL,
                edge_impl + "  fragOutput0 = vec4(sp_encode_srgb(clamp(sp_color, 0.0, 1.0)), opacity);\n",
                (SRGB_ENCODE_EXTENSION,))
    return edge_dec, edge_impl + "  fragOutput0 = vec4(clamp(sp_color, 0.0, 1.0), opacity);\n", ()


def compose(
    material,
    lights: list[Light],
    ambient,
    two_sided: bool,
    color_space: str,
    interpolation: str = "phong",
    interpolation_space: str = "perspective",
    object_matrix: np.ndarray | None = None,
    mapped_colors: bool = False,
    viewer: str = "local",
    spectral: Bands | None = None,
    edges: bool = False,
    point_colors: bool = False,
    texture: TextureInput | None = None,
    inputs: SurfaceInputs | None = None,
    impostor: str | None = None,
) -> ComposedShader:
    """Compose the shaders of an object with ``material``, lit by ``lights`` (already linked, key light first).

    ``ambient`` is the scene's ambient light (``color``, ``intensity``); ``object_matrix`` maps
    a constant direction field from the object's frame to the world; ``mapped_colors`` takes
    ``C_d`` from the colours VTK maps from the actor's scalars (as a colormap material does),
    whatever colour the material names; ``viewer: infinite`` takes one viewing direction, the
    view axis, for every point (a viewer at infinity); ``spectral`` shades in those bands;
    ``edges`` draws the actor's own edges (``show_edges``) as VTK does; ``point_colors``: the
    mapped colours come from a point array that VTK interpolates before mapping (its colour
    texture), so that screen space can interpolate that too; ``texture``: an actor's own texture
    as ``C_d`` (in place of the material's), VTK's own use of it switched off; ``inputs``: the
    object's surface stage made once (:attr:`pipeline.scene.scene.SceneObject.inputs`), else made here;
    ``impostor``: the object is VTK's ``sphere`` or ``tube`` impostor, shaded per fragment at the
    point on its surface (:mod:`pipeline.shaders.impostor`).
    Raises ``ValueError`` when the model cannot be shaded so (an interpolation it does not
    allow, no key light, a surface input it cannot take:
    :class:`~pipeline.detail.kind.SurfaceInputError`).
    """
    model = get_model(material.model)
    if interpolation not in model.interpolations:
        raise ValueError(f"{model.name} cannot be shaded with {interpolation} interpolation; use {' or '.join(model.interpolations)}")
    ambient_on = ambient.intensity > 0 and any(c != 0 for c in ambient.color.linear)
    lights = handed_lights(model, lights)
    needs = model.needs(material)
    mapped = "color" in needs and (mapped_colors or isinstance(model.diffuse_color(material), ColorMap))
    inputs = declared_inputs(material, texture) if inputs is None else inputs
    inputs.check(model, material, interpolation, color_space, mapped)
    unit = model.shader(material, color_space, ambient_on)
    reads = unit.reads.union(*(light.reads for light in lights)) | ({"sp_unit"} if "tangent" in needs else set())

    def values_in(space) -> dict:
        values = dict((unit if space is color_space else model.shader(material, space, ambient_on)).uniforms)
        if "color" in needs and not mapped:
            values["sp_Cd"] = vec3(model.diffuse_color(material).values(space))
        if "sp_ambient" in reads:
            values["sp_ambient"] = vec3(ambient.intensity * light_color(ambient.color, space))
        for i, light in enumerate(lights):
            values |= light.static_uniforms(i, space)
        return values

    uniforms, bands_code = values_in(color_space), ""
    if spectral is not None:
        uniforms, bands_code = banded(spectral, [values_in(g) for g in spectral.groups], "sp_uplift" in reads)
    elif "sp_uplift" in reads:
        bands_code = "vec3 sp_uplift(vec3 c) { return c; }\n"
    helpers = "".join(code for name, code in _HELPERS.items() if name in reads)
    parts = StageCode(model, material, unit, needs, interpolation, interpolation_space, two_sided, object_matrix, viewer,
                      inputs, color_space, impostor)
    color_stage = ("vertex" if model.lights != "none" and interpolation != "phong" else "fragment") if mapped else None
    if mapped:
        parts.map_colors(color_space, in_vertex_stage=color_stage == "vertex", color_tcoords=point_colors)
    out_dec, out_impl, extensions = _output(color_space, edges)
    header = f"  // shadepipe: {model.name}, {len(lights)} light(s), {interpolation} ({interpolation_space}), {color_space}"
    header += f", {spectral.n} bands\n" if spectral is not None else "\n"
    normals = (NORMAL_GLSL if model.lights != "none" else "") + (FRAME_GLSL if "frame" in needs else "")
    fluoresce = fluorescence_glsl(material, lights, spectral) if has_fluorescence(material) and lights else ""
    shade = shading_point_glsl(needs) + normals + helpers + parts.decode + bands_code + _shade_function(unit, lights, fluoresce)
    textured = inputs.texture is not None
    if spectral is not None and textured:  # the surface stage leaves the texel alone in s.Cd, for sp_shade_bands
        parts.color_line = "  s.Cd = vec3(1.0);\n"
        parts.texel_basis = True  # per vertex: the shades of texels R, G, B, combined per fragment
    if spectral is not None:
        shade += shade_bands(spectral, "color" in needs, mapped, textured)
        parts.entry = "sp_shade_bands"
    common = dict(uniforms=uniforms, lights=lights, textures=parts.textures, tangent_vector=parts.tangent_vector,
                  frame_axes="frame" in needs, edges=edges,
                  mapped_colors=color_stage, fragment_extensions=extensions, vtk_texture_off=texture is not None)

    if model.lights == "none":  # unlit: no normals, positions or lights
        return parts.unlit(shade, header, out_dec, out_impl, common)
    if interpolation == "phong":
        return parts.per_fragment(shade, header, out_dec, out_impl, common)
    return parts.per_vertex(shade, header, out_dec, out_impl, common)


