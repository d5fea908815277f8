"""Surface detail: texture lookups (wrap, nearest / bilinear / mipmap), texel images, normal and
bump maps and their frames (``∂p/∂u``, ``∂p/∂v``), texture coordinates and tangents from filters,
the reference's exact plane coordinates, and colour by data (the colormap lookup)."""
from __future__ import annotations

from benchmarks.mistakes import Mutation

FILTERING = "pipeline/detail/filtering.py"
TEXTURE_GLSL = "pipeline/detail/texture_glsl.py"
TEXELS = "pipeline/detail/texels.py"
BUDGET = "pipeline/detail/texture_budget.py"
ACTOR_TEXTURE = "pipeline/plotting/actor_texture.py"
TEXTURE = "pipeline/detail/texture.py"
NORMAL_MAP = "pipeline/detail/normal_map.py"
BUMP = "pipeline/detail/bump.py"
STEPS = "pipeline/detail/steps.py"
TANGENTS = "filters/tangents.py"
TEXTURE_MAP = "filters/texture_map.py"
TEXCOORDS = "pipeline/reference/texcoords.py"
COLORMAP = "pipeline/values/colormap.py"

MUTATIONS = [
    # -- float64 lookups (reference) ------------------------------------------------------------
    Mutation("nearest texel: u scaled by the image's height and v by its width (reference)", FILTERING,
             "i, j = _cell(_wrapped(uv, wrap) * (w, h), w, h)", "i, j = _cell(_wrapped(uv, wrap) * (h, w), w, h)"),
    Mutation("bilinear lookup: texel centres not offset by half a texel, the image shifted (reference)", FILTERING,
             "    st = _wrapped(uv, wrap) * (w, h) - 0.5\n    f = st - np.floor(st)",
             "    st = _wrapped(uv, wrap) * (w, h)\n    f = st - np.floor(st)"),
    Mutation("bilinear lookup: the upper row's u weights mirrored (reference)", FILTERING,
             "top = image[j[1], i[0]] * (1 - fu) + image[j[1], i[1]] * fu",
             "top = image[j[1], i[0]] * fu + image[j[1], i[1]] * (1 - fu)"),
    Mutation("mipmap level from the smaller of the x and y steps: grazing textures too sharp, aliased (reference)", FILTERING,
             "rho = np.maximum(np.linalg.norm(duv_dx * scale, axis=1)", "rho = np.minimum(np.linalg.norm(duv_dx * scale, axis=1)"),
    Mutation("mipmap: level rounded, not floored, so the blend weight goes negative (reference)", FILTERING,
             "k = np.minimum(np.floor(lam).astype(np.int64)", "k = np.minimum(np.rint(lam).astype(np.int64)"),
    Mutation("height gradient: ∂h/∂u scaled by the image's height, not its width (reference bump)", FILTERING,
             "du = w * ((h10 - h00)", "du = h * ((h10 - h00)"),
    Mutation("height gradient: ∂h/∂v blended along v instead of u (reference bump)", FILTERING,
             "dv = h * ((h01 - h00) * (1 - fu) + (h11 - h10) * fu)", "dv = h * ((h01 - h00) * (1 - fv) + (h11 - h10) * fv)"),
    # -- GLSL lookups and tables (GPU) ----------------------------------------------------------
    Mutation("nearest texel: u scaled by the image's height and v by its width (GPU)", TEXTURE_GLSL,
             "ivec2 ij = sp_map_cell(level, sp_map_wrap(uv) * vec2(level.yz));",
             "ivec2 ij = sp_map_cell(level, sp_map_wrap(uv) * vec2(level.zy));"),
    Mutation("wrap clamp: the index clamped one past the edge, fetching outside the image (GPU)", TEXTURE_GLSL,
             "int sp_map_index(int i, int n) { return clamp(i, 0, n - 1); }",
             "int sp_map_index(int i, int n) { return clamp(i, 0, n); }"),
    Mutation("bilinear lookup: texel centres not offset by half a texel, the image shifted (GPU)", TEXTURE_GLSL,
             "vec2 st = sp_map_wrap(uv) * vec2(level.yz) - 0.5;\n  vec2 f = st - floor(st);\n  ivec2 ij = sp_map_cell(level, st);\n  vec3 bottom",
             "vec2 st = sp_map_wrap(uv) * vec2(level.yz);\n  vec2 f = st - floor(st);\n  ivec2 ij = sp_map_cell(level, st);\n  vec3 bottom"),
    Mutation("mipmap level from the smaller of the x and y steps: grazing textures too sharp, aliased (GPU)", TEXTURE_GLSL,
             "float rho = max(length(dFdx(uv) * size)", "float rho = min(length(dFdx(uv) * size)"),
    Mutation("mipmap: the two levels blended the wrong way round (GPU)", TEXTURE_GLSL,
             "return mix(low, high, lambda - float(k));", "return mix(high, low, lambda - float(k));"),
    Mutation("height gradient scaled by the image's height along u and its width along v (GPU bump)", TEXTURE_GLSL,
             "return vec2(level.y, level.z) * vec2(mix(", "return vec2(level.z, level.y) * vec2(mix("),
    Mutation("nearest/linear texture table always sRGB-decoded, also in display mode (GPU)", TEXTURE_GLSL,
             "else [texels.values(color_space)]", 'else [texels.values("linear")]'),
    Mutation("normal and height map tables sRGB-decoded as if colours (GPU)", TEXTURE_GLSL,
             "return texels.linear_data().float32()", 'return texels.values("linear").float32()'),
    # -- texel images ----------------------------------------------------------------------------
    Mutation("image textures upside down: the file's top row taken as v = 0", TEXELS,
             "return cls(np.ascontiguousarray(pixels[::-1]))", "return cls(np.ascontiguousarray(pixels))"),
    Mutation("checker: its two colours swapped, square (0, 0) takes the second", TEXELS,
             "palette = np.stack([colors[0].pixel(), colors[1].pixel()])",
             "palette = np.stack([colors[1].pixel(), colors[0].pixel()])"),
    Mutation("texels not sRGB-decoded in linear mode: textures too bright in the midtones", TEXELS,
             '    return srgb_to_linear(encoded) if color_space == "linear" else encoded',
             "    return encoded"),
    Mutation("mip pyramid: an odd last row or column's block of three divided by two (too bright)", TEXELS,
             "image = summed / counts.reshape(shape)", "image = summed / 2.0"),
    Mutation("mip pyramid: a lone odd last row past the strips halved on its own (an extra row)", TEXELS,
             "if len(starts) > 1 and h - starts[-1] == 1:", "if False:"),
    Mutation("texture budget: the memory left never compared, a 4096² texture dies of memory", BUDGET,
             "if need > left:", "if need > left + 2**40:"),
    Mutation("texture budget: a PyVista texture wider than the GL table passes", ACTOR_TEXTURE,
             '    check_texture_size(w, h, "actor\'s texture")\n', ""),
    # -- material.texture -------------------------------------------------------------------------
    Mutation("mipmap level from the x step alone, the y step ignored (reference)", TEXTURE,
             "mip_level(steps[0], steps[1], self.texels.size)", "mip_level(steps[0], steps[0], self.texels.size)"),
    Mutation("under a texture the material's own colour is replaced by white", TEXTURE,
             'if value.get("texture") is not None and "color" not in value and "color" in fields:',
             'if value.get("texture") is not None and "color" in fields:'),
    Mutation("texture on a model that is not affine in C_d accepted under Gouraud (wrong tones, no error)", TEXTURE,
             'if interpolation != "phong" and not model.color_affine(material, color_space):',
             'if interpolation == "flat" and not model.color_affine(material, color_space):'),
    Mutation("texture with both a file and a checker accepted, the file silently ignored", TEXTURE,
             "if (self.file is None) == (self.checker is None):", "if self.file is None and self.checker is None:"),
    # -- normal maps -----------------------------------------------------------------------------
    Mutation("normal map: handedness dropped, mirrored texture coordinates flip the map's y (GPU)", NORMAL_MAP,
             "float sp_w = dot(cross(dpdu, dpdv), s.n) < 0.0 ? -1.0 : 1.0;", "float sp_w = 1.0;"),
    Mutation("normal map: handedness from ∂p/∂v × ∂p/∂u, the map's y flipped everywhere (reference)", NORMAL_MAP,
             "w = np.where(dot(np.cross(dpdu, dpdv), n) < 0, -1.0, 1.0)",
             "w = np.where(dot(np.cross(dpdv, dpdu), n) < 0, -1.0, 1.0)"),
    Mutation("normal map: strength scales z as well as x and y (GPU)", NORMAL_MAP,
             "sp_m.xy *= {self.strength!r};", "sp_m *= {self.strength!r};"),
    Mutation("normal map: strength scales z as well as x and y (reference)", NORMAL_MAP,
             "m[:, :2] *= self.strength", "m *= self.strength"),
    Mutation("normal map: t taken as ∂p/∂u without orthogonalising against n (reference)", NORMAL_MAP,
             "t = dpdu - n * dot(n, dpdu)", "t = dpdu"),
    # -- bump maps --------------------------------------------------------------------------------
    Mutation("bump: the u derivative's tilt reversed (GPU)", BUMP,
             "sp_dh.x * cross(s.n, dpdv)", "sp_dh.x * cross(dpdv, s.n)"),
    Mutation("bump: n weighted by D, not |D|: mirrored texture coordinates turn the normal inside out (reference)", BUMP,
             "tilted = unit(np.abs(d) * n", "tilted = unit(d * n"),
    Mutation("bump: heights not multiplied by scale (reference)", BUMP,
             "dh = self.scale * bilinear_gradient(", "dh = bilinear_gradient("),
    Mutation("bump with both a file and noise accepted, the file silently ignored", BUMP,
             "if (self.file is None) == (self.noise is None):", "if self.file is None and self.noise is None:"),
    # -- per-pixel steps (mipmap, reference) -------------------------------------------------------
    Mutation("mipmap steps: x quads paired from column 1, not 0, unlike GL's dFdx (reference)", STEPS,
             "pair_start=np.arange(w) & ~1", "pair_start=(np.arange(w) + 1) & ~1"),
    Mutation("mipmap steps: no fallback to the backward neighbour at a surface's edge (reference)", STEPS,
             "out = np.where(np.isfinite(quad), quad, np.where(np.isfinite(forward), forward, backward))",
             "out = np.where(np.isfinite(quad), quad, forward)"),
    # -- filters: tangents and derivatives ---------------------------------------------------------
    Mutation("∂p/∂u, ∂p/∂v: the uv determinant's sign flipped, normal and bump maps tilt the wrong way (GPU)", TANGENTS,
             "det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]\n    scale",
             "det = d2[:, 0] * d1[:, 1] - d1[:, 0] * d2[:, 1]\n    scale"),
    Mutation("∂p/∂u, ∂p/∂v: division by a zero uv determinant not guarded (NaN frames at degenerate faces)", TANGENTS,
             "inv = np.divide(1.0, det, out=np.zeros_like(det), where=ok)[:, None]", "inv = (1.0 / det)[:, None]"),
    # (texture_tangents' own mistakes are in benchmarks/mistakes/filters.py)
    # -- filters: texture_map ----------------------------------------------------------------------
    Mutation("texture_map plane: point_u and point_v swapped, u and v exchanged", TEXTURE_MAP,
             "algorithm.SetPoint1(*pu)\n            algorithm.SetPoint2(*pv_)",
             "algorithm.SetPoint1(*pv_)\n            algorithm.SetPoint2(*pu)"),
    Mutation("texture_map sphere: seam not prevented, a squeezed copy of the texture along the seam", TEXTURE_MAP,
             "AutomaticSphereGenerationOff()\n        algorithm.PreventSeamOn()",
             "AutomaticSphereGenerationOff()\n        algorithm.PreventSeamOff()"),
    Mutation("texture_map plane: collinear origin, point_u and point_v accepted", TEXTURE_MAP,
             "if np.linalg.norm(np.cross(pu - origin, pv_ - origin)) == 0:",
             "if np.linalg.norm(pu - origin) == 0 or np.linalg.norm(pv_ - origin) == 0:"),
    # -- reference: exact plane coordinates and frame ----------------------------------------------
    Mutation("plane's exact uv: its size taken as a half-width, texture shrunk to the middle (reference)", TEXCOORDS,
             "local[:, :2] / size + 0.5", "local[:, :2] / (2 * size) + 0.5"),
    Mutation("plane's exact ∂p/∂u and ∂p/∂v swapped (reference normal and bump maps)", TEXCOORDS,
             "for k in (0, 1))", "for k in (1, 0))"),
    Mutation("plane's exact ∂p/∂u, ∂p/∂v moved by the inverse transpose, as normals are (reference)", TEXCOORDS,
             "np.broadcast_to(linear @ (size * np.eye(3)[k])",
             "np.broadcast_to(np.linalg.inv(linear).T @ (size * np.eye(3)[k])"),
    # -- colour by data ------------------------------------------------------------------------------
    Mutation("colormap entry rounded instead of floored (reference)", COLORMAP,
             "np.floor((t - lo) / (hi - lo) * n)", "np.rint((t - lo) / (hi - lo) * n)"),
    Mutation("colormap: the NaN colour given linear and then decoded again, too dark (reference)", COLORMAP,
             "encoded[np.isnan(s)] = cmap.nan_color.pixel() / 255.0",
             "encoded[np.isnan(s)] = np.asarray(cmap.nan_color.linear)"),
    Mutation("colour by a vector's component: the component ignored, always x (reference and data range)", COLORMAP,
             "    return values[:, component]", "    return values[:, 0]"),
    Mutation("colormap: a constant array refused even when a range is given", COLORMAP,
             "if cmap.range is None and finite.min() == finite.max():", "if finite.min() == finite.max():"),
    Mutation("colormap: a component one past the array's last accepted", COLORMAP,
             "cmap.component >= width:", "cmap.component > width:"),
    Mutation("log_scale: the range left linear while the values are log10 (reference)", COLORMAP,
             "(_log10(s), np.log10(scalar_range))", "(_log10(s), scalar_range)"),
    Mutation("log_scale: values <= 0 taken as 1, not below the range (reference)", COLORMAP,
             "np.where(np.isnan(s), np.nan, -np.inf)", "np.where(np.isnan(s), np.nan, 0.0)"),
    Mutation("above_color: the range's top value itself counts as above (reference)", COLORMAP,
             "(cmap.above_color, t > hi)", "(cmap.above_color, t >= hi)"),
    Mutation("below_color and above_color swapped (reference)", COLORMAP,
             "((cmap.below_color, t < lo), (cmap.above_color, t > hi))", "((cmap.above_color, t < lo), (cmap.below_color, t > hi))"),
    Mutation("categories: NaN not counted as a value, one colour short of PyVista's", COLORMAP,
             "int(np.unique(s).size) if cmap.categories", "int(np.unique(s[np.isfinite(s)]).size) if cmap.categories"),
    Mutation("categories ignored: N stays n_colors (GPU and reference)", COLORMAP,
             "n_colors = int(np.unique(s).size) if cmap.categories else cmap.n_colors", "n_colors = cmap.n_colors"),
]

