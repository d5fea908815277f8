"""Spectral shading (docs/README.md#spectral) against colour-science computed here, independently of
pipeline.values.spectra: its 1 nm integrals, its own Mallett 2019 uplift, its sRGB conversions.

Measured on this machine (llvmpipe):
- the 24 ColorChecker patches lit head-on under A, D65 and FL2 at 31 bands, float64 reference
  against colour-science's 1 nm integral over 360–830 nm: ΔE00 mean 0.22, max 0.81 (FL2,
  blue sky); in 8 bits, GPU against the same integral: mean 0.14–0.48, max 1.57 (a one-level
  rounding difference per channel; the float value is 0.81);
- GPU against the float64 reference in spectral renders: as in RGB (REFERENCE_MEAN/P99).
"""
import numpy as np
import pytest
import yaml

import pipeline
from pipeline.reference import delta_e, render_reference
from pipeline.reference.mesh import render_interpolated
from pipeline.reference.rays import project_points
from pipeline.values.colors import parse_color
from pipeline.values.spectra import Bands
from tests._brdfs import lambert_table
from tests.conftest import REFERENCE_MEAN, REFERENCE_P99, ROOT, interior, run_cli

colour = pytest.importorskip("colour")
#: The truths below integrate colour-science's 5 nm data against its 1 nm observer: it warns
#: that it aligns the shapes (it interpolates, as it should). shadepipe itself warns nothing.
pytestmark = pytest.mark.filterwarnings("ignore:Aligning:colour.utilities.ColourRuntimeWarning")
OBSERVER = "CIE 1931 2 Degree Standard Observer"
CHECKER = colour.SDS_COLOURCHECKERS["ColorChecker N Ohta"]


def true_srgb(sd, illuminant: str) -> np.ndarray:
    """Linear sRGB of reflectance ``sd`` under an illuminant normalised to Y = 1: colour-science's
    1 nm integral over its full observer range, no chromatic adaptation."""
    xyz = colour.sd_to_XYZ(sd, colour.MSDS_CMFS[OBSERVER], colour.SDS_ILLUMINANTS[illuminant], method="Integration") / 100
    return colour.XYZ_to_sRGB(xyz, apply_cctf_encoding=False, chromatic_adaptation_transform=None)


def lab(linear_rgb):
    xyz = colour.sRGB_to_XYZ(np.asarray(linear_rgb), apply_cctf_decoding=False, chromatic_adaptation_transform=None)
    return colour.XYZ_to_Lab(xyz)


def encode(linear_rgb) -> np.ndarray:
    return np.rint(colour.cctf_encoding(np.clip(linear_rgb, 0, 1)) * 255).astype(np.uint8)


def chart(illuminant: str, bands: int | None, size=(180, 120)) -> dict:
    spec = yaml.safe_load((ROOT / "configs" / "colorchecker.yaml").read_text())
    spec["lights"] = [{"type": "directional", "direction": [0, 0, -1], "color": {"illuminant": illuminant}}]  # head-on
    spec["render"] = {"size": list(size), "background": "black", **({"spectral": {"bands": bands}} if bands else {})}
    return spec


def patch_pixels(scene, image) -> np.ndarray:
    w, h = scene.size()
    cols, rows = project_points(scene.camera(), w, h, np.array([o.matrix[:3, 3] for o in scene.objects])).T
    return np.array([image[int(round(r)), int(round(c))] for r, c in zip(rows, cols)])


# -- the band arithmetic ----------------------------------------------------------------------

def test_bands_are_equal_slices_of_the_1nm_samples():
    b = Bands(7)
    assert np.allclose(b.edges, np.linspace(380, 730, 8))
    assert np.bincount(b.members).tolist() == [50, 50, 50, 50, 50, 50, 51]  # 730 nm joins the last band
    ramp = np.arange(380.0, 731.0)
    assert np.allclose(b.average(ramp)[:6], 380 + 50 * np.arange(6) + 24.5)
    assert len(b.groups) == 3 and np.all(b.groups[2].to_srgb[:, 1:] == 0)  # two padding bands count for nothing


# the last: a deep red lamp at 680 nm, dim to the eye (about 6 % of D65's luminous efficacy) but not dark
@pytest.mark.parametrize("light", [{"illuminant": "A"}, {"illuminant": "FL2"}, {"temperature": 3000}, "white",
                                   {"spectrum": {"wavelengths": [675, 680, 685], "values": [0, 1, 0]}}])
