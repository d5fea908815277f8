"""The stage code of one object: how its surface record is filled in the vertex or fragment
stage, the varyings and attributes that carry it there, and where the result is written
(the seeds, "Shading interpolation"; SPEC §4)."""
from __future__ import annotations

import numpy as np

from pipeline.lighting.facing import flips_back_faces, fragment_normal_glsl
from pipeline.lights.base import vec3
from pipeline.shaders.composed import CENTROID, TANGENT, ComposedShader, VertexAttribute
from pipeline.shaders.snippets import SRGB_DECODE_GLSL

_QUALIFIER = {"perspective": "smooth", "screen": "noperspective"}


class StageCode:
    """The stage code of one object: how its surface record is filled, per stage."""

    def __init__(self, model, material, unit, needs, interpolation, space, two_sided, object_matrix, viewer):
        self.interpolation, self.space, self.two_sided, self.viewer = interpolation, space, two_sided, viewer
        self.qualifier = _QUALIFIER[space]
        self.samplers = "".join(f"uniform sampler2D {t.name};\n" for t in unit.textures)
        self.color_line = "  s.Cd = sp_Cd;\n" if "color" in needs else ""
        self.tangent_weight = "tangent_weight" in needs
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
        else:
            n, p = "normalVCVSOutput", "vertexVC.xyz"
        if self.tangent_attribute:
            names.append((q, "sp_tVC"))
            vertex_impl += f"  sp_tVC = {self._tangent_expression(True)};\n"
        varyings = self._varyings(names, common["edges"])
        vertex_dec += varyings["vertex"]
        inputs = varyings["fragment"]
        impl = (
            header
            + self._surface(n, p, self._view("cameraParallel"), self._tangent_expression(False), unit=self.space != "screen")
            + f"  vec3 sp_color = {self.entry}(s);\n"
            + out_impl
        )
        return ComposedShader(
            fragment_dec=inputs + self.samplers + shade + out_dec, fragment_impl=impl, vertex_dec=vertex_dec,
            vertex_impl=vertex_impl, geometry_dec=varyings.get("geometry_dec", ""),
            geometry_impl=varyings.get("geometry_impl", ""), shading_stage="fragment", attributes=self.attributes(),
            **common,
        )

    def per_vertex(self, shade, header, out_dec, out_impl, common) -> ComposedShader:
        qualifier = "flat" if self.interpolation == "flat" else self.qualifier
        # a vertex has no facing: the back's colour is computed too where back faces are shaded with −n
        back = flips_back_faces(self.two_sided)
        varyings = self._varyings([(qualifier, "sp_front")] + ([(qualifier, "sp_back")] if back else []), common["edges"])
        vertex_dec = self._attribute_decs() + varyings["vertex"] + self.samplers + shade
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
        fragment_dec = varyings["fragment"] + out_dec
        pick = "gl_FrontFacing ? sp_front : sp_back" if back else "sp_front"
        fragment_impl = header + f"  vec3 sp_color = {pick};\n" + out_impl
        return ComposedShader(
            fragment_dec=fragment_dec, fragment_impl=fragment_impl, vertex_dec=vertex_dec, vertex_impl=vertex_impl,
            geometry_dec=varyings.get("geometry_dec", ""), geometry_impl=varyings.get("geometry_impl", ""),
            shading_stage="vertex", attributes=self.attributes(), **common,
        )
