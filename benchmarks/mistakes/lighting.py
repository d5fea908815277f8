"""Mistakes in the lighting models (pipeline/lighting/): each model's GLSL and its float64 NumPy
reference mutated separately, so that a slip on one side only is what the GPU-vs-reference
tests must catch; plus the shared pieces (frame, facing, MERL tables, tabulation,
fluorescence's matrices, the float64 evaluation loop, the sRGB decode in GLSL)."""
from __future__ import annotations

from benchmarks.mistakes import Mutation

LAMBERT = "pipeline/lighting/lambert.py"
SPECULAR = "pipeline/lighting/specular.py"
PHONG = "pipeline/lighting/phong.py"
BLINN = "pipeline/lighting/blinn_phong.py"
GOOCH = "pipeline/lighting/gooch.py"
METAL = "pipeline/lighting/gooch_metal.py"
WARD = "pipeline/lighting/anisotropic.py"
MEASURED = "pipeline/lighting/measured.py"
MERL = "pipeline/lighting/merl.py"
TABULATE = "pipeline/lighting/tabulate.py"
UNLIT = "pipeline/lighting/unlit.py"
FRAME = "pipeline/lighting/frame.py"
FLUORESCENCE = "pipeline/lighting/fluorescence.py"
EVALUATE = "pipeline/lighting/evaluate.py"
SHADING_POINT = "pipeline/lighting/shading_point.py"
FACING = "pipeline/lighting/facing.py"
SRGB_GLSL = "pipeline/lighting/srgb_glsl.py"