@pytest.mark.parametrize("bands", [3, 7, 31])
def test_a_white_reflector_lit_head_on_by_intensity_one_has_luminance_one(light, bands):
    scene = pipeline.load({
        "render": {"size": [8, 8], "spectral": {"bands": bands}},
        "camera": {"position": [0, 0, 3], "focal_point": [0, 0, 0], "projection": "parallel", "parallel_scale": 0.5},
        "lights": [{"type": "directional", "direction": [0, 0, -1], "color": light}],
        "objects": [{"source": {"primitive": "plane", "size": 4},
                     "material": {"model": "lambert", "ambient": 0, "color": {"reflectance": {"wavelengths": [380, 730], "values": [1, 1]}}}}],
    })
    xyz = colour.sRGB_to_XYZ(render_reference(scene).shaded[4, 4], apply_cctf_decoding=False, chromatic_adaptation_transform=None)
    assert xyz[1] == pytest.approx(1.0, abs=2e-4)  # colour-science's sRGB matrices invert each other to ~1e-4


def test_rgb_colours_are_uplifted_by_mallett_2019():
    rng = np.random.default_rng(3)
    rgb = rng.uniform(0, 1, (20, 3))
    from pipeline.values import spectra

    mine = spectra.uplift(rgb)[:, ::5]  # 380, 385, ... nm
    theirs = np.array([colour.recovery.RGB_to_sd_Mallett2019(c).values for c in rgb])[:, : mine.shape[1]]
    assert np.allclose(mine, theirs, atol=1e-12)
    # its colour under D65 is the colour again: measured max 1.3e-4, ΔE00 at most 0.01
    back = np.array([colour.XYZ_to_sRGB(colour.sd_to_XYZ(colour.recovery.RGB_to_sd_Mallett2019(c), illuminant=colour.SDS_ILLUMINANTS["D65"]) / 100,
                                        apply_cctf_encoding=False, chromatic_adaptation_transform=None) for c in rgb])
    assert np.abs(back - rgb).max() < 5e-4


# -- in RGB mode a spectrum stands for its sRGB colour ------------------------------------------

@pytest.mark.parametrize("patch", ["dark skin", "cyan", "neutral 5 (.70 D)"])
def test_a_reflectance_stands_for_its_colour_under_d65(patch):
    assert np.allclose(parse_color({"colorchecker": patch}).linear, true_srgb(CHECKER[patch], "D65"), atol=1e-3)


@pytest.mark.parametrize("name", ["A", "FL2", "D50"])
def test_an_illuminant_stands_for_its_colour_at_luminance_one(name):
    xyz = colour.sd_to_XYZ(colour.SDS_ILLUMINANTS[name], colour.MSDS_CMFS[OBSERVER], method="Integration")
    expected = colour.XYZ_to_sRGB(xyz / xyz[1], apply_cctf_encoding=False, chromatic_adaptation_transform=None)
    assert np.allclose(parse_color({"illuminant": name}).linear, expected, atol=2e-3)


def test_the_chart_renders_in_rgb_with_each_patch_its_colour_under_its_light():
    scene = pipeline.load(chart("A", None))
    got = patch_pixels(scene, scene.render())
    lamp = np.asarray(parse_color({"illuminant": "A"}).linear)
    expected = encode(np.array([true_srgb(CHECKER[p], "D65") for p in CHECKER]) * lamp)
    assert np.abs(got.astype(int) - expected).max() <= 1


# -- spectral renders against colour-science's 1 nm integral ------------------------------------

@pytest.mark.parametrize("illuminant", ["A", "D65", "FL2"])
def test_the_chart_at_31_bands_matches_colour_sciences_1nm_integral(illuminant):
    scene = pipeline.load(chart(illuminant, 31))
    truth = np.array([true_srgb(CHECKER[p], illuminant) for p in CHECKER])
    reference = patch_pixels(scene, render_reference(scene).shaded)
    float_error = colour.delta_E(lab(reference), lab(truth), method="CIE 2000")
    assert float_error.max() < 1.0  # measured 0.81 (FL2); the band averages are the only difference
    gpu = patch_pixels(scene, scene.render())
    assert np.abs(gpu.astype(int) - encode(reference)).max() <= 1
    pixel_error = delta_e(gpu, encode(truth))
    assert pixel_error.mean() < 0.6 and pixel_error.max() < 1.8  # measured 0.48 and 1.57 (one level per channel)


