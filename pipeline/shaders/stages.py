"""The stage code of one object: how its shading point is filled in the vertex or fragment
stage, the varyings and attributes that carry it there, and where the result is written
(Gouraud 1971, Phong 1975).

The surface stage (:mod:`pipeline.detail`) runs on the filled record before the model:
``sp_surface_inputs(s, uv, dpdu, dpdv)`` in the fragment stage (phong, unlit), from the texture
coordinates, the surface's derivatives by them and the inputs' own per-vertex data (varyings).
Shading per vertex or face, the model runs twice, with the material's ``C_d`` and with none, and the fragment stage takes
``rest + (full − rest) × texel``: the texel multiplies the ``C_d`` part of the shaded colour per
fragment (VTK's textured Gouraud), exact for a model affine in ``C_d``."""
from __future__ import annotations

import numpy as np

from pipeline.lighting.base import ShaderTexture
from pipeline.lighting.facing import flips_back_faces, fragment_normal_glsl
from pipeline.lighting.frame import FRAME_LINES
from pipeline.lighting.srgb_glsl import SRGB_DECODE_GLSL
from pipeline.lights.base import vec3
from pipeline.shaders.composed import CENTROID, DPDU, DPDV, TANGENT, UV, ComposedShader, VertexAttribute
from pipeline.shaders.impostor import IMPOSTOR_NORMAL, impostor_position
from pipeline.detail.inputs import SurfaceInputs

_QUALIFIER = {"perspective": "smooth", "screen": "noperspective"}


