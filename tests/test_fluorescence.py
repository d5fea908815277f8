"""Fluorescence (docs/README.md#fluorescence) against values computed here: colour-science's 1 nm integral of a
re-radiation matrix written out in this file, analytic identities of the reductions, and what
a user sees (pixels, errors).

Measured on this machine (llvmpipe), plane head-on under D65, absorption 380–460 nm (peak 420),
emission 470–570 nm (peak 520), q = 0.9, reflectance 0.15, 31 bands: float64 reference against
the 1 nm double integral ΔE00 0.026; GPU (8 bits) against it 0.47 (one level in one channel).
"""
import json

import numpy as np
import pytest
import yaml

import pipeline
from pipeline.errors import PipelineError
from pipeline.reference import delta_e, render_reference
from tests.conftest import REFERENCE_MEAN, REFERENCE_P99, interior, run_cli

colour = pytest.importorskip("colour")
pytestmark = pytest.mark.filterwarnings("ignore:Aligning:colour.utilities.ColourRuntimeWarning")
CMFS = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
ABSORB_420 = {"wavelengths": [380, 420, 460], "values": [0, 0.8, 0]}
EMIT_520 = {"wavelengths": [470, 520, 570], "values": [0, 1, 0]}
GREEN_DYE = {"absorption": ABSORB_420, "emission": EMIT_520, "quantum_yield": 0.9}
GREY = {"reflectance": {"wavelengths": [380, 730], "values": [0.15, 0.15]}}
HEAD_ON = {"position": [0, 0, 3], "focal_point": [0, 0, 0], "projection": "parallel", "parallel_scale": 0.5}


def plane_scene(material: dict, light, bands: int | None = 31, span=None, intensity=1.0, size=(8, 8)) -> dict:
    spectral = {"bands": bands} | ({"range": span} if span else {})
    return {
        "render": {"size": list(size), "background": "black", **({"spectral": spectral} if bands else {})},
        "camera": HEAD_ON,
        "lights": [{"type": "directional", "direction": [0, 0, -1], "color": light, "intensity": intensity}],
        "objects": [{"source": {"primitive": "plane", "size": 4}, "material": {"model": "lambert", "ambient": 0} | material}],
    }


def truth_srgb(reflectance, dye: dict | None, illuminant_sd, lo=360, hi=780) -> np.ndarray:
    """Linear sRGB of a diffuse patch lit head-on: colour-science's 1 nm integral of R·E plus the
    re-radiated F(λo) = Σ_{λi<λo} q·a(λi)·ê(λo)·E(λi), the light normalised to Y = 1."""
    wl = np.arange(lo, hi + 1)
    e_light = illuminant_sd.copy().align(colour.SpectralShape(lo, hi, 1)).values
    radiance = np.interp(wl, reflectance["wavelengths"], reflectance["values"]) * e_light
    if dye is not None:
        a = np.interp(wl, dye["absorption"]["wavelengths"], dye["absorption"]["values"], left=0, right=0)
        e = np.interp(wl, dye["emission"]["wavelengths"], dye["emission"]["values"], left=0, right=0)
        d = np.zeros((wl.size, wl.size))
        for o in range(wl.size):
            d[o, :o] = dye["quantum_yield"] * a[:o] * e[o] / e.sum()
        radiance = radiance + d @ e_light
    shape = colour.SpectralShape(lo, hi, 1)
    ones = colour.sd_ones(shape)
    cmfs = CMFS.copy().align(shape)
    as_sd = lambda v: colour.SpectralDistribution(dict(zip(wl, v)))  # noqa: E731
    k = 1 / colour.colorimetry.sd_to_XYZ_integration(as_sd(e_light), cmfs, ones, k=1)[1]
    xyz = colour.colorimetry.sd_to_XYZ_integration(as_sd(radiance), cmfs, ones, k=k)
    return colour.XYZ_to_sRGB(xyz, apply_cctf_encoding=False, chromatic_adaptation_transform=None)


def lab(linear_rgb):
    return colour.XYZ_to_Lab(colour.sRGB_to_XYZ(np.asarray(linear_rgb), apply_cctf_decoding=False,
                                                chromatic_adaptation_transform=None))


def encode(linear_rgb) -> np.ndarray:
    return np.rint(colour.cctf_encoding(np.clip(linear_rgb, 0, 1)) * 255).astype(np.uint8)