MUTATIONS = [
    # -- lambert ---------------------------------------------------------------------------------
    # (from the old list, benchmarks/mutations.py)
    Mutation("k_d 2 % high on the GPU", LAMBERT,
             'DIFFUSE_COLOR_GLSL = "sp_kd * s.Cd"', 'DIFFUSE_COLOR_GLSL = "1.02 * sp_kd * s.Cd"'),
    Mutation("k_d 2 % high in the float64 reference", LAMBERT,
             "return L.E * params.diffuse * s.Cd", "return 1.02 * L.E * params.diffuse * s.Cd"),
    Mutation("lambert: n·l not clamped on the GPU (a light behind the surface darkens what others light)", LAMBERT,
             "{ return max(dot(s.n, L.l), 0.0); }", "{ return dot(s.n, L.l); }"),
    Mutation("lambert: n·l not clamped in the reference (a light behind subtracts)", LAMBERT,
             "s.Cd * np.maximum(dot(s.n, L.l), 0.0)", "s.Cd * dot(s.n, L.l)"),
    Mutation("lambert: ambient term not tinted by the surface colour (GPU)", LAMBERT,
             "return sp_ka * s.Cd * sp_ambient;", "return sp_ka * sp_ambient;"),
    Mutation("lambert: ambient term not tinted by the surface colour (reference)", LAMBERT,
             "return params.ambient * s.Cd * ambient", "return params.ambient * ambient"),
    Mutation("lambert: k_a up to 0.1 (the default) compiles no ambient code on the GPU", LAMBERT,
             "return ambient_on and params.ambient > 0", "return ambient_on and params.ambient > 0.1"),

    # -- specular (phong, blinn_phong, gooch's highlight) ------------------------------------------
    Mutation("shininess 2 % high on the GPU", SPECULAR,
             "sp_pow(sp_lobe(s.n, L.l, s.v), sp_shininess)", "sp_pow(sp_lobe(s.n, L.l, s.v), 1.02 * sp_shininess)"),
    Mutation("specular: shininess 2 % high in the reference", SPECULAR,
             "np.maximum(lobe(s.n, L.l, s.v), 0.0), params.shininess)",
             "np.maximum(lobe(s.n, L.l, s.v), 0.0), 1.02 * params.shininess)"),
    Mutation("specular: highlight guarded by n·v instead of n·l on the GPU (highlights from lights behind)", SPECULAR,
             "return dot(s.n, L.l) > 0.0 ? sp_pow(", "return dot(s.n, s.v) > 0.0 ? sp_pow("),
    Mutation("specular: n·l > 0 guard dropped in the reference (highlights from lights behind)", SPECULAR,
             "return (dot(s.n, L.l) > 0) * L.E * params.specular", "return L.E * params.specular"),
    Mutation("specular: |lobe| instead of max(lobe, 0) in the reference (a second highlight opposite the first)",
             SPECULAR, "np.power(np.maximum(lobe(s.n, L.l, s.v), 0.0),", "np.power(np.abs(lobe(s.n, L.l, s.v)),"),
    Mutation("specular: C_s uniform left sRGB-encoded in a linear render (GPU)", SPECULAR,
             'values["sp_Cs"] = tuple(float(c) for c in params.specular_rgb.values(color_space))',
             'values["sp_Cs"] = tuple(float(c) for c in params.specular_rgb.values("display"))'),
    Mutation("specular: default highlight colour is the surface colour, not white (plastic looks metal)", SPECULAR,
             "return self.specular_color or WHITE", "return self.specular_color or self.color"),

    # -- phong, blinn_phong ----------------------------------------------------------------------
    Mutation("phong: factor 2 dropped from r·v on the GPU", PHONG,
             "return 2.0 * dot(n, l) * dot(n, v) - dot(l, v);", "return dot(n, l) * dot(n, v) - dot(l, v);"),
    Mutation("phong: mirror direction reflected the wrong way in the reference (l − 2(n·l)n)", PHONG,
             "return dot(2.0 * dot(n, l) * n - l, v)", "return dot(l - 2.0 * dot(n, l) * n, v)"),
    Mutation("blinn_phong: half vector not normalised on the GPU (‖l + v‖ taken as 2)", BLINN,
             "(dot(n, l) + dot(n, v)) / len_h : 0.0;", "(dot(n, l) + dot(n, v)) / 2.0 : 0.0;"),
    Mutation("blinn_phong: v·h instead of n·h in the reference (right only where v = n)", BLINN,
             "return np.divide(dot(n, h), length,", "return np.divide(dot(v, h), length,"),

    # -- gooch -------------------------------------------------------------------------------------
    Mutation("Gooch β 2 % high on the GPU", GOOCH,
             "vec3 k_warm = sp_yellow + sp_beta * C;", "vec3 k_warm = sp_yellow + 1.02 * sp_beta * C;"),
    Mutation("gooch: α and β swapped in the reference tones", GOOCH,
             "t * (yellow + params.beta * C) + (1.0 - t) * (blue + params.alpha * C)",
             "t * (yellow + params.alpha * C) + (1.0 - t) * (blue + params.beta * C)"),
    Mutation("gooch: blend weight t clamped at n·l = 0 on the GPU (the unlit half all one cool-warm mix)", GOOCH,
             "float t = 0.5 * (1.0 + n_dot_l);", "float t = 0.5 * (1.0 + max(n_dot_l, 0.0));"),
    Mutation("gooch: blue and yellow tones swapped in the reference", GOOCH,
             "blue, yellow = tones(params, color_space)\n    t = 0.5", "yellow, blue = tones(params, color_space)\n    t = 0.5"),
    Mutation("gooch: tone-space encode with exponent 1/2.2 instead of 1/2.4 (GPU)", GOOCH,
             "1.055 * pow(x, vec3(1.0 / 2.4)) - 0.055", "1.055 * pow(x, vec3(1.0 / 2.2)) - 0.055"),
    Mutation("gooch: tone-space encode takes the decode threshold 0.04045 for its straight segment (GPU)", GOOCH,
             "vec3(lessThanEqual(x, vec3(0.0031308)))", "vec3(lessThanEqual(x, vec3(0.04045)))"),
    Mutation("gooch: highlight not scaled by the key light's E (GPU)", GOOCH,
             "+ L.E * ({specular_color_glsl(metal=False)}) * sp_specular(s, L);",
             "+ ({specular_color_glsl(metal=False)}) * sp_specular(s, L);"),
    Mutation("gooch: a spectral render's display tones blend on sRGB-encoded band values", GOOCH,
             'isinstance(color_space, str) and color_space == "linear"', 'color_space != "display"'),

    # -- gooch_metal -------------------------------------------------------------------------------
    Mutation("gooch_metal: the stripe after the last does not wrap to the first (GPU)", METAL,
             "sp_stripes[(i + 1) % {STRIPES}]", "sp_stripes[i + 1]"),
    Mutation("gooch_metal: stripe interpolation weights swapped in the reference", METAL,
             "banded = (1 - (k - np.floor(k))) * stripes[i] + (k - np.floor(k)) * stripes[(i + 1) % STRIPES]",
             "banded = (k - np.floor(k)) * stripes[i] + (1 - (k - np.floor(k))) * stripes[(i + 1) % STRIPES]"),
    Mutation("gooch_metal: stripe index rounded instead of floored (GPU)", METAL,
             "int i = int(floor(k)) % {STRIPES};", "int i = int(k + 0.5) % {STRIPES};"),
    Mutation("gooch_metal: the curvature weight q dropped from the band fade (GPU)", METAL,
             "float w = wq * smoothstep(", "float w = smoothstep("),
    Mutation("gooch_metal: band fade measured on the light's off-axis part, not the normal's (reference)", METAL,
             "smoothstep(*FADE, np.linalg.norm(n - a * dot(n, a), axis=1, keepdims=True))",
             "smoothstep(*FADE, np.linalg.norm(l - a * dot(l, a), axis=1, keepdims=True))"),
    Mutation("gooch_metal: φ's sign flipped (cross product order) in the reference: stripes mirrored", METAL,
             "np.arctan2(dot(np.cross(l_perp, n_perp), a)", "np.arctan2(dot(np.cross(n_perp, l_perp), a)"),
    Mutation("gooch_metal: the white stripe is stripe 1, not the one facing the light", METAL,
             "    s[0] = 1.0\n", "    s[1] = 1.0\n"),
    Mutation("gooch_metal: mean stripe on the GPU taken without the white stripe (caps and fades)", METAL,
             '"sp_stripe_mean": float(values.mean())', '"sp_stripe_mean": float(values[1:].mean())'),
    Mutation("gooch_metal: q from |k1| − |k2| (saddles lose their milling direction)", METAL,
             "q = np.divide(k1 - k2, total,", "q = np.divide(np.abs(k1) - np.abs(k2), total,"),

    # -- anisotropic (Ward) ------------------------------------------------------------------------
    Mutation("Ward lobe 2 % low on the GPU", WARD,
             "float denominator = max(4.0 *", "float denominator = max(4.08 *"),
    Mutation("Ward lobe: n·v guard dropped (GPU)", WARD,
             "if (nl <= 0.0 || nv <= 0.0) return 0.0;", "if (nl <= 0.0) return 0.0;"),
    Mutation("Ward lobe: n·v guard dropped (reference)", WARD,
             "lit = (nl > 0) & (nv > 0)", "lit = nl > 0"),
    Mutation("Ward lobe: (h·n) not squared in the exponent (GPU)", WARD,
             "exp(-(ht * ht + hb * hb) / (hn * hn))", "exp(-(ht * ht + hb * hb) / hn)"),
    Mutation("Ward lobe: α_x and α_y swapped in the reference (highlight turned 90°)", WARD,
             "ax, ay = params.roughness", "ay, ax = params.roughness"),
    Mutation("Ward lobe: the specular part not multiplied by n·l (GPU)", WARD,
             "return L.E * max(dot(s.n, L.l), 0.0) * (sp_kd * s.Cd + sp_ks * {color} * sp_ward(s, L.l));",
             "return L.E * (max(dot(s.n, L.l), 0.0) * sp_kd * s.Cd + sp_ks * {color} * sp_ward(s, L.l));"),
    Mutation("Ward lobe: divided by 4π·α_x·α_y (Ward's own normalisation, not ×π) in the reference", WARD,
             "np.maximum(4 * ax * ay * np.sqrt(", "np.maximum(4 * np.pi * ax * ay * np.sqrt("),
    Mutation("anisotropic with specular 0: n·l not clamped on the GPU", WARD,
             "{ return L.E * max(dot(s.n, L.l), 0.0) * sp_kd * s.Cd; }", "{ return L.E * dot(s.n, L.l) * sp_kd * s.Cd; }"),
    Mutation("anisotropic: a metal's highlight takes the material colour, not the per-point C_d (reference)", WARD,
             "specular_color = s.Cd if params.metal else params.specular_rgb.values(color_space)",
             "specular_color = params.specular_rgb.values(color_space)"),
    Mutation("anisotropic: tangent: curvature follows the minimum curvature direction", WARD,
             'return TangentField("curvature_max")', 'return TangentField("curvature_min")'),

    # -- measured ----------------------------------------------------------------------------------
    Mutation("MERL φ_d measured from the wrong axis", MEASURED,
             "float phi_d = atan(dot(l, y), dot(l, x));", "float phi_d = atan(dot(l, x), dot(l, y));"),
    Mutation("measured: n·v guard dropped on the GPU", MEASURED,
             "if (nl <= 0.0 || nv <= 0.0) return vec3(0.0);", "if (nl <= 0.0) return vec3(0.0);"),
    Mutation("measured: θ_h binned linearly, not by its square root (GPU)", MEASURED,
             "floor({merl.THETA_H}.0 * sqrt(theta_h / {math.pi / 2!r}))", "floor({merl.THETA_H}.0 * theta_h / {math.pi / 2!r})"),
    Mutation("measured: negative φ_d folded to −φ_d, not φ_d + π (GPU)", MEASURED,
             "else if (phi_d < 0.0) phi_d += {math.pi!r};", "else if (phi_d < 0.0) phi_d = -phi_d;"),
    Mutation("measured: texture row θ_d·90 + θ_h instead of θ_h·90 + θ_d (GPU)", MEASURED,
             "ivec2(i_p, i_h * {merl.THETA_D} + i_d)", "ivec2(i_p, i_d * {merl.THETA_H} + i_h)"),
    Mutation("measured: π dropped from π·f·(n·l) in the reference", MEASURED,
             "np.where(lit, L.E * np.pi * f * nl, 0.0)", "np.where(lit, L.E * f * nl, 0.0)"),
    Mutation("measured: table values not converted into the shading colour space (reference)", MEASURED,
             "f = shading_triple(merl.lookup(params.table(), s.n, L.l, s.v), color_space)",
             "f = merl.lookup(params.table(), s.n, L.l, s.v)"),

    # -- merl (file format, bins, reference lookup) --------------------------------------------------
    Mutation("MERL: green and blue scale factors swapped (1.66 for green)", MERL,
             "SCALE = np.array([1.0 / 1500.0, 1.15 / 1500.0, 1.66 / 1500.0])",
             "SCALE = np.array([1.0 / 1500.0, 1.66 / 1500.0, 1.15 / 1500.0])"),
    Mutation("MERL: values read as interleaved RGB triples, not three blocks", MERL,
             "rgb = values.reshape(3, ENTRIES).T * SCALE", "rgb = values.reshape(ENTRIES, 3) * SCALE"),
    Mutation("MERL: negative (unmeasured) entries kept, not zeroed", MERL,
             "table = np.maximum(rgb, 0.0).reshape(", "table = rgb.reshape("),
    Mutation("MERL: negative φ_d folded to −φ_d, not φ_d + π (reference)", MERL,
             "np.where(phi_d < 0.0, phi_d + np.pi, phi_d)", "np.where(phi_d < 0.0, -phi_d, phi_d)"),
    Mutation("MERL: half-vector frame's x = h × y instead of y × h (reference)", MERL,
             "x = np.cross(y, h)", "x = np.cross(h, y)"),
    Mutation("MERL: θ_d bin rounded, not floored (reference)", MERL,
             "np.floor(THETA_D * theta_d / (np.pi / 2))", "np.rint(THETA_D * theta_d / (np.pi / 2))"),
    Mutation("MERL: φ_d bin taken mod 180, so φ_d = π lands in bin 0 (reference)", MERL,
             "np.clip(np.floor(PHI_D * phi_d / np.pi), 0, PHI_D - 1)", "(np.floor(PHI_D * phi_d / np.pi) % PHI_D)"),
    Mutation("MERL tabulation: θ_h bin centres not squared (tables evaluated at the wrong half angle)", MERL,
             "theta_h = ((ih + 0.5) / THETA_H) ** 2 * (np.pi / 2)", "theta_h = (ih + 0.5) / THETA_H * (np.pi / 2)"),
    Mutation("MERL tabulation: φ_d at the bins' lower edges, not their centres", MERL,
             "phi_d = (ip + 0.5) / PHI_D * np.pi", "phi_d = ip / PHI_D * np.pi"),
    Mutation("MERL tabulation: entries with the viewer below the surface not zeroed", MERL,
             "np.where(((l[:, 2] > 0) & (v[:, 2] > 0))[:, None]", "np.where((l[:, 2] > 0)[:, None]"),

    # -- tabulate ------------------------------------------------------------------------------------
    Mutation("tabulate: f not divided by π (a tabulated material π times too bright)", TABULATE,
             "cosine = np.pi * l[:, 2:3]", "cosine = l[:, 2:3]"),
    Mutation("tabulate: the table built from the sRGB-encoded colour", TABULATE,
             'cd = params.color.values("linear")', 'cd = params.color.values("display")'),
    Mutation("tabulate: the ambient term left in the table", TABULATE,
             '"linear", np.zeros(3))  # no ambient', '"linear", np.ones(3))  # no ambient'),
    Mutation("tabulate: an anisotropic material with α_x < α_y accepted as isotropic", TABULATE,
             "params.roughness[0] != params.roughness[1]", "params.roughness[0] > params.roughness[1]"),

    # -- unlit -------------------------------------------------------------------------------------
    Mutation("unlit: colour decoded a second time on the GPU", UNLIT,
             "{ return s.Cd; }", "{ return pow(s.Cd, vec3(2.2)); }"),
    Mutation("unlit: reference colour scaled by the ambient light", UNLIT,
             "return s.Cd.copy()", "return s.Cd * ambient"),

    # -- frame -------------------------------------------------------------------------------------
    Mutation("frame: tangent not orthogonalised against n on the GPU", FRAME,
             "return normalize(u);", "return normalize(t);"),
    Mutation("frame: fallback axis tie x/y broken towards y on the GPU", FRAME,
             "vec3 a = m.x <= m.y + {AXIS_TIE:.1e} &&", "vec3 a = m.x < m.y &&"),
    Mutation("frame: orthogonalised tangent not normalised (reference)", FRAME,
             "u / np.maximum(length, 1e-300), unit(np.cross(n, a))", "u, unit(np.cross(n, a))"),
    Mutation("frame: fallback axis tie y/z broken towards z (reference)", FRAME,
             "np.where(m[:, 1] <= m[:, 2] + AXIS_TIE, 1, 2)", "np.where(m[:, 1] < m[:, 2], 1, 2)"),
    Mutation("frame: a tangent within 1 % of n taken as parallel (fallback 100× too eager)", FRAME,
             "PARALLEL_TANGENT = 1e-4", "PARALLEL_TANGENT = 1e-2"),

    # -- fluorescence ------------------------------------------------------------------------------
    Mutation("fluorescence: re-radiation at the absorbed wavelength itself allowed (diagonal kept)", FLUORESCENCE,
             "np.tril(fl.quantum_yield * np.outer(e / e.sum(), a), k=-1)", "np.tril(fl.quantum_yield * np.outer(e / e.sum(), a), k=0)"),
    Mutation("fluorescence: absorption and emission swapped in D", FLUORESCENCE,
             "np.outer(e / e.sum(), a)", "np.outer(a, e / e.sum())"),
    Mutation("fluorescence: band matrix's D65 ratio inverted (in over out)", FLUORESCENCE,
             "mean_out * bands.daylight[None, :] / bands.daylight[:, None]",
             "mean_out * bands.daylight[:, None] / bands.daylight[None, :]"),
    Mutation("fluorescence: upsampling basis not weighted by D65 (RGB white no longer upsamples to D65)", FLUORESCENCE,
             "weighted = d65[:, None] * basis", "weighted = basis"),
    Mutation("fluorescence: an emission with no power in range not refused (NaN)", FLUORESCENCE,
             "return bool(fl.emission.values[grid_rows(lo, hi)].sum() > 0)",
             "return bool(fl.emission.values[grid_rows(lo, hi)].sum() >= 0)"),

    # -- evaluate ----------------------------------------------------------------------------------
    Mutation("evaluate: the direction field not made unit before the model (gooch_metal's axis)", EVALUATE,
             't=unit(t) if t is not None and "tangent" in needs', 't=t if t is not None and "tangent" in needs'),
    Mutation("evaluate: the shading frame built before the surface stage (ignores normal and bump maps)", EVALUATE,
             '    if stage is not None:\n        s = stage(s)\n    return shading_frame(s) if "frame" in needs else s\n',
             '    s = shading_frame(s) if "frame" in needs else s\n    return stage(s) if stage is not None else s\n'),
    Mutation("evaluate: key-light models (gooch, gooch_metal) given no light in the reference", EVALUATE,
             'if model.lights != "none":', 'if model.lights == "each":'),

    # -- shading_point, facing ---------------------------------------------------------------------
    Mutation("shading point: flipped() keeps n (two-sided back faces per vertex or face lit as front)", SHADING_POINT,
             "return ShadingPoint(-self.n, self.p, self.v,", "return ShadingPoint(self.n, self.p, self.v,"),
    Mutation("facing: one-sided objects' back faces shaded with −n too", FACING,
             "return bool(two_sided)", "return True"),
    Mutation("facing: the GPU's one-sided un-negation emitted for two-sided objects instead", FACING,
             'return "" if flips_back_faces(two_sided) else', 'return "" if not flips_back_faces(two_sided) else'),
    Mutation("facing: the ray-cast reference flips back faces of one-sided objects", FACING,
             "np.where(flipped(back, two_sided)[:, None], -n, n)", "np.where(np.asarray(back, dtype=bool)[:, None], -n, n)"),

    # -- sRGB decode in GLSL (gooch's tone space, mapped and edge colours) ---------------------------
    Mutation("GLSL sRGB decode: exponent 2.2 instead of 2.4", SRGB_GLSL,
             "pow((c + 0.055) / 1.055, vec3(2.4))", "pow((c + 0.055) / 1.055, vec3(2.2))"),
    Mutation("GLSL sRGB decode: straight segment up to the encode threshold 0.0031308", SRGB_GLSL,
             "vec3({DECODE_THRESHOLD:.9g})", "vec3(0.0031308)"),
]

