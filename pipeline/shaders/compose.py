"""Compose the shaders of one object from its model, the lights that reach it, and its interpolation.

Only what the scene uses is emitted (STYLE.md, after Filament's and three.js's generators):
the model's terms that its parameters make non-zero, the surface members it declares
(:mod:`pipeline.lighting.surface`), one sample function per light it is handed with only that
light type's code (no spot test without a spot light, no falloff for ``none``), no ambient
code when the ambient light is black, the sRGB encoding only in linear mode, and only the
varyings, vertex attributes and tables the interpolation and the model need.

The composer owns the loop over lights and every line around the model's and lights' own
units (:class:`~pipeline.lighting.base.ModelShader`, the contract): ``vec3 sp_shade(sp_Surface
s)`` is the model's ``sp_base(s)`` plus ``sp_light(s, sp_sample_i(s.p))`` for each light handed
to it (every linked light, or the key light alone, as the model declares). A model whose light
adds ``E · Σ colour · weight`` (lambert, phong, blinn_phong: ``terms``) is summed as VTK sums
its own lights: ``Σ E · weight`` per term, times the colour once. The helpers of
:data:`~pipeline.lighting.base.COMPOSER_NAMES` are emitted only when a unit reads them. The
sum is evaluated where the interpolation says (the seeds, "Shading interpolation"):

- ``phong``: per fragment, from interpolated normals and positions.
- ``gouraud``: per vertex, in the vertex shader; the colours are interpolated.
- ``flat``: once per face (its right-handed normal, at its centroid), a ``flat`` varying.

``interpolation_space: screen`` makes the varyings ``noperspective`` (the seeds' depth
distortion); the default is perspective-correct. The fragment shader always ends the same
way: clamp the sum to [0, 1], sRGB-encode (linear mode), write ``fragOutput0``.

A spectral render (SPEC §3b) shades the bands three at a time: ``sp_shade_bands`` runs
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

from dataclasses import dataclass, field

import numpy as np

from pipeline.lighting import get_model
from pipeline.lighting.base import ModelShader, ShaderTexture
from pipeline.lighting.facing import flips_back_faces, fragment_normal_glsl
from pipeline.lighting.surface import surface_struct_glsl
from pipeline.lights import Light
from pipeline.lights.base import light_color, to_frame, vec3
from pipeline.shaders.snippets import SAFE_POW_GLSL, SRGB_DECODE_GLSL, SRGB_ENCODE_EXTENSION, SRGB_ENCODE_GLSL, glsl_float
from pipeline.values.colormap import ColorMap
from pipeline.values.spectra import Bands


@dataclass(frozen=True)
class VertexAttribute:
    """A per-point array of the mesh handed to the vertex shader as ``in vec3 <glsl_name>``."""

    glsl_name: str
    array: str  # the mesh's point-data array


#: Each exploded face's centroid at its three corners, for flat shading (filters.explode_faces).
CENTROID = VertexAttribute("sp_centroidMC", "Centroid")
#: The model's direction field per point, in model coordinates (filters.texture_tangents, filters.curvature).
TANGENT = VertexAttribute("sp_tangentMC", "Tangent")

# A zero normal from a broken mesh would normalise to NaN: take the view axis instead. VTK's
# fragment template has already normalised normalVCVSOutput (and flipped it on back faces;
# FACTS.md), so it is only checked: NaN where it was zero fails the test.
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
_QUALIFIER = {"perspective": "smooth", "screen": "noperspective"}


@dataclass(frozen=True)
class ComposedShader:
    """GLSL for one object (by stage and place), the values of its uniforms, and what else it reads."""

    fragment_dec: str  # after the fragment shader's //VTK::Light::Dec
    fragment_impl: str  # replaces //VTK::Light::Impl
    vertex_dec: str = ""  # after the vertex shader's //VTK::Light::Dec
    vertex_impl: str = ""  # after //VTK::CustomEnd::Impl
    shading_stage: str = "fragment"  # where sp_shade runs, hence which custom uniforms hold the values
    uniforms: dict = field(default_factory=dict)  # camera-independent sp_* values
    lights: tuple[Light, ...] = ()  # the lights handed to the model, in uniform index order
    attributes: tuple[VertexAttribute, ...] = ()  # mesh arrays the vertex shader reads
    textures: tuple[ShaderTexture, ...] = ()  # float tables, bound by the installer
    tangent_vector: tuple[float, float, float] | None = None  # a constant direction field, world frame
    mapped_colors: str | None = None  # "vertex" or "fragment": where s.Cd reads VTK's mapped colours
    fragment_extensions: tuple[str, ...] = ()  # GLSL extensions the fragment shader requires

    def view_uniforms(self, view: np.ndarray, parallel: bool, model: np.ndarray | None = None) -> dict:
        """Camera-dependent values: light positions and directions in view space, a constant
        direction field through the actor's ``model`` matrix too, and (when shading per vertex)
        whether the projection is parallel: VTK tells only the fragment stage."""
        values: dict = {"sp_parallel": int(parallel)} if self.shading_stage == "vertex" else {}
        for i, light in enumerate(self.lights):
            values |= light.view_uniforms(i, view)
        if self.tangent_vector is not None:
            to_view = view if model is None else view @ model
            values["sp_tangent"] = vec3(to_frame(to_view, direction=self.tangent_vector))
        return values

    @property
    def fragment_system_dec(self) -> str:
        """The fragment shader's ``#extension`` lines (after VTK's ``#version`` line)."""
        return "".join(f"#extension {name} : require\n" for name in self.fragment_extensions)

    @property
    def source(self) -> str:
        """All parts, labelled, for inspection and tests."""
        parts = [("fragment //VTK::System::Dec", self.fragment_system_dec),
                 ("vertex //VTK::Light::Dec", self.vertex_dec), ("vertex //VTK::CustomEnd::Impl", self.vertex_impl),
                 ("fragment //VTK::Light::Dec", self.fragment_dec), ("fragment //VTK::Light::Impl", self.fragment_impl)]
        return "".join(f"// --- {where} ---\n{text}" for where, text in parts if text)