def luminance(pixel) -> float:
    linear = colour.cctf_decoding(np.asarray(pixel, dtype=float) / 255)
    return float(colour.sRGB_to_XYZ(linear, apply_cctf_decoding=False, chromatic_adaptation_transform=None)[1])


# -- spectral renders against colour-science's 1 nm double integral ---------------------------------

def test_a_plane_under_d65_at_31_bands_matches_colour_sciences_1nm_double_integral():
    scene = pipeline.load(plane_scene({"color": GREY, "fluorescence": GREEN_DYE}, {"illuminant": "D65"}))
    plain_scene = pipeline.load(plane_scene({"color": GREY}, {"illuminant": "D65"}))
    assert "sp_fluoresce" in scene.shader(scene.objects[0]).source
    assert "sp_fl" not in plain_scene.shader(plain_scene.objects[0]).source  # only what the scene needs
    truth = truth_srgb(GREY["reflectance"], GREEN_DYE, colour.SDS_ILLUMINANTS["D65"])
    plain = truth_srgb(GREY["reflectance"], None, colour.SDS_ILLUMINANTS["D65"])
    assert colour.delta_E(lab(plain), lab(truth), method="CIE 2000") > 20  # the dye matters: measured ΔE00 30.4
    reference = render_reference(scene).shaded[4, 4]
    assert colour.delta_E(lab(reference), lab(truth), method="CIE 2000") < 1.0  # measured 0.026; the spectral bound
    gpu = scene.render()[4, 4]
    assert np.abs(gpu.astype(int) - encode(reference)).max() <= 1
    assert delta_e(gpu[None, None], encode(truth)[None, None]).max() < 1.8  # measured 0.47; the spectral 8-bit bound


def test_more_bands_come_closer_to_the_1nm_double_integral():
    truth = truth_srgb(GREY["reflectance"], GREEN_DYE, colour.SDS_ILLUMINANTS["D65"])
    errors = []
    for bands in (3, 9, 31):
        scene = pipeline.load(plane_scene({"color": GREY, "fluorescence": GREEN_DYE}, {"illuminant": "D65"}, bands))
        errors.append(float(delta_e(scene.render()[4:5, 4:5], encode(truth)[None, None]).max()))
    assert errors[0] > 10 and errors[0] > errors[1] > errors[2]  # measured 16.3, 2.6, 0.47


# -- whiter than white, and nothing from light it cannot absorb -------------------------------------

UV_RICH = {"spectrum": {"wavelengths": [300, 340, 365, 390, 400, 730], "values": [0, 0, 40, 0, 1, 1]}}
BRIGHTENER = {"absorption": {"wavelengths": [320, 360, 395], "values": [0, 0.9, 0]},
              "emission": {"wavelengths": [410, 440, 520], "values": [0, 1, 0]}, "quantum_yield": 0.9}
#: White paper with an optical brightener: reflects all visible light, absorbs (and does not
#: reflect) the UV its brightener takes.
PAPER = {"reflectance": {"wavelengths": [300, 395, 400, 730], "values": [0.1, 0.1, 1.0, 1.0]}}
WHITE = {"reflectance": {"wavelengths": [300, 730], "values": [1, 1]}}


def two_patches(light, left: dict, right: dict, span=(300, 730), intensity=0.4) -> dict:
    spec = plane_scene(left, light, span=list(span), intensity=intensity, size=(16, 8))
    spec["camera"] = HEAD_ON | {"parallel_scale": 1.0, "position": [0, 0, 3]}
    spec["objects"] = [{"source": {"primitive": "plane", "size": 2}, "transform": {"translate": [x, 0, 0]},
                        "material": {"model": "lambert", "ambient": 0} | m} for x, m in ((-1, left), (1, right))]
    return spec


def test_a_brightened_paper_under_uv_rich_light_is_whiter_than_white():
    scene = pipeline.load(two_patches(UV_RICH, {"color": PAPER, "fluorescence": BRIGHTENER}, {"color": WHITE}, intensity=0.25))
    image, reference = scene.render(), render_reference(scene).shaded
    paper, white = luminance(image[4, 4]), luminance(image[4, 12])
    assert white == pytest.approx(0.25, abs=0.005)  # the white reflector at intensity 0.25: Y = 0.25 (measured 0.251)
    assert paper > 1.1 * white  # measured 1.17×: the brightener's blue on top of the paper's own white (unclipped)
    # against the 1 nm reference: measured 0.294 and 0.288 (31 bands' averaging); bound 0.012
    assert paper == pytest.approx(luminance(encode(reference[4, 4])), abs=0.012)