class StageCode:
    """The stage code of one object: how its shading point is filled, per stage."""

    def __init__(self, model, material, unit, needs, interpolation, space, two_sided, object_matrix, viewer,
                 inputs: SurfaceInputs = SurfaceInputs(), color_space: str = "linear", impostor: str | None = None):
        self.interpolation, self.space, self.two_sided, self.viewer = interpolation, space, two_sided, viewer
        self.impostor = impostor  # VTK's sphere or tube impostor (per fragment, perspective-correct)
        self.qualifier = _QUALIFIER[space]
        self.inputs = inputs
        # the surface stage's tables and GLSL (fragment, after sp_ShadingPoint's declaration); shading
        # per vertex, only the texture's lookup (vec3 sp_map_texel(vec2 uv)) in the fragment stage
        tables = tuple(ShaderTexture(name, data) for name, data in inputs.tables(color_space).items())
        self.textures = unit.textures + tables
        self.stage_code = "" if inputs.empty else inputs.glsl(color_space)
        self.texel_code = "" if inputs.texture is None else inputs.texture.lookup_glsl(color_space)
        self.model_samplers = "".join(f"uniform sampler2D {t.name};\n" for t in unit.textures)
        self.map_sampler = "".join(f"uniform sampler2D {t.name};\n" for t in tables)
        self.samplers = self.model_samplers + self.map_sampler
        self.color_line = "  s.Cd = sp_Cd;\n" if "color" in needs else ""
        self.texel_basis = False  # per vertex, shade each of texels R, G, B (spectral: the texel is uplifted per band)
        self.tangent_weight = "tangent_weight" in needs
        self.frame = FRAME_LINES if "frame" in needs else ""  # the shading frame, after the surface stage
        self.flip = "  s.n = -s.n;\n" + ("  s.b = -s.b;\n" if self.frame else "")  # b = n × t turns with n
        self.entry = "sp_shade"  # the function that shades the shading point
        self.decode = ""
        self.tangent_vector = None
        self.tangent_attribute = False
        self.color_tcoords = False  # VTK's colour texture coordinates passed on noperspective
        if "tangent" in needs:
            field_ = model.tangent(material)
            if field_.kind == "vector":
                m = np.eye(3) if object_matrix is None else np.asarray(object_matrix, dtype=np.float64)[:3, :3]
                d = m @ np.asarray(field_.vector, dtype=np.float64)
                self.tangent_vector = vec3(d / np.linalg.norm(d))
            else:
                self.tangent_attribute = True

    def map_colors(self, color_space: str, in_vertex_stage: bool, color_tcoords: bool = False) -> None:
        """``s.Cd`` from VTK's mapped colours (sRGB-encoded): its vertex colours where the vertex
        stage shades, the colour it computed for the fragment (``diffuseColor``) otherwise. With
        ``color_tcoords`` (VTK looks the colour up in its colour texture at interpolated
        coordinates) in screen space, the coordinates come through a ``noperspective`` copy."""
        mapped = "scalarColor.rgb" if in_vertex_stage else "diffuseColor"
        if color_tcoords and not in_vertex_stage and self.space == "screen":
            self.color_tcoords = True
            mapped = "texture(colortexture, sp_ctc.xy).rgb"
        if color_space == "linear":
            self.decode = SRGB_DECODE_GLSL
            mapped = f"sp_decode_srgb({mapped})"
        self.color_line = f"  s.Cd = {mapped};\n"

    def attributes(self) -> tuple[VertexAttribute, ...]:
        flat = (CENTROID,) if self.interpolation == "flat" else ()
        frame = (DPDU, DPDV) if self.inputs.needs_frame else ()
        own = tuple(VertexAttribute(f"{d.glsl_name}MC", d.array, d.components) for d in self.inputs.vertex_data)
        return flat + ((TANGENT,) if self.tangent_attribute else ()) + ((UV,) if self.inputs.needs_uv else ()) + frame + own

    def _uv(self) -> str:
        """The texture coordinates the surface stage is handed (zero when no input reads them)."""
        return "sp_uv.xy" if self.inputs.needs_uv else "vec2(0.0)"

    def _attribute_decs(self) -> str:
        return "".join(f"in vec{a.components} {a.glsl_name};\n" for a in self.attributes())

    def _coordinate_varyings(self) -> tuple[list[tuple[str, str]], str]:
        """The varyings of texture coordinates (never flat: a texel changes across a face), the
        surface stage's and VTK's colour texture's in screen space, and their vertex lines."""
        names, lines = [], ""
        if self.inputs.needs_uv:
            names.append((self.qualifier, "sp_uv"))
            lines += f"  sp_uv = vec3({UV.glsl_name}, 0.0);\n"
        if self.inputs.needs_frame:  # tangent vectors move by the model-view matrix itself (normals by its inverse transpose)
            names += [(self.qualifier, "sp_dpdu"), (self.qualifier, "sp_dpdv")]
            lines += "".join(f"  sp_{a} = (MCVCMatrix * vec4({attr.glsl_name}, 0.0)).xyz;\n" for a, attr in (("dpdu", DPDU), ("dpdv", DPDV)))
        for d in self.inputs.vertex_data:  # the inputs' own per-vertex data, as vec3 (unused components zero)
            names.append((self.qualifier, d.glsl_name))
            padded = ", ".join([f"{d.glsl_name}MC"] + ["0.0"] * (3 - d.components))
            lines += f"  {d.glsl_name} = vec3({padded});\n"
        if self.color_tcoords:
            names.append(("noperspective", "sp_ctc"))
            lines += "  sp_ctc = vec3(colorTCoord, 0.0);\n"
        return names, lines

    def unlit(self, shade, header, out_dec, out_impl, common) -> ComposedShader:
        """No normals, positions or lights: only the colour, and the surface stage's coordinates."""
        names, vertex_impl = self._coordinate_varyings()
        varyings = self._varyings(names, common["edges"]) if names else {"vertex": "", "fragment": ""}
        stage = f"  sp_surface_inputs(s, {self._uv()}, vec3(0.0), vec3(0.0));\n" if self.stage_code else ""  # unlit: no frame
        return ComposedShader(
            fragment_dec=varyings["fragment"] + self.samplers + shade + self.stage_code + out_dec,
            fragment_impl=header + "  sp_ShadingPoint s;\n" + self.color_line + stage + f"  vec3 sp_color = {self.entry}(s);\n" + out_impl,
            vertex_dec=self._attribute_decs() + varyings["vertex"], vertex_impl=vertex_impl,
            geometry_dec=varyings.get("geometry_dec", ""), geometry_impl=varyings.get("geometry_impl", ""),
            attributes=self.attributes(), **common,
        )

    def _surface(self, n: str, p: str, v: str, t: str | None, unit: bool = False) -> str:
        code = f"  sp_ShadingPoint s;\n  s.n = {'sp_checked_normal' if unit else 'sp_unit_normal'}({n});\n"
        if self.interpolation == "phong":  # the fragment's normal, negated on back faces as VTK hands it over
            code += fragment_normal_glsl("s.n", self.two_sided)
        code += f"  s.p = {p};\n  s.v = {v};\n" + self.color_line
        if t is not None:
            code += f"  s.t = sp_unit({t});\n"
            if self.tangent_weight:  # the direction field's length, before normalising
                code += f"  s.tw = length({t});\n"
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

    @staticmethod
    def _varyings(names: list[tuple[str, str]], edges: bool) -> dict[str, str]:
        """Declarations of ``(qualifier, name)`` vec3 varyings from the vertex to the fragment
        stage, by place. With ``edges`` VTK puts a geometry shader between them (show_edges),
        which passes only its own varyings on: each of ours goes through as ``<name>GS``, which
        the fragment stage reads under its own name by ``#define``."""
        vertex = "".join(f"{q} out vec3 {name};\n" for q, name in names)
        if not edges:
            return {"vertex": vertex, "fragment": "".join(f"{q} in vec3 {name};\n" for q, name in names)}
        return {
            "vertex": vertex,
            "geometry_dec": "".join(f"{q} in vec3 {name}[];\n{q} out vec3 {name}GS;\n" for q, name in names),
            "geometry_impl": "".join(f"    {name}GS = {name}[i];\n" for _, name in names),
            "fragment": "".join(f"{q} in vec3 {name}GS;\n#define {name} {name}GS\n" for q, name in names),
        }

    def per_fragment(self, shade, header, out_dec, out_impl, common) -> ComposedShader:
        q = self.qualifier
        vertex_dec, vertex_impl, names = self._attribute_decs(), "", []
        if self.space == "screen":  # VTK's own varyings are perspective-correct: pass screen-space copies
            names += [("noperspective", "sp_nVC"), ("noperspective", "sp_pVC")]
            vertex_impl += "  sp_nVC = normalVCVSOutput;\n  sp_pVC = vertexVCVSOutput.xyz;\n"
            n, p = "gl_FrontFacing ? sp_nVC : -sp_nVC", "sp_pVC"  # negated on back faces, as VTK's own
        elif self.impostor:
            n, p = IMPOSTOR_NORMAL, impostor_position("s.n")
        else:
            n, p = "normalVCVSOutput", "vertexVC.xyz"
        if self.tangent_attribute:
            names.append((q, "sp_tVC"))
            vertex_impl += f"  sp_tVC = {self._tangent_expression(True)};\n"
        uv_names, uv_line = self._coordinate_varyings()
        names, vertex_impl = names + uv_names, vertex_impl + uv_line
        frame = "sp_dpdu, sp_dpdv" if self.inputs.needs_frame else "vec3(0.0), vec3(0.0)"
        varyings = self._varyings(names, common["edges"])
        vertex_dec += varyings["vertex"]
        inputs = varyings["fragment"]
        impl = (
            header
            + self._surface(n, p, self._view("cameraParallel"), self._tangent_expression(False), unit=self.space != "screen")
            + (f"  sp_surface_inputs(s, {self._uv()}, {frame});\n" if self.stage_code else "")
            + self.frame
            + f"  vec3 sp_color = {self.entry}(s);\n"
            + out_impl
        )
        return ComposedShader(
            fragment_dec=inputs + self.samplers + shade + self.stage_code + out_dec, fragment_impl=impl, vertex_dec=vertex_dec,
            vertex_impl=vertex_impl, geometry_dec=varyings.get("geometry_dec", ""),
            geometry_impl=varyings.get("geometry_impl", ""), shading_stage="fragment", attributes=self.attributes(),
            **common,
        )

    def per_vertex(self, shade, header, out_dec, out_impl, common) -> ComposedShader:
        qualifier = "flat" if self.interpolation == "flat" else self.qualifier
        # a vertex has no facing: the back's colour is computed too where back faces are shaded with −n
        back = flips_back_faces(self.two_sided)
        sides = ["sp_front"] + (["sp_back"] if back else [])
        textured = bool(self.texel_code)  # each side also shaded without C_d: the part no texel scales
        basis = ("R", "G", "B") if textured and self.texel_basis else ()
        shaded = sides + ([f"{side}0" for side in sides] if textured else []) + [side + k for side in sides for k in basis]
        uv_names, uv_line = self._coordinate_varyings()
        varyings = self._varyings([(qualifier, name) for name in shaded] + uv_names, common["edges"])
        vertex_dec = self._attribute_decs() + varyings["vertex"] + self.model_samplers + shade
        if self.interpolation == "flat":  # exploded faces: every corner carries its face's normal and centroid
            p = f"(MCVCMatrix * vec4({CENTROID.glsl_name}, 1.0)).xyz"
        else:
            p = "vertexVCVSOutput.xyz"
        vertex_impl = (
            header
            + self._surface("normalVCVSOutput", p, self._view("sp_parallel"),
                            self._tangent_expression(True))
            + self.frame
            + f"  sp_front = {self.entry}(s);\n"
            + (f"{self.flip}  sp_back = {self.entry}(s);\n" if back else "")
            + ("  s.Cd = vec3(0.0);\n" if textured else "")
            + (f"  sp_back0 = {self.entry}(s);\n{self.flip}" if textured and back else "")
            + (f"  sp_front0 = {self.entry}(s);\n" if textured else "")
            + "".join(f"  s.Cd = vec3({', '.join('1.0' if j == i else '0.0' for j in range(3))});\n"
                      f"  sp_front{k} = {self.entry}(s);\n" for i, k in enumerate(basis))
            + (self.flip + "".join(f"  s.Cd = vec3({', '.join('1.0' if j == i else '0.0' for j in range(3))});\n"
                                   f"  sp_back{k} = {self.entry}(s);\n" for i, k in enumerate(basis)) if basis and back else "")
            + uv_line
        )
        fragment_dec = varyings["fragment"] + out_dec
        pick = "gl_FrontFacing ? sp_front : sp_back" if back else "sp_front"
        fragment_impl = header + f"  vec3 sp_color = {pick};\n"
        if textured:
            rest = "gl_FrontFacing ? sp_front0 : sp_back0" if back else "sp_front0"
            fragment_dec = varyings["fragment"] + self.map_sampler + self.texel_code + out_dec
            if basis:  # linear in the texel: rest + Σ_k (shade of texel e_k − rest) · texel_k
                pick_k = (lambda k: f"(gl_FrontFacing ? sp_front{k} : sp_back{k})") if back else (lambda k: f"sp_front{k}")
                fragment_impl += f"  vec3 sp_rest = {rest};\n  vec3 sp_t = sp_map_texel(sp_uv.xy);\n  sp_color = sp_rest" + "".join(
                    f" + ({pick_k(k)} - sp_rest) * sp_t.{k.lower()}" for k in basis) + ";\n"
            else:
                fragment_impl += f"  vec3 sp_rest = {rest};\n  sp_color = sp_rest + (sp_color - sp_rest) * sp_map_texel(sp_uv.xy);\n"
        fragment_impl += out_impl
        return ComposedShader(
            fragment_dec=fragment_dec, fragment_impl=fragment_impl, vertex_dec=vertex_dec, vertex_impl=vertex_impl,
            geometry_dec=varyings.get("geometry_dec", ""), geometry_impl=varyings.get("geometry_impl", ""),
            shading_stage="vertex", attributes=self.attributes(), **common,
        )