def handed_lights(model, lights: list[Light]) -> tuple[Light, ...]:
    """The lights whose samples the model receives: all linked ones, the key light (the first), or none."""
    if model.lights == "none":
        return ()
    if model.lights == "key":
        if not lights:
            raise ValueError(f"{model.name} shades from a key light, and no light reaches this object")
        return (lights[0],)
    return tuple(lights)


def _shade_function(unit: ModelShader, lights: tuple[Light, ...]) -> str:
    """Light sample functions, the model's unit, and ``vec3 sp_shade(sp_Surface s)`` summing them."""
    has_base = unit.base
    labels = [f"{light.kind}{f' {light.name!r}' if light.name else ''}, {light.frame} frame" for light in lights]
    terms = unit.terms if lights else ()
    body = ["vec3 sp_shade(sp_Surface s) {\n"]
    if terms:
        sums = [f"sp_sum{k}" for k in range(len(terms))]
        body.append(f"  vec3 {', '.join(f'{name} = vec3(0.0)' for name in sums)};\n")
        for i, label in enumerate(labels):
            added = " ".join(f"{name} += L.E * {weight}(s, L);" for name, (_, weight) in zip(sums, terms))
            body.append(f"  {{ sp_LightSample L = sp_sample_{i}(s.p); {added} }}  // {label}\n")
        summed = [f"({color}) * {name}" for name, (color, _) in zip(sums, terms)]
        body.append(f"  return {' + '.join((['sp_base(s)'] if has_base else []) + summed)};\n}}\n")
    else:
        body.append(f"  vec3 sp_color = {'sp_base(s)' if has_base else 'vec3(0.0)'};\n")
        body += [f"  sp_color += sp_light(s, sp_sample_{i}(s.p));  // {label}\n" for i, label in enumerate(labels)]
        body.append("  return sp_color;\n}\n")
    samples = "".join(light.glsl(i) for i, light in enumerate(lights))
    return samples + unit.glsl + "".join(body)