@pytest.mark.parametrize("light, what", [
    ({"spectrum": {"wavelengths": [600, 700], "values": [1, 1]}}, "only longer than the absorption band"),
    ({"illuminant": "FL2"}, "a lamp with no UV, under a dye that absorbs only UV"),
])
def test_a_dye_on_black_is_black_under_light_it_cannot_absorb(light, what):
    """Broad absorption (all of 300–730 nm for the red light: Stokes keeps it from re-emitting blue)."""
    broad = {"absorption": {"wavelengths": [300, 730], "values": [0.5, 0.5]} if "spectrum" in light else
             {"wavelengths": [300, 340, 370], "values": [0, 0.9, 0]},
             "emission": {"wavelengths": [400, 450, 500], "values": [0, 1, 0]}, "quantum_yield": 1.0}
    scene = pipeline.load(plane_scene({"color": "black", "fluorescence": broad}, light, span=[300, 730]))
    assert scene.render()[4, 4].tolist() == [0, 0, 0], what
    assert np.abs(render_reference(scene).shaded[4, 4]).max() < 1e-12


def test_under_a_uv_lamp_the_fluorescent_object_glows_and_the_plain_one_stays_black():
    uv = {"spectrum": {"wavelengths": [340, 360, 380], "values": [0, 1, 0]}}  # nothing at 380 nm and above
    dye = {"absorption": {"wavelengths": [320, 370, 420], "values": [0, 0.9, 0]}, "emission": EMIT_520, "quantum_yield": 0.8}
    paint = {"reflectance": {"wavelengths": [380, 730], "values": [0.05, 0.05]}}
    scene = pipeline.load(two_patches(uv, {"color": paint, "fluorescence": dye}, {"color": paint}, intensity=0.3))
    image = scene.render()
    assert image[4, 4, 1] > 150 and image[4, 12].max() <= 2  # measured 211 and 0
    # the default range (380–730 nm) holds none of the lamp's power: nothing glows
    visible = pipeline.load(two_patches(uv, {"color": paint, "fluorescence": dye}, {"color": paint}, span=(380, 730), intensity=0.3))
    assert visible.render()[4, 4].max() <= 2


def test_a_lamp_with_no_light_in_the_rendered_range_is_black_not_nan():
    red = {"spectrum": {"wavelengths": [620, 640, 660], "values": [0, 1, 0]}}  # a bright lamp, all of it beyond 600 nm
    scene = pipeline.load(plane_scene({"color": GREY, "fluorescence": GREEN_DYE}, red, span=[380, 600]))
    assert scene.render()[4, 4].tolist() == [0, 0, 0]
    assert np.all(render_reference(scene).shaded[4, 4] == 0)


# -- every model with a diffuse term, every light type, GPU against the float64 reference ------------

POINT = {"type": "point", "position": [-2, 1, 2], "color": {"illuminant": "D65"}, "falloff": "inverse_square", "intensity": 6}
SPOT = {"type": "spot", "position": [2, 2, 3], "direction": [-2, -2, -3], "cone_angle": 25, "exponent": 4,
        "color": {"spectrum": {"wavelengths": [350, 365, 380, 400, 730], "values": [0, 3, 0.2, 0.3, 0.3]}}, "intensity": 2}
KEY = {"type": "directional", "direction": [-1, -1, -1], "color": "lightyellow", "intensity": 0.7}
MODELS = {"lambert": {}, "phong": {"specular": 0.4}, "blinn_phong": {"specular": 0.4},
          "anisotropic": {"specular": 0.3, "roughness": [0.2, 0.4]}}


