"""The GLSL of texture lookups (``vec3 sp_map_texel(vec2 uv)``, a normal or height table's
bilinear and gradient) and the float tables they read.

The texels go up as a float table (GL_RGB32F, read with ``texelFetch``, bit-exact, as VTK uploads float32 scalars)
in the shading colour space, the mip levels side by side; the wrap and the nearest / bilinear /
trilinear filters are written out here, with the arithmetic of :mod:`pipeline.detail.filtering`,
so that the float64 reference does the same lookups. Not ``vtkTexture``'s sampler: GL's
filtering is in fixed point on llvmpipe and picks mip levels by its own approximation, which a
reference could only match to a tolerance, and it would take sRGB decoding out of our hands.
"""
from __future__ import annotations

import numpy as np

from pipeline.detail.texels import Texels

#: The sampler of the colour texture's table.
TABLE = "sp_map"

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


def data_table(texels: Texels) -> np.ndarray:
    """A normal or height map's table: ``texel / 255``, no mip levels."""
    return texels.linear_data().float32()


def data_lookup_glsl(prefix: str, shape: tuple[int, int], gradient: bool = False) -> str:
    """The level, fetch and bilinear (and with ``gradient``, the height gradient) functions of
    the data table ``prefix`` (the colour texture's, renamed), wrap ``repeat``."""
    h, w = shape
    code = _WRAP_GLSL["repeat"] + _FETCH_GLSL + (_GRADIENT_GLSL if gradient else "")
    return f"const ivec3 {prefix}_levels[1] = ivec3[1](ivec3(0, {w}, {h}));\n" + code.replace("sp_map", prefix)


def texel_levels(texels: Texels, filter_: str, color_space: str) -> list:
    """The levels a lookup with ``filter_`` reads: every mip level, or level 0 alone."""
    return texels.levels(color_space) if filter_ == "mipmap" else [texels.values(color_space)]


def texel_table(texels: Texels, filter_: str, color_space: str) -> np.ndarray:
    """The table the lookup reads (float32): its levels side by side (row 0 at v = 0)."""
    levels = texel_levels(texels, filter_, color_space)
    table = np.zeros((levels[0].shape[0], sum(level.shape[1] for level in levels), 3), dtype=np.float32)
    for (offset, w, h), level in zip(_layout(levels), levels):
        if isinstance(level, np.ndarray):
            table[:h, offset:offset + w] = level
        else:
            level.float32(out=table[:h, offset:offset + w])
    return table


def texel_glsl(texels: Texels, wrap: str, filter_: str, color_space: str) -> str:
    """``vec3 sp_map_texel(vec2 uv)`` (the sampler is declared with the model's tables)."""
    layout = _layout(texel_levels(texels, filter_, color_space))
    entries = ", ".join(f"ivec3({o}, {w}, {h})" for o, w, h in layout)
    table = f"#define SP_MAP_LEVELS {len(layout)}\nconst ivec3 sp_map_levels[{len(layout)}] = ivec3[{len(layout)}]({entries});\n"
    return table + _WRAP_GLSL[wrap] + _FETCH_GLSL + _FILTER_GLSL[filter_]