def test_rgb_and_spectral_agree_under_d65_and_differ_under_fl2():
    """Shading in three RGB channels is not a spectrum's sum, as numbers: measured max
    ΔE00 0.65 under D65 (band averages and 8-bit rounding), 10.7 under FL2 (orange)."""
    worst = {}
    for illuminant in ("D65", "FL2"):
        rgb = pipeline.load(chart(illuminant, None))
        spectral = pipeline.load(chart(illuminant, 31))
        worst[illuminant] = delta_e(patch_pixels(rgb, rgb.render()), patch_pixels(spectral, spectral.render())).max()
    assert worst["D65"] < 1.0
    assert worst["FL2"] > 8.0


# -- every model, GPU against the float64 reference ---------------------------------------------

KEY = {"name": "key", "type": "directional", "direction": [-1, -1, -1], "color": {"illuminant": "A"}}
FILL = {"type": "point", "position": [-2, 1, 2], "color": {"temperature": 6500}, "falloff": "inverse", "intensity": 1.5}
LAMP = {"type": "spot", "position": [2, 2, 3], "direction": [-2, -2, -3], "cone_angle": 25, "exponent": 4,
        "color": {"illuminant": "FL2"}, "intensity": 2}
SPHERE = {"primitive": "sphere", "radius": 1, "resolution": 160}
CASES = {
    "lambert": ({"model": "lambert", "color": {"colorchecker": "orange"}}, [KEY, FILL]),
    "phong_plastic": ({"model": "phong", "color": {"colorchecker": "blue"}, "specular": 0.6, "shininess": 20}, [KEY, LAMP]),
    "blinn_metal": ({"model": "blinn_phong", "color": "gold", "metal": True, "shininess": 40}, [FILL, LAMP]),
    "gooch": ({"model": "gooch", "color": {"colorchecker": "cyan"}, "specular": 0.4}, [KEY]),
    "gooch_metal": ({"model": "gooch_metal", "color": {"colorchecker": "yellow"}, "axis": [0, 1, 0], "cool_warm": True}, [KEY]),
    "anisotropic": ({"model": "anisotropic", "color": "steelblue", "specular": 0.5,
                     "specular_color": {"reflectance": {"wavelengths": [400, 550, 700], "values": [0.2, 0.9, 0.4]}}}, [KEY, FILL]),
    "measured": ({"model": "measured", "file": "tan.binary"}, [KEY, LAMP]),
    "unlit": ({"model": "unlit", "color": {"colorchecker": "magenta"}}, []),
    "colormap": ({"model": "lambert", "color": {"array": "z", "cmap": "viridis"}}, [KEY]),
}


@pytest.fixture(scope="module")
def tables(tmp_path_factory):
    from pipeline.lighting import merl

    folder = tmp_path_factory.mktemp("brdfs")
    merl.write(folder / "tan.binary", lambert_table([0.82, 0.71, 0.55]))
    return folder


def spectral_scene(case, tables, bands=7, interpolation="phong", size=(160, 128)):
    material, lights = CASES[case]
    if material["model"] == "measured":
        material = dict(material, file=str(tables / material["file"]))
    source = SPHERE if interpolation == "phong" else dict(SPHERE, resolution=24)  # the mesh reference ray-casts every face
    obj = {"source": source, "material": material, "interpolation": interpolation}
    if case == "colormap":
        obj["filters"] = [{"elevation": {"low": [0, 0, -1], "high": [0, 0, 1]}}]
        obj["material"] = dict(material, color={"array": "elevation", "cmap": "viridis"})
    return pipeline.load({
        "render": {"size": list(size), "background": "black", "spectral": {"bands": bands}},
        # off the axis a little: pixel centres then do not line up along the sphere's face edges
        "camera": {"position": [0.0137, 0.0213, 4.5], "focal_point": [0, 0, 0]},
        "ambient": {"color": {"illuminant": "D50"}, "intensity": 0.2},
        "lights": lights, "objects": [obj],
    })


@pytest.mark.parametrize("case", list(CASES))
def test_gpu_matches_the_spectral_reference(case, tables):
    scene = spectral_scene(case, tables)
    ref = render_reference(scene)
    de = delta_e(scene.render(), ref.pixels)[interior(ref.object_index >= 0)]
    assert de.mean() < REFERENCE_MEAN and np.percentile(de, 99) < REFERENCE_P99


@pytest.mark.parametrize("bands", [3, 31])
def test_gpu_matches_the_spectral_reference_at_other_band_counts(bands, tables):
    scene = spectral_scene("phong_plastic", tables, bands=bands)
    ref = render_reference(scene)
    de = delta_e(scene.render(), ref.pixels)[interior(ref.object_index >= 0)]
    assert de.mean() < REFERENCE_MEAN and np.percentile(de, 99) < REFERENCE_P99