@pytest.mark.parametrize("bands", [None, 96])
@pytest.mark.parametrize("model", list(MODELS))
def test_gpu_matches_the_reference_for_every_diffuse_model_and_light_type(model, bands):
    dye = {"absorption": {"wavelengths": [330, 400, 470], "values": [0, 0.8, 0]}, "emission": EMIT_520, "quantum_yield": 0.9}
    scene = pipeline.load({
        "render": {"size": [120, 96], "background": "black", **({"spectral": {"bands": bands, "range": [300, 730]}} if bands else {})},
        "camera": {"position": [0.0137, 0.0213, 4.5], "focal_point": [0, 0, 0]},
        "lights": [KEY, POINT, SPOT],
        "objects": [{"source": {"primitive": "sphere", "radius": 1, "resolution": 160},
                     "material": {"model": model, "color": "#402020", "ambient": 0, "fluorescence": dye} | MODELS[model]}],
    })
    ref = render_reference(scene)
    de = delta_e(scene.render(), ref.pixels)[interior(ref.object_index >= 0)]
    # RGB: the bounds of every other model. Spectral: the reference re-radiates at 1 nm, the GPU in
    # bands, so band averaging stays in the figure: measured mean 0.07 (p99 0.34) at 96 bands for
    # lambert under all three lights (4.2 at 9, 0.41 at 31); bound 0.12.
    assert de.mean() < (REFERENCE_MEAN if bands is None else 0.12) and np.percentile(de, 99) < REFERENCE_P99


def test_gouraud_shading_re_radiates_per_vertex_as_the_mesh_reference_does():
    from pipeline.reference.mesh import render_interpolated

    scene = pipeline.load({
        "render": {"size": [120, 96], "background": "black", "spectral": {"bands": 96}},
        "camera": {"position": [0.0137, 0.0213, 4.5], "focal_point": [0, 0, 0]},
        "lights": [KEY, POINT],
        "objects": [{"source": {"primitive": "sphere", "radius": 1, "resolution": 24}, "interpolation": "gouraud",
                     "material": {"model": "lambert", "color": "#402020", "fluorescence": GREEN_DYE}}],
    })
    expected, raster = render_interpolated(scene)
    diff = np.abs(scene.render().astype(int) - expected).max(axis=2)[interior(raster.face >= 0)]
    # 96 bands: the mesh reference re-radiates at 1 nm (at 9 bands band averaging is several levels)
    assert np.percentile(diff, 99) <= 1 and (diff > 1).sum() == 0  # as every spectral model (test_spectral)


# -- RGB renders: the reduced 3×3 matrix ------------------------------------------------------------

def test_in_rgb_the_non_orthogonal_reduction_matches_d65_and_the_naive_one_does_not():
    truth = truth_srgb(GREY["reflectance"], GREEN_DYE, colour.SDS_ILLUMINANTS["D65"], 380, 730)
    errors = {}
    for reduction in ("non_orthogonal", "naive"):
        scene = pipeline.load(plane_scene({"color": GREY, "fluorescence": GREEN_DYE | {"reduction": reduction}},
                                          {"illuminant": "D65"}, bands=None))
        assert "sp_fl_M" in scene.shader(scene.objects[0]).source and "sp_g" not in scene.shader(scene.objects[0]).source
        reference = render_reference(scene).shaded[4, 4]
        errors[reduction] = float(colour.delta_E(lab(reference), lab(truth), method="CIE 2000"))
        assert np.abs(scene.render()[4, 4].astype(int) - encode(reference)).max() <= 1
    assert errors["non_orthogonal"] < 0.05  # measured 0.005: D65 upsamples to D65 exactly
    assert errors["naive"] > 2.0  # measured 6.0


def test_compare_prints_rgb_reduced_against_spectral_with_the_naive_error_beside_it(tmp_path):
    spec = plane_scene({"color": GREY, "fluorescence": GREEN_DYE}, {"illuminant": "D65"}, bands=None, size=(60, 40))
    spec["objects"][0]["name"] = "dye"
    path = tmp_path / "dye.yaml"
    path.write_text(yaml.safe_dump(spec))
    result = run_cli("compare", path, "-o", tmp_path)
    assert result.returncode == 0, result.stderr
    assert "naive mean" in result.stdout and "reduced 3×3 matrix" in result.stdout
    row = json.loads((tmp_path / "spectral.json").read_text())["objects"][0]
    assert row["label"] == "dye" and row["mean"] < 1.0 and row["naive_mean"] > 3.0  # measured 0.47 and 5.6 under D65


# -- input errors -----------------------------------------------------------------------------------

