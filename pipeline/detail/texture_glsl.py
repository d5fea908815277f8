"""The GLSL of the surface stage: texture lookups (``vec3 <table>_texel(vec2 uv)``), the tables
they read, and ``sp_surface_inputs``, which fills and perturbs the record.

The texels go up as a float table (GL_RGB32F, read with ``texelFetch``, bit-exact, as VTK uploads float32 scalars)
in the shading colour space, the mip levels side by side; the wrap and the nearest / bilinear /
trilinear filters are written out here, with the arithmetic of :mod:`pipeline.values.texture`,
so that the float64 reference does the same lookups. Not ``vtkTexture``'s sampler: GL's
filtering is in fixed point on llvmpipe and picks mip levels by its own approximation, which a
reference could only match to a tolerance, and it would take sRGB decoding out of our hands.
"""
from __future__ import annotations

import numpy as np

from pipeline.lighting.base import ShaderTexture
from pipeline.detail.inputs import SurfaceInputs, TextureInput
from pipeline.values.texture import Texels

#: The samplers of the colour texture's, normal map's and height map's tables.
TABLE, NORMAL_TABLE, HEIGHT_TABLE = "sp_map", "sp_nmap", "sp_hmap"

_WRAP_GLSL = {
    "repeat": """\
vec2 sp_map_wrap(vec2 uv) { return uv - floor(uv); }
int sp_map_index(int i, int n) { return i < 0 ? n - 1 : (i >= n ? 0 : i); }
""",
    "clamp": """\
vec2 sp_map_wrap(vec2 uv) { return uv; }
int sp_map_index(int i, int n) { return clamp(i, 0, n - 1); }
""",
}

# A texel index is kept within one past either end before it becomes an int (a clamped uv can
# be anything); ivec3 level = (column offset, width, height) in the table.
_FETCH_GLSL = """\
vec3 sp_map_fetch(ivec3 level, int i, int j) {
  return texelFetch(sp_map, ivec2(level.x + sp_map_index(i, level.y), sp_map_index(j, level.z)), 0).rgb;
}
ivec2 sp_map_cell(ivec3 level, vec2 st) { return ivec2(clamp(floor(st), vec2(-1.0), vec2(level.yz))); }
vec3 sp_map_nearest(ivec3 level, vec2 uv) {
  ivec2 ij = sp_map_cell(level, sp_map_wrap(uv) * vec2(level.yz));
  return sp_map_fetch(level, ij.x, ij.y);
}
vec3 sp_map_bilinear(ivec3 level, vec2 uv) {
  vec2 st = sp_map_wrap(uv) * vec2(level.yz) - 0.5;
  vec2 f = st - floor(st);
  ivec2 ij = sp_map_cell(level, st);
  vec3 bottom = mix(sp_map_fetch(level, ij.x, ij.y), sp_map_fetch(level, ij.x + 1, ij.y), f.x);
  vec3 top = mix(sp_map_fetch(level, ij.x, ij.y + 1), sp_map_fetch(level, ij.x + 1, ij.y + 1), f.x);
  return mix(bottom, top, f.y);
}
"""

_FILTER_GLSL = {
    "nearest": "vec3 sp_map_texel(vec2 uv) { return sp_map_nearest(sp_map_levels[0], uv); }\n",
    "linear": "vec3 sp_map_texel(vec2 uv) { return sp_map_bilinear(sp_map_levels[0], uv); }\n",
    # λ = log2 ρ from the pixel's uv steps in level-0 texels; log2(0) = −inf clamps to level 0
    "mipmap": """\
vec3 sp_map_texel(vec2 uv) {
  vec2 size = vec2(sp_map_levels[0].yz);
  float rho = max(length(dFdx(uv) * size), length(dFdy(uv) * size));
  float lambda = clamp(log2(rho), 0.0, float(SP_MAP_LEVELS - 1));
  int k = min(int(floor(lambda)), max(SP_MAP_LEVELS - 2, 0));
  vec3 low = sp_map_bilinear(sp_map_levels[k], uv);
  vec3 high = sp_map_bilinear(sp_map_levels[min(k + 1, SP_MAP_LEVELS - 1)], uv);
  return mix(low, high, lambda - float(k));
}
""",
}


def _layout(levels: list[np.ndarray]) -> list[tuple[int, int, int]]:
    """(column offset, width, height) of each level in the table."""
    out, offset = [], 0
    for level in levels:
        out.append((offset, level.shape[1], level.shape[0]))
        offset += level.shape[1]
    return out


# The derivative of the bilinear surface of channel 0 (a height map), per unit of u and v.
_GRADIENT_GLSL = """\
vec2 sp_map_gradient(ivec3 level, vec2 uv) {
  vec2 st = sp_map_wrap(uv) * vec2(level.yz) - 0.5;
  vec2 f = st - floor(st);
  ivec2 ij = sp_map_cell(level, st);
  float h00 = sp_map_fetch(level, ij.x, ij.y).r, h10 = sp_map_fetch(level, ij.x + 1, ij.y).r;
  float h01 = sp_map_fetch(level, ij.x, ij.y + 1).r, h11 = sp_map_fetch(level, ij.x + 1, ij.y + 1).r;
  return vec2(level.y, level.z) * vec2(mix(h10 - h00, h11 - h01, f.y), mix(h01 - h00, h11 - h10, f.x));
}
"""