@pytest.mark.parametrize("case", ["lambert", "gooch"])
@pytest.mark.parametrize("interpolation", ["gouraud", "flat"])
def test_per_vertex_spectral_shading_matches_the_mesh_reference(interpolation, case, tables):
    # (no spot light here: a vertex on the cone's edge is in it in float32 and out in float64)
    scene = spectral_scene(case, tables, interpolation=interpolation, size=(120, 96))
    expected, raster = render_interpolated(scene)
    diff = np.abs(scene.render().astype(int) - expected).max(axis=2)[interior(raster.face >= 0)]
    # as in RGB (test_models_gpu): a pixel centre on a shared edge may go to either flat face
    assert (diff > 1).sum() <= (4 if interpolation == "flat" else 0)
    assert np.percentile(diff, 99) <= 1


def test_band_counts_change_the_picture_and_converge():
    """Fewer bands, a coarser spectrum: the error against 96 bands falls as bands are added."""
    errors = []
    base = pipeline.load(chart("FL2", 96))
    target = patch_pixels(base, render_reference(base).shaded)
    for bands in (3, 9, 31):
        scene = pipeline.load(chart("FL2", bands))
        errors.append(colour.delta_E(lab(patch_pixels(scene, render_reference(scene).shaded)), lab(target), method="CIE 2000").max())
    assert errors[0] > errors[1] > errors[2]
    assert errors[0] > 10 and errors[2] < 1.5


# -- the shader holds only what the scene needs ---------------------------------------------------

def test_only_a_spectral_scene_has_band_code_and_only_varying_values_become_arrays(tables):
    rgb = pipeline.load({"lights": [KEY], "objects": [{"source": SPHERE, "material": {"model": "phong", "color": "tan"}}]})
    assert "sp_g" not in rgb.shader(rgb.objects[0]).source
    scene = spectral_scene("phong_plastic", tables, bands=7)
    shader = scene.shader(scene.objects[0])
    assert "sp_g < 3" in shader.source and "#define sp_Cd sp_Cd_bands[sp_g]" in shader.source
    assert "sp_L0_E" not in shader.uniforms and "#define sp_L0_E sp_L0_E_bands[sp_g]" in shader.source
    assert {"sp_kd", "sp_ks", "sp_L1_cos_cone"} <= set(shader.uniforms)  # the same in every group: uniforms


# -- input errors ---------------------------------------------------------------------------------

@pytest.mark.parametrize("text, expected", [
    ("render: {spectral: {bands: 31}, color_space: display}", "render: render.spectral shades in linear light"),
    ("render: {spectral: {bands: 2}}", "render.spectral.bands"),
    ("render: {spectral: {bands: 200}}", "render.spectral.bands"),
    ("render: {spectral: {}}", "render.spectral.bands"),
    ("lights: [{type: directional, direction: [0, 0, -1], color: {illuminant: D66}}]", "unknown illuminant 'D66': expected one of A, B, C"),
    ("lights: [{type: directional, direction: [0, 0, -1], color: {colorchecker: pink}}]", "lights[0].color: unknown colorchecker 'pink'"),
    ("lights: [{type: directional, direction: [0, 0, -1], color: {illuminant: A, temperature: 3000}}]", "exactly one key"),
    ("lights: [{type: directional, direction: [0, 0, -1], color: {reflectance: {wavelengths: [500, 400], values: [1, 1]}}}]",
     "wavelengths must increase strictly"),
    ("lights: [{type: directional, direction: [0, 0, -1], color: {reflectance: {wavelengths: [400, 500], values: [1, 1.5]}}}]",
     "values must be in 0..1"),
    ("lights: [{type: directional, direction: [0, 0, -1], color: {reflectance: {wavelengths: [400, 500], values: [1, 1, 1]}}}]",
     "they must pair up"),
    ("lights: [{type: directional, direction: [0, 0, -1], color: {reflectance: {wavelengths: [800, 900], values: [1, 1]}}}]",
     "must overlap 380–730 nm"),
    ("lights: [{type: directional, direction: [0, 0, -1], color: {reflectance: {wavelengths: [400, .nan], values: [1, 1]}}}]",
     "finite"),
])
def test_bad_spectral_input_is_a_located_error(tmp_path, text, expected):
    path = tmp_path / "scene.yaml"
    path.write_text(f"version: 1\n{text}\nobjects: [{{source: {{primitive: sphere}}}}]\n")
    result = run_cli("render", path, "-o", tmp_path / "out.png")
    assert result.returncode == 2, result.stderr
    assert str(path) in result.stderr and expected in result.stderr and "Traceback" not in result.stderr
    assert not (tmp_path / "out.png").exists()