DYE = "absorption: {wavelengths: [380, 420, 460], values: [0, 0.8, 0]}, emission: {wavelengths: [470, 520, 570], values: [0, 1, 0]}"


@pytest.mark.parametrize("material, render, expected", [
    (f"{{model: lambert, color: black, fluorescence: {{{DYE}, quantum_yield: 1.5}}}}", "", "objects[0].material.fluorescence.quantum_yield"),
    (f"{{model: lambert, color: black, fluorescence: {{{DYE}, quantum_yield: -0.1}}}}", "", "objects[0].material.fluorescence.quantum_yield: must be >= 0.0, got -0.1"),
    ("{model: phong, color: black, fluorescence: {absorption: {wavelengths: [400, 500], values: [0, 1.2]}, "
     "emission: {wavelengths: [500, 600], values: [1, 1]}, quantum_yield: 0.5}}", "", "absorption values must be in 0..1"),
    (f"{{model: lambert, color: white, fluorescence: {{{DYE}, quantum_yield: 0.5}}}}", "",
     "diffuse·color + absorption is 1.8 at 420 nm; it must be <= 1"),
    (f"{{model: gooch, fluorescence: {{{DYE}, quantum_yield: 0.5}}}}", "", "unknown key 'fluorescence'"),
    ("{model: lambert, color: black, fluorescence: {absorption: {wavelengths: [480, 520, 560], values: [0, 0.8, 0]}, "
     "emission: {wavelengths: [400, 450, 500], values: [0, 1, 0]}, quantum_yield: 0.5}}", "",
     "objects[0].material.fluorescence: the emission peaks at 450 nm, not above the absorption's peak at 520 nm"),
    ("{model: lambert, color: black, fluorescence: {absorption: {wavelengths: [400, 450, 500], values: [0, 0.8, 0]}, "
     "emission: {wavelengths: [400, 450, 500], values: [0, 1, 0]}, quantum_yield: 0.5}}", "",  # peaks at one wavelength
     "objects[0].material.fluorescence: the emission peaks at 450 nm, not above the absorption's peak at 450 nm"),
    (f"{{model: lambert, color: black, fluorescence: {{{DYE}}}}}", "", "quantum_yield"),
    ("{model: lambert, color: black, fluorescence: {absorption: {wavelengths: [400, 300], values: [0, 1]}, "
     "emission: {wavelengths: [500, 600], values: [1, 1]}, quantum_yield: 0.5}}", "", "absorption wavelengths must increase strictly"),
    ("{model: lambert, color: black, fluorescence: {absorption: {wavelengths: [400, 500], values: [0, 1]}, "
     "emission: {wavelengths: [500, 600], values: [1, 1, 1]}, quantum_yield: 0.5}}", "",
     "objects[0].material.fluorescence.emission: emission has 2 wavelengths and 3 values; they must pair up"),
    ("{model: lambert, color: black, fluorescence: {absorption: {wavelengths: [400, 500], values: [0, 1]}, "
     "emission: {wavelengths: [740, 760], values: [1, 1]}, quantum_yield: 0.5}}", "", "emission has no power in the rendered range 380–730 nm"),
    (f"{{model: lambert, color: black, fluorescence: {{{DYE}, quantum_yield: 0.5}}}}", "color_space: display",
     "fluorescence shades in linear light"),
    ("{model: lambert}", "spectral: {bands: 9, range: [250, 730]}", "render.spectral.range: expected [lo, hi] with 300 <= lo < hi <= 780"),
    ("{model: lambert}", "spectral: {bands: 9, range: [500, 400]}", "render.spectral.range"),
])
def test_bad_fluorescence_input_is_a_located_error(tmp_path, material, render, expected):
    path = tmp_path / "scene.yaml"
    path.write_text(f"version: 1\nrender: {{{render}}}\nobjects: [{{source: {{primitive: sphere}}, material: {material}}}]\n")
    with pytest.raises(PipelineError) as error:
        pipeline.load(path)
    assert str(path) in str(error.value) and expected in str(error.value)