def _output(color_space: str) -> tuple[str, str, tuple[str, ...]]:
    """Fragment declarations and statements that turn ``sp_color`` into ``fragOutput0``, and
    the extensions they require."""
    if color_space == "linear":
        return (SRGB_ENCODE_GLSL, "  fragOutput0 = vec4(sp_encode_srgb(clamp(sp_color, 0.0, 1.0)), opacity);\n",
                (SRGB_ENCODE_EXTENSION,))
    return "", "  fragOutput0 = vec4(clamp(sp_color, 0.0, 1.0), opacity);\n", ()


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
) -> ComposedShader:
    """Compose the shaders of an object with ``material``, lit by ``lights`` (already linked, key light first).

    ``ambient`` is the scene's ambient light (``color``, ``intensity``); ``object_matrix`` maps
    a constant direction field from the object's frame to the world; ``mapped_colors`` takes
    ``C_d`` from the colours VTK maps from the actor's scalars (as a colormap material does),
    whatever colour the material names; ``viewer: infinite`` takes one viewing direction, the
    view axis, for every point (the seeds' infinite viewer); ``spectral`` shades in those bands.
    Raises ``ValueError`` when the model cannot be shaded so (an interpolation it does not
    allow, no key light).
    """
    model = get_model(material.model)
    if interpolation not in model.interpolations:
        raise ValueError(f"{model.name} cannot be shaded with {interpolation} interpolation; use {' or '.join(model.interpolations)}")
    ambient_on = ambient.intensity > 0 and any(c != 0 for c in ambient.color.linear)
    lights = handed_lights(model, lights)
    needs = model.needs(material)
    mapped = "color" in needs and (mapped_colors or isinstance(model.diffuse_color(material), ColorMap))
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
        uniforms, bands_code = _banded(spectral, [values_in(g) for g in spectral.groups], "sp_uplift" in reads)
    elif "sp_uplift" in reads:
        bands_code = "vec3 sp_uplift(vec3 c) { return c; }\n"
    helpers = "".join(code for name, code in _HELPERS.items() if name in reads)
    parts = _Parts(model, material, unit, needs, interpolation, interpolation_space, two_sided, object_matrix, viewer)
    color_stage = ("vertex" if model.lights != "none" and interpolation != "phong" else "fragment") if mapped else None
    if mapped:
        parts.map_colors(color_space, in_vertex_stage=color_stage == "vertex")
    out_dec, out_impl, extensions = _output(color_space)
    header = f"  // shadepipe: {model.name}, {len(lights)} light(s), {interpolation} ({interpolation_space}), {color_space}"
    header += f", {spectral.n} bands\n" if spectral is not None else "\n"
    normals = NORMAL_GLSL if model.lights != "none" else ""
    shade = surface_struct_glsl(needs) + normals + helpers + parts.decode + bands_code + _shade_function(unit, lights)
    if spectral is not None:
        shade += _shade_bands(spectral, "color" in needs, mapped)
        parts.entry = "sp_shade_bands"
    common = dict(uniforms=uniforms, lights=lights, textures=unit.textures, tangent_vector=parts.tangent_vector,
                  mapped_colors=color_stage, fragment_extensions=extensions)

    if model.lights == "none":  # unlit: no normals, positions or varyings at all
        return ComposedShader(
            fragment_dec=shade + out_dec,
            fragment_impl=header + "  sp_Surface s;\n" + parts.color_line + f"  vec3 sp_color = {parts.entry}(s);\n" + out_impl,
            **common,
        )
    if interpolation == "phong":
        return parts.per_fragment(shade, header, out_dec, out_impl, common)
    return parts.per_vertex(shade, header, out_dec, out_impl, common)


def _glsl_vec3(v) -> str:
    return f"vec3({', '.join(glsl_float(c) for c in v)})"


def _glsl_mat3(m: np.ndarray) -> str:
    """A ``mat3`` constructor of the 3×3 matrix ``m`` (GLSL takes it column by column)."""
    return f"mat3({', '.join(glsl_float(c) for c in np.asarray(m).T.ravel())})"


def _const_array(kind: str, name: str, items: list[str]) -> str:
    return f"const {kind} {name}[{len(items)}] = {kind}[{len(items)}]({', '.join(items)});\n"