def test_the_schema_describes_spectral_renders_and_spectra():
    import json

    schema = json.loads(run_cli("schema").stdout)
    text = json.dumps(schema)
    assert "SpectralConfig" in text and "colorchecker" in text and "illuminant" in text and "reflectance" in text


# -- compare ---------------------------------------------------------------------------------------

def test_compare_reports_rgb_against_spectral_for_a_scene_with_spectra(tmp_path):
    import json

    spec = chart("FL2", None, size=(120, 80))
    path = tmp_path / "chart.yaml"
    path.write_text(yaml.safe_dump(spec))
    result = run_cli("compare", path, "-o", tmp_path)
    assert result.returncode == 0, result.stderr
    assert "RGB against spectral (31 bands)" in result.stdout
    rows = {o["label"]: o for o in json.loads((tmp_path / "spectral.json").read_text())["objects"]}
    assert rows["orange"]["mean"] > 8 and rows["neutral_5"]["mean"] < 1  # measured 10.7 and 0.0
    assert (tmp_path / "error_rgb_vs_spectral.png").stat().st_size > 0


def test_compare_of_an_rgb_scene_has_no_spectral_report(tmp_path):
    path = tmp_path / "plain.yaml"
    path.write_text("version: 1\nrender: {size: [60, 40]}\nlights: [{type: directional, direction: [0, 0, -1]}]\n"
                    "objects: [{source: {primitive: sphere}}]\n")
    result = run_cli("compare", path, "-o", tmp_path)
    assert result.returncode == 0, result.stderr
    assert "spectral" not in result.stdout and not (tmp_path / "spectral.json").exists()


def test_gooch_in_a_spectral_render_blends_its_tones_on_the_bands_whatever_its_tone_space():
    """A spectral render blends gooch's tones on band values (linear light): ``tone_space:
    display`` and ``linear`` draw the same picture there, though they differ in RGB."""
    def render(tone_space, bands):
        spectral = {"spectral": {"bands": bands}} if bands else {}
        return pipeline.load({
            "render": {"size": [64, 64], "background": "black", **spectral},
            "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
            "objects": [{"source": {"primitive": "sphere"}, "edges": {"silhouette": False, "crease": False},
                         "material": {"model": "gooch", "color": "darkorange", "tone_space": tone_space}}]}).render().astype(int)

    assert np.abs(render("display", None) - render("linear", None)).max() > 20  # RGB: they differ
    assert np.abs(render("display", 8) - render("linear", 8)).max() <= 1


def test_an_ultraviolet_lamp_is_black_in_rgb_never_nan():
    """A lamp with no light in 380–730 nm has no RGB colour: black, finite, without warnings."""
    import warnings

    from pipeline.values.colors import parse_color

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        color = parse_color({"spectrum": {"wavelengths": [320, 330, 340], "values": [0, 1, 0]}})
    assert color.linear == (0.0, 0.0, 0.0) and color.encoded == (0.0, 0.0, 0.0)


@pytest.mark.parametrize("lo, hi, seen", [(300, 360, "3.7e-06"), (300, 450, "0.56"), (700, 780, "0.058")])
def test_a_range_the_observer_barely_sees_is_an_input_error_not_magenta(tmp_path, lo, hi, seen):
    """Normalised to Y = 1, a range holding almost none of ȳ draws noise blown up to saturated
    colour (and a shader of infinities where it holds none); a UV range reaching into the visible
    is fine."""
    path = tmp_path / "s.yaml"
    for r, ok in (([lo, hi], False), ([300, 730], True)):
        path.write_text(f"render: {{size: [40, 30], spectral: {{bands: 8, range: {r}}}}}\nobjects:\n  - source: {{primitive: plane}}\n")
        done = run_cli("validate", path)
        assert (done.returncode == 0) == ok, done.stderr
    assert done.stderr == ""
    path.write_text(f"render: {{size: [40, 30], spectral: {{bands: 8, range: [{lo}, {hi}]}}}}\nobjects:\n  - source: {{primitive: plane}}\n")
    done = run_cli("render", path, "-o", tmp_path / "out.png")
    assert done.returncode == 2 and not (tmp_path / "out.png").exists()
    assert done.stderr == (f"{path}:1 render.spectral.range: the observer sees almost nothing in [{lo}, {hi}] nm ({seen} % of "
                           "its luminance sensitivity, at least 1 %; it is zero below 360 nm): reach into 420–680 nm\n")