@pytest.mark.parametrize("light, expected", [
    ("{spectrum: {wavelengths: [350, 370], values: [1, -1]}}", "lights[0].color: spectrum values must be >= 0"),
    ("{spectrum: {wavelengths: [100, 200], values: [1, 1]}}", "spectrum wavelengths must overlap 300–780 nm"),
    ("{spectrum: {wavelengths: [350, 370], values: [0, 0]}}", "spectrum has no power"),
    ("{spectrum: [350, 370]}", "spectrum takes {wavelengths: [nm, ...], values: [>= 0, ...]}"),
])
def test_bad_lamp_spectra_are_located_errors(tmp_path, light, expected):
    path = tmp_path / "scene.yaml"
    path.write_text(f"version: 1\nlights: [{{type: directional, direction: [0, 0, -1], color: {light}}}]\n"
                    "objects: [{source: {primitive: sphere}}]\n")
    with pytest.raises(PipelineError) as error:
        pipeline.load(path)
    assert str(path) in str(error.value) and expected in str(error.value)


def test_the_cli_refuses_bad_fluorescence_with_exit_2_and_writes_nothing(tmp_path):
    path = tmp_path / "scene.yaml"
    path.write_text(f"version: 1\nobjects: [{{source: {{primitive: sphere}}, material: {{model: phong, color: white, "
                    f"fluorescence: {{{DYE}, quantum_yield: 0.5}}}}}}]\n")
    result = run_cli("render", path, "-o", tmp_path / "out.png")
    assert result.returncode == 2, result.stderr
    assert str(path) in result.stderr and "diffuse·color + absorption is 1.8 at 420 nm" in result.stderr
    assert "Traceback" not in result.stderr and not (tmp_path / "out.png").exists()


def test_reradiation_goes_only_to_longer_wavelengths_by_hand():
    """D(λo, λi) = q · e(λo)/Σe · a(λi) for λo > λi and 0 otherwise, even where absorption and
    emission overlap (here 500–520 nm): nothing is re-emitted at the wavelength absorbed."""
    from pipeline.lighting.fluorescence import reradiation
    from pipeline.values.fluorescence import FluorescenceParams
    from pipeline.values.spectra import GRID

    fl = FluorescenceParams.model_validate({
        "absorption": {"wavelengths": [449, 450, 520, 521], "values": [0, 1, 1, 0]},
        "emission": {"wavelengths": [499, 500, 560, 561], "values": [0, 1, 1, 0]}, "quantum_yield": 0.5})
    take = (GRID >= 380) & (GRID <= 730)
    a, e, wl = fl.absorption.values[take], fl.emission.values[take], GRID[take]
    expected = np.where(wl[:, None] > wl[None, :], 0.5 * (e / e.sum())[:, None] * a[None, :], 0.0)
    d = reradiation(fl, 380, 730)
    np.testing.assert_allclose(d, expected, rtol=1e-12, atol=0)
    at = int(np.flatnonzero(wl == 510)[0])
    assert a[at] > 0 and e[at] > 0 and d[at, at] == 0


def test_the_non_orthogonal_basis_upsamples_rgb_white_to_d65():
    """``B · (1, 1, 1)`` is D65 (colour-science's, at 1 nm), up to a constant: under D65 the RGB
    render's re-radiation is the spectral one."""
    import colour

    from pipeline.lighting.fluorescence import upsampling

    white = upsampling("non_orthogonal") @ np.ones(3)
    d65 = colour.SDS_ILLUMINANTS["D65"].copy().align(colour.SpectralShape(380, 730, 1)).values
    ratio = white / d65
    np.testing.assert_allclose(ratio, ratio.mean(), rtol=1e-3)  # measured: 0.03 % (the sRGB matrix's D65 white)


def test_the_energy_check_adds_absorption_to_the_linear_reflectance():
    """Mid grey (sRGB 0.5: linear 0.214) reflecting and absorbing 0.7 sums to 0.914 <= 1: accepted
    (the encoded 0.5 + 0.7 would not be); 0.85 absorbed (1.064) is refused."""
    def load(absorbed):
        return pipeline.load({"objects": [{"source": {"primitive": "sphere"}, "material": {
            "model": "lambert", "color": [0.5, 0.5, 0.5], "diffuse": 1.0, "fluorescence": {
                "absorption": {"wavelengths": [400, 450, 500], "values": [0, absorbed, 0]},
                "emission": {"wavelengths": [500, 550, 600], "values": [0, 1, 0]}, "quantum_yield": 0.5}}}]})

    load(0.7)
    with pytest.raises(PipelineError, match="absorption is 1.06 at 450 nm; it must be <= 1"):
        load(0.85)
