"""Spectral rendering: spectra and bands (normalisation, D65 weighting, band edges, padding),
the uplift of RGB colours, the band GLSL (``banded``, ``shade_bands``) and the composer's
spectral branch, the reference's band loop, illuminant and blackbody colours, lamp spectra and
fluorescence's spectral inputs."""
from __future__ import annotations

from benchmarks.mistakes import Mutation

SPECTRA = "pipeline/values/spectra.py"
BANDS = "pipeline/shaders/bands.py"
COMPOSE = "pipeline/shaders/compose.py"
SHADE = "pipeline/reference/shade.py"
COLORS = "pipeline/values/colors.py"
FLUORESCENCE = "pipeline/values/fluorescence.py"

MUTATIONS = [
    # -- spectra and bands (GPU and reference alike) ------------------------------------------
    Mutation("spectral: bands converted without the D65 weight (GPU and reference alike)", SPECTRA,
             "return xyz_to_srgb() @ (self.cmf * self.daylight[:, None]).T", "return xyz_to_srgb() @ self.cmf.T"),
    Mutation("spectral: a light normalised by its total power, not by Σ S·ȳ", SPECTRA,
             "y = float(s @ self.cmf[:, 1])", "y = float(s.sum() * self.cmf[:, 1].mean())"),
    Mutation("spectral: band edges 1 nm off", SPECTRA,
             "((self.wavelengths - self.lo) * self.n / width)", "((self.wavelengths - (self.lo - 1)) * self.n / width)"),
    Mutation("spectral: a lamp below 10 % (not 1 %) of D65's luminous efficacy normalised by power, not luminance", SPECTRA,
             "DARK_EFFICACY = 0.01", "DARK_EFFICACY = 0.1"),
    Mutation("spectral: a dark (UV) lamp's power taken relative to D65's luminance, not its power (GPU)", SPECTRA,
             "return power / float(d65.sum())", "return power / float(d65 @ y_bar)"),
    Mutation("spectral: a lamp with no light in the rendered range divides by zero (NaN, not black)", SPECTRA,
             "return s / y if y > 0 else np.zeros_like(s)", "return s / y"),
    Mutation("spectral: the first padding band of the last group counted in the sRGB conversion", SPECTRA,
             ">= self.bands.n] = 0.0", "> self.bands.n] = 0.0"),
    Mutation("spectral: a light's spectrum not taken relative to D65 (every lamp tinted by 1/D65)", SPECTRA,
             "return self._take(b.normalised(spectrum.values) / b.daylight)",
             "return self._take(b.normalised(spectrum.values))"),
    Mutation("uplift: the 1 nm reflectance read one sample late (shifted 1 nm)", SPECTRA,
             "uplift_basis()[380 - 300:731 - 300].T", "uplift_basis()[381 - 300:732 - 300].T"),
    Mutation("spectral: a lamp with no visible light divides by its zero luminance (NaN colour)", SPECTRA,
             "if xyz[1] <= 0:", "if xyz[1] < 0:"),
    Mutation("a reflectance's colour normalised to its own luminance: every patch as bright as white", SPECTRA,
             "return xyz_to_srgb() @ (xyz / 100.0)", "return xyz_to_srgb() @ (xyz / xyz[1])"),
    Mutation("spectral: bands weighted by D50 instead of D65, white no longer white", SPECTRA,
             'return self.normalised(illuminant("D65").values)', 'return self.normalised(illuminant("D50").values)'),
    Mutation("spectral: RGB colours uplifted through the transposed band matrix (the GPU's texel and colormap uplift keeps it)", SPECTRA,
             "return np.asarray(linear_rgb, dtype=np.float64) @ self.uplift_matrix.T",
             "return np.asarray(linear_rgb, dtype=np.float64) @ self.uplift_matrix"),
    # -- band GLSL (GPU) ------------------------------------------------------------------------
    Mutation("spectral: the band loop stops a group early (GPU)", BANDS,
             "sp_g < {groups}; ++sp_g", "sp_g < {groups - 1}; ++sp_g"),
    Mutation("spectral: band matrices written row by row, transposed in GLSL (GPU)", BANDS,
             "np.asarray(m).T.ravel()", "np.asarray(m).ravel()"),
    Mutation("spectral: a value that differs between band groups kept as one uniform (group 0's) (GPU)", BANDS,
             "if any(values[name] != first[name] for values in per_group)",
             "if all(values[name] != first[name] for values in per_group)"),
    Mutation("spectral texture: the texel multiplies the colour's bands un-uplifted (GPU)", BANDS,
             "s.Cd = (sp_uplift_Cd[sp_g] * Cd) * sp_Cd;", "s.Cd = Cd * sp_Cd;"),
    Mutation("spectral colormap: mapped colours used as band values, not uplifted (GPU)", BANDS,
             "s.Cd = sp_uplift_Cd[sp_g] * Cd;", "s.Cd = Cd;"),
    Mutation("spectral: Gooch tones and measured tables not uplifted to the group's bands (GPU)", BANDS,
             "return sp_uplift_bands[sp_g] * c;", "return c;"),
    # -- the composer's spectral branch (GPU) ---------------------------------------------------
    Mutation("spectral: every band group given the RGB values (GPU)", COMPOSE,
             "[values_in(g) for g in spectral.groups]", "[values_in(color_space) for g in spectral.groups]"),
    Mutation("spectral texture: the texel ignored by the band loop, only the colour's bands (GPU)", COMPOSE,
             'shade_bands(spectral, "color" in needs, mapped, textured)', 'shade_bands(spectral, "color" in needs, mapped)'),
    Mutation("RGB textures take the spectral texel path (C_d = 1, texel basis) (GPU)", COMPOSE,
             "if spectral is not None and textured:", "if textured:"),
    # -- the reference's band loop --------------------------------------------------------------
    Mutation("spectral: a colormap's colour uplifted with its channels swapped (reference)", SHADE,
             "        return group.uplift(rgb)\n", "        return group.uplift(rgb[:, ::-1])\n"),
    Mutation("spectral texture: the texel multiplies the colour's bands un-uplifted (reference)", SHADE,
             "return group.uplift(rgb) * bands if textured", "return rgb * bands if textured"),
    Mutation("spectral: band groups summed into sRGB through the transposed matrix (reference)", SHADE,
             "total += values @ group.to_srgb.T", "total += values @ group.to_srgb"),
    Mutation("spectral: fluorescence left out of the reference's spectral sum", SHADE,
             "    return total + fluoresced\n", "    return total\n"),
    # -- illuminant, blackbody and lamp colours --------------------------------------------------
    Mutation("blackbody colour scaled by 1/100, not to luminance 1", COLORS,
             "xyz = xyz / xyz[1]\n", "xyz = xyz / 100.0\n"),
    Mutation("blackbody: 1000 K, the documented lowest temperature, refused", COLORS,
             "if not lo <= arg <= hi:", "if not lo < arg <= hi:"),
    Mutation("a lamp's measured spectrum read as a reflectance: constant beyond its samples, not zero", COLORS,
             "spectrum = spectra.emission(wavelengths, values)", "spectrum = spectra.reflectance(wavelengths, values)"),
    # -- fluorescence's spectral inputs ----------------------------------------------------------
    Mutation("fluorescence: absorption and emission constant beyond their samples, not zero", FLUORESCENCE,
             "sampled = np.interp(GRID, wavelengths, values, left=0.0, right=0.0)",
             "sampled = np.interp(GRID, wavelengths, values)"),
    Mutation("fluorescence: an emission peaking at the absorption's peak accepted (no Stokes shift)", FLUORESCENCE,
             "if emitted <= absorbed:", "if emitted < absorbed:"),
    Mutation("fluorescence: the energy check reads the sRGB-encoded colour, not the linear one", FLUORESCENCE,
             "return spectra.uplift_basis() @ np.asarray(color.linear)",
             "return spectra.uplift_basis() @ np.asarray(color.encoded)"),
    Mutation("spectral range: the observer's share of ȳ summed over the whole grid (no range is ever refused)",
             SPECTRA, "return float(y[grid_rows(lo, hi)].sum() / y.sum())", "return float(y.sum() / y.sum())"),
]

COVERAGE = {
    SPECTRA: ["tests/test_spectral_grid.py", "tests/test_spectral_textures.py", "tests/test_spectral.py",
              "tests/test_fluorescence.py"],
    BANDS: ["tests/test_spectral_textures.py", "tests/test_spectral.py", "tests/test_fluorescence.py"],
    COMPOSE: ["tests/test_spectral_textures.py", "tests/test_spectral.py", "tests/test_textures.py"],
    SHADE: ["tests/test_spectral_textures.py", "tests/test_spectral.py", "tests/test_fluorescence.py"],
    COLORS: ["tests/test_colors.py", "tests/test_spectral.py", "tests/test_fluorescence.py"],
    FLUORESCENCE: ["tests/test_fluorescence.py"],
}