COVERAGE = {
    LAMBERT: ["tests/test_hand_values.py", "tests/test_lobe.py", "tests/test_lighting_reference.py", "tests/test_spectral.py",
              "tests/test_random_scenes.py"],
    SPECULAR: ["tests/test_hand_values.py", "tests/test_lobe.py", "tests/test_lighting_reference.py", "tests/test_models_gpu.py",
               "tests/test_spectral.py"],
    PHONG: ["tests/test_hand_values.py", "tests/test_lobe.py", "tests/test_lighting_reference.py"],
    BLINN: ["tests/test_hand_values.py", "tests/test_lobe.py", "tests/test_lighting_reference.py"],
    GOOCH: ["tests/test_models_hand_values.py", "tests/test_gooch_paper.py", "tests/test_models_gpu.py", "tests/test_srgb_decode.py",
            "tests/test_spectral.py"],
    METAL: ["tests/test_models_hand_values.py", "tests/test_gooch_paper.py", "tests/test_models_gpu.py", "tests/test_random_scenes.py"],
    WARD: ["tests/test_models_hand_values.py", "tests/test_lobe.py", "tests/test_models_gpu.py", "tests/test_spectral.py",
           "tests/test_random_scenes.py"],
    MEASURED: ["tests/test_merl_brdfread.py", "tests/test_models_hand_values.py", "tests/test_models_gpu.py", "tests/test_tabulate.py",
               "tests/test_spectral.py"],
    MERL: ["tests/test_models_hand_values.py", "tests/test_merl_brdfread.py", "tests/test_tabulate.py", "tests/test_models_gpu.py",
           "tests/test_models_inputs.py"],
    TABULATE: ["tests/test_tabulate.py", "tests/test_random_scenes.py"],
    UNLIT: ["tests/test_colormap.py", "tests/test_lighting_reference.py", "tests/test_spectral.py"],
    FRAME: ["tests/test_models_hand_values.py", "tests/test_lobe.py", "tests/test_models_gpu.py", "tests/test_random_scenes.py"],
    FLUORESCENCE: ["tests/test_fluorescence.py", "tests/test_material_object.py", "tests/test_lobe.py"],
    EVALUATE: ["tests/test_lobe.py", "tests/test_lighting_reference.py", "tests/test_models_gpu.py", "tests/test_surface_maps.py",
               "tests/test_random_scenes.py"],
    SHADING_POINT: ["tests/test_interpolation.py", "tests/test_models_gpu.py", "tests/test_random_scenes.py"],
    FACING: ["tests/test_lighting_reference.py", "tests/test_models_gpu.py", "tests/test_interpolation.py", "tests/test_random_scenes.py"],
    SRGB_GLSL: ["tests/test_srgb_decode.py", "tests/test_gooch_paper.py", "tests/test_colormap.py"],
}
