"""The GLSL of a spectral render (docs/README.md#spectral): the values that differ between band groups as
``const`` arrays indexed by ``sp_g``, each group's bands-to-sRGB matrix and uplift, and
``sp_shade_bands``, which runs ``sp_shade`` once per group and sums them in linear sRGB."""
from __future__ import annotations

import numpy as np

from pipeline.shaders.snippets import glsl_float
from pipeline.values.spectra import Bands


def glsl_vec3(v) -> str:
    return f"vec3({', '.join(glsl_float(c) for c in v)})"


def glsl_mat3(m: np.ndarray) -> str:
    """A ``mat3`` constructor of the 3×3 matrix ``m`` (GLSL takes it column by column)."""
    return f"mat3({', '.join(glsl_float(c) for c in np.asarray(m).T.ravel())})"


def _const_array(kind: str, name: str, items: list[str]) -> str:
    return f"const {kind} {name}[{len(items)}] = {kind}[{len(items)}]({', '.join(items)});\n"


def banded(bands: Bands, per_group: list[dict], rgb_tables: bool) -> tuple[dict, str]:
    """The uniforms equal in every band group, and the GLSL of the rest: one ``const`` array per
    name (``#define``d to its entry for group ``sp_g``), the groups' bands-to-sRGB matrices and,
    for RGB tables, the uplift."""
    first = per_group[0]
    varying = [name for name in first if any(values[name] != first[name] for values in per_group)]
    code = "int sp_g = 0;  // the band group being shaded\n"
    for name in varying:
        code += _const_array("vec3", f"{name}_bands", [glsl_vec3(values[name]) for values in per_group])
        code += f"#define {name} {name}_bands[sp_g]\n"
    code += _const_array("mat3", "sp_to_srgb", [glsl_mat3(g.to_srgb) for g in bands.groups])
    if rgb_tables:
        code += _const_array("mat3", "sp_uplift_bands", [glsl_mat3(g.uplift_matrix) for g in bands.groups])
        code += "vec3 sp_uplift(vec3 c) { return sp_uplift_bands[sp_g] * c; }\n"
    return {name: value for name, value in first.items() if name not in varying}, code


def shade_bands(bands: Bands, reads_color: bool, mapped: bool, textured: bool = False) -> str:
    """``vec3 sp_shade_bands(sp_ShadingPoint s)``: linear sRGB from ``sp_shade`` per band group.
    ``s.Cd`` comes in as linear RGB when ``mapped`` (mapped colours: their uplift is C_d) or
    ``textured`` (the texel alone: its uplift times the material colour's bands is C_d)."""
    groups = len(bands.groups)
    code = "vec3 sp_shade_bands(sp_ShadingPoint s) {\n  vec3 rgb = vec3(0.0);\n"
    if mapped or textured:
        code += _const_array("mat3", "sp_uplift_Cd", [glsl_mat3(g.uplift_matrix) for g in bands.groups])
        code += "  vec3 Cd = s.Cd;\n"
    code += f"  for (sp_g = 0; sp_g < {groups}; ++sp_g) {{\n"
    if reads_color:
        code += ("    s.Cd = sp_uplift_Cd[sp_g] * Cd;\n" if mapped else
                 "    s.Cd = (sp_uplift_Cd[sp_g] * Cd) * sp_Cd;\n" if textured else "    s.Cd = sp_Cd;\n")
    code += "    rgb += sp_to_srgb[sp_g] * sp_shade(s);\n  }\n  return rgb;\n}\n"
    return code