def _banded(bands: Bands, per_group: list[dict], rgb_tables: bool) -> tuple[dict, str]:
    """The uniforms equal in every band group, and the GLSL of the rest: one ``const`` array per
    name (``#define``d to its entry for group ``sp_g``), the groups' bands-to-sRGB matrices and,
    for RGB tables, the uplift."""
    first = per_group[0]
    varying = [name for name in first if any(values[name] != first[name] for values in per_group)]
    code = "int sp_g = 0;  // the band group being shaded\n"
    for name in varying:
        code += _const_array("vec3", f"{name}_bands", [_glsl_vec3(values[name]) for values in per_group])
        code += f"#define {name} {name}_bands[sp_g]\n"
    code += _const_array("mat3", "sp_to_srgb", [_glsl_mat3(g.to_srgb) for g in bands.groups])
    if rgb_tables:
        code += _const_array("mat3", "sp_uplift_bands", [_glsl_mat3(g.uplift_matrix) for g in bands.groups])
        code += "vec3 sp_uplift(vec3 c) { return sp_uplift_bands[sp_g] * c; }\n"
    return {name: value for name, value in first.items() if name not in varying}, code


def _shade_bands(bands: Bands, reads_color: bool, mapped: bool) -> str:
    """``vec3 sp_shade_bands(sp_Surface s)``: linear sRGB from ``sp_shade`` per band group."""
    groups = len(bands.groups)
    code = "vec3 sp_shade_bands(sp_Surface s) {\n  vec3 rgb = vec3(0.0);\n"
    if mapped:
        code += _const_array("mat3", "sp_uplift_Cd", [_glsl_mat3(g.uplift_matrix) for g in bands.groups])
        code += "  vec3 Cd = s.Cd;\n"
    code += f"  for (sp_g = 0; sp_g < {groups}; ++sp_g) {{\n"
    if reads_color:
        code += "    s.Cd = sp_uplift_Cd[sp_g] * Cd;\n" if mapped else "    s.Cd = sp_Cd;\n"
    code += "    rgb += sp_to_srgb[sp_g] * sp_shade(s);\n  }\n  return rgb;\n}\n"
    return code