def _levels_glsl(prefix: str, shape: tuple[int, int]) -> str:
    h, w = shape
    return f"const ivec3 {prefix}_levels[1] = ivec3[1](ivec3(0, {w}, {h}));\n"


def data_table(name: str, texels: Texels) -> ShaderTexture:
    """A normal or height map's table: ``texel / 255``, no mip levels."""
    return ShaderTexture(name, texels.linear_data().astype(np.float32))


def stage_glsl(inputs: SurfaceInputs, color_space: str) -> str:
    """The lookups of ``inputs`` and ``void sp_surface_inputs(inout sp_ShadingPoint s, vec2 uv,
    vec3 dpdu, vec3 dpdv)``: ``C_d`` times the texel, then ``n`` perturbed in the frame (a
    vertex whose frame is degenerate keeps its normal)."""
    code, body = "", ""
    if inputs.texture is not None:
        code += texture_glsl(inputs.texture, color_space)
        body += "  s.Cd *= sp_map_texel(uv);\n"
    if inputs.normal_map is not None:
        n = inputs.normal_map
        code += _levels_glsl(NORMAL_TABLE, n.texels.data.shape[:2]) + _lookup(NORMAL_TABLE, "repeat")
        body += f"""\
  vec3 sp_t = dpdu - s.n * dot(s.n, dpdu);
  if (dot(sp_t, sp_t) > 0.0) {{  // MikkTSpace-style frame: t from dp/du, b = w (n x t)
    sp_t = normalize(sp_t);
    float sp_w = dot(cross(dpdu, dpdv), s.n) < 0.0 ? -1.0 : 1.0;
    vec3 sp_m = 2.0 * sp_nmap_bilinear(sp_nmap_levels[0], uv) - 1.0;
    sp_m.xy *= {n.strength!r};
    s.n = sp_unit_normal(sp_m.x * sp_t + sp_m.y * (sp_w * cross(s.n, sp_t)) + sp_m.z * s.n);
  }}
"""
    if inputs.bump is not None:
        code += _levels_glsl(HEIGHT_TABLE, inputs.bump.texels.data.shape[:2]) + _lookup(HEIGHT_TABLE, "repeat", gradient=True)
        body += f"""\
  vec2 sp_dh = {inputs.bump.scale!r} * sp_hmap_gradient(sp_hmap_levels[0], uv);
  float sp_D = dot(s.n, cross(dpdu, dpdv));  // Blinn 1978: n' ~ (p_u x p_v) + h_u (n x p_v) + h_v (p_u x n)
  if (sp_D != 0.0) {{
    s.n = sp_unit_normal(abs(sp_D) * s.n + sign(sp_D) * (sp_dh.x * cross(s.n, dpdv) + sp_dh.y * cross(dpdu, s.n)));
  }}
"""
    return code + "void sp_surface_inputs(inout sp_ShadingPoint s, vec2 uv, vec3 dpdu, vec3 dpdv) {\n" + body + "}\n"


def _lookup(prefix: str, wrap: str, gradient: bool = False) -> str:
    """The fetch and bilinear functions of table ``prefix`` (the colour texture's, renamed)."""
    code = _WRAP_GLSL[wrap] + _FETCH_GLSL + (_GRADIENT_GLSL if gradient else "")
    return code.replace("sp_map", prefix)


def stage_tables(inputs: SurfaceInputs, color_space: str) -> tuple[ShaderTexture, ...]:
    """The tables :func:`stage_glsl` reads."""
    tables = () if inputs.texture is None else (texel_table(inputs.texture, color_space),)
    if inputs.normal_map is not None:
        tables += (data_table(NORMAL_TABLE, inputs.normal_map.texels),)
    if inputs.bump is not None:
        tables += (data_table(HEIGHT_TABLE, inputs.bump.texels),)
    return tables


def texel_table(texture: TextureInput, color_space: str) -> ShaderTexture:
    """The table the lookup reads: level 0 alone, or every mip level side by side (row 0 at v = 0)."""
    levels = texture.texels.levels(color_space) if texture.filter == "mipmap" else [texture.texels.values(color_space)]
    table = np.zeros((levels[0].shape[0], sum(level.shape[1] for level in levels), 3), dtype=np.float32)
    for (offset, w, h), level in zip(_layout(levels), levels):
        table[:h, offset:offset + w] = level
    return ShaderTexture(TABLE, table)


def texture_glsl(texture: TextureInput, color_space: str) -> str:
    """``vec3 sp_map_texel(vec2 uv)`` for ``texture`` (the sampler is declared with the model's tables)."""
    levels = texture.texels.levels(color_space) if texture.filter == "mipmap" else [texture.texels.values(color_space)]
    layout = _layout(levels)
    entries = ", ".join(f"ivec3({o}, {w}, {h})" for o, w, h in layout)
    table = f"#define SP_MAP_LEVELS {len(layout)}\nconst ivec3 sp_map_levels[{len(layout)}] = ivec3[{len(layout)}]({entries});\n"
    return table + _WRAP_GLSL[texture.wrap] + _FETCH_GLSL + _FILTER_GLSL[texture.filter]