COVERAGE = {
    FILTERING: ["tests/test_surface_maps.py", "tests/test_textures.py", "tests/test_spectral_textures.py"],
    TEXTURE_GLSL: ["tests/test_textures.py", "tests/test_surface_maps.py"],
    TEXELS: ["tests/test_textures.py", "tests/test_surface_maps.py", "tests/test_spectral_textures.py"],
    BUDGET: ["tests/test_texture_images.py"],
    ACTOR_TEXTURE: ["tests/test_texture_images.py", "tests/test_actor_textures.py"],
    TEXTURE: ["tests/test_textures.py", "tests/test_hostile_values.py", "tests/test_spectral_textures.py",
              "tests/test_actor_textures.py"],
    NORMAL_MAP: ["tests/test_surface_maps.py"],
    BUMP: ["tests/test_surface_maps.py", "tests/test_textures.py"],
    STEPS: ["tests/test_textures.py"],
    TANGENTS: ["tests/test_models_inputs.py", "tests/test_surface_maps.py", "tests/test_lobe.py"],
    TEXTURE_MAP: ["tests/test_textures.py", "tests/test_surface_maps.py"],
    TEXCOORDS: ["tests/test_textures.py", "tests/test_surface_maps.py", "tests/test_spectral_textures.py"],
    COLORMAP: ["tests/test_colormap_options.py", "tests/test_colormap.py", "tests/test_textures.py", "tests/test_spectral.py"],
}