class _Parts:
    """The stage code of one object: how its surface record is filled, per stage."""

    def __init__(self, model, material, unit, needs, interpolation, space, two_sided, object_matrix, viewer):
        self.interpolation, self.space, self.two_sided, self.viewer = interpolation, space, two_sided, viewer
        self.qualifier = _QUALIFIER[space]
        self.samplers = "".join(f"uniform sampler2D {t.name};\n" for t in unit.textures)
        self.color_line = "  s.Cd = sp_Cd;\n" if "color" in needs else ""
        self.entry = "sp_shade"  # the function that shades the surface record
        self.decode = ""
        self.tangent_vector = None
        self.tangent_attribute = False
        if "tangent" in needs:
            field_ = model.tangent(material)
            if field_.kind == "vector":
                m = np.eye(3) if object_matrix is None else np.asarray(object_matrix, dtype=np.float64)[:3, :3]
                d = m @ np.asarray(field_.vector, dtype=np.float64)
                self.tangent_vector = vec3(d / np.linalg.norm(d))
            else:
                self.tangent_attribute = True

    def map_colors(self, color_space: str, in_vertex_stage: bool) -> None:
        """``s.Cd`` from VTK's mapped colours (sRGB-encoded): its vertex colours where the vertex
        stage shades, the colour it computed for the fragment (``diffuseColor``) otherwise."""
        mapped = "scalarColor.rgb" if in_vertex_stage else "diffuseColor"
        if color_space == "linear":
            self.decode = SRGB_DECODE_GLSL
            mapped = f"sp_decode_srgb({mapped})"
        self.color_line = f"  s.Cd = {mapped};\n"

    def attributes(self) -> tuple[VertexAttribute, ...]:
        flat = (CENTROID,) if self.interpolation == "flat" else ()
        return flat + ((TANGENT,) if self.tangent_attribute else ())

    def _attribute_decs(self) -> str:
        return "".join(f"in vec3 {a.glsl_name};\n" for a in self.attributes())

    def _surface(self, n: str, p: str, v: str, t: str | None, unit: bool = False) -> str:
        code = f"  sp_Surface s;\n  s.n = {'sp_checked_normal' if unit else 'sp_unit_normal'}({n});\n"
        if self.interpolation == "phong":  # the fragment's normal, negated on back faces as VTK hands it over
            code += fragment_normal_glsl("s.n", self.two_sided)
        code += f"  s.p = {p};\n  s.v = {v};\n" + self.color_line
        if t is not None:
            code += f"  s.t = sp_unit({t});\n"
        return code

    def _view(self, parallel_flag: str) -> str:
        """``v``: the view axis for an infinite viewer or a parallel projection, else towards the eye."""
        if self.viewer == "infinite":
            return "vec3(0.0, 0.0, 1.0)"
        return f"{parallel_flag} == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-s.p)"

    def _tangent_expression(self, in_vertex_stage: bool) -> str | None:
        if self.tangent_vector is not None:
            return "sp_tangent"
        if self.tangent_attribute:
            return f"(MCVCMatrix * vec4({TANGENT.glsl_name}, 0.0)).xyz" if in_vertex_stage else "sp_tVC"
        return None

    def per_fragment(self, shade, header, out_dec, out_impl, common) -> ComposedShader:
        q = self.qualifier
        vertex_dec, vertex_impl, inputs = self._attribute_decs(), "", ""
        if self.space == "screen":  # VTK's own varyings are perspective-correct: pass screen-space copies
            vertex_dec += "noperspective out vec3 sp_nVC;\nnoperspective out vec3 sp_pVC;\n"
            vertex_impl += "  sp_nVC = normalVCVSOutput;\n  sp_pVC = vertexVCVSOutput.xyz;\n"
            inputs += "noperspective in vec3 sp_nVC;\nnoperspective in vec3 sp_pVC;\n"
            n, p = "gl_FrontFacing ? sp_nVC : -sp_nVC", "sp_pVC"  # negated on back faces, as VTK's own
        else:
            n, p = "normalVCVSOutput", "vertexVC.xyz"
        if self.tangent_attribute:
            vertex_dec += f"{q} out vec3 sp_tVC;\n"
            vertex_impl += f"  sp_tVC = {self._tangent_expression(True)};\n"
            inputs += f"{q} in vec3 sp_tVC;\n"
        impl = (
            header
            + self._surface(n, p, self._view("cameraParallel"), self._tangent_expression(False), unit=self.space != "screen")
            + f"  vec3 sp_color = {self.entry}(s);\n"
            + out_impl
        )
        return ComposedShader(
            fragment_dec=inputs + self.samplers + shade + out_dec, fragment_impl=impl, vertex_dec=vertex_dec,
            vertex_impl=vertex_impl, shading_stage="fragment", attributes=self.attributes(), **common,
        )

    def per_vertex(self, shade, header, out_dec, out_impl, common) -> ComposedShader:
        qualifier = "flat" if self.interpolation == "flat" else self.qualifier
        # a vertex has no facing: the back's colour is computed too where back faces are shaded with −n
        back = flips_back_faces(self.two_sided)
        varyings = ["sp_front"] + (["sp_back"] if back else [])
        vertex_dec = self._attribute_decs() + "".join(f"{qualifier} out vec3 {name};\n" for name in varyings)
        vertex_dec += self.samplers + shade
        if self.interpolation == "flat":  # exploded faces: every corner carries its face's normal and centroid
            p = f"(MCVCMatrix * vec4({CENTROID.glsl_name}, 1.0)).xyz"
        else:
            p = "vertexVCVSOutput.xyz"
        vertex_impl = (
            header
            + self._surface("normalVCVSOutput", p, self._view("sp_parallel"),
                            self._tangent_expression(True))
            + f"  sp_front = {self.entry}(s);\n"
            + (f"  s.n = -s.n;\n  sp_back = {self.entry}(s);\n" if back else "")
        )
        fragment_dec = "".join(f"{qualifier} in vec3 {name};\n" for name in varyings) + out_dec
        pick = "gl_FrontFacing ? sp_front : sp_back" if back else "sp_front"
        fragment_impl = header + f"  vec3 sp_color = {pick};\n" + out_impl
        return ComposedShader(
            fragment_dec=fragment_dec, fragment_impl=fragment_impl, vertex_dec=vertex_dec, vertex_impl=vertex_impl,
            shading_stage="vertex", attributes=self.attributes(), **common,
        )
