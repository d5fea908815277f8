"""``shadepipe lobe`` and :func:`pipeline.analysis.lobe.lobe` (docs/cli.md#lobe): lobes against docs/models.md's
formulas written out here (not the models' code), the CSV, the CLI's errors, the PNGs."""
from __future__ import annotations

import csv

import matplotlib
import numpy as np
import pytest

from pipeline.analysis.lobe import hemisphere, lobe
from pipeline.cli import main
from pipeline.errors import PipelineError
from pipeline.files.marks import PNG_SIGNATURE
from pipeline.files.png import read_png
from pipeline.lighting import merl
from tests._brdfs import lambert_table
from tests.conftest import ROOT, run_cli

#: Model code and the formulas here are both float64: measured differences are at most
#: 4.5e-15 relative (operation order); 1e-12 leaves a wide margin and still fails a wrong term.
RTOL = 1e-12
THETA = np.arange(-90.0, 90.25, 0.25)
INCIDENTS = (0.0, 20.0, 45.0, 70.0, 89.0)
COLOR = [0.8, 0.5, 0.2]  # sRGB-encoded, as in a file
SPECULAR_COLOR = [0.2, 0.4, 1.0]


def decode(encoded) -> np.ndarray:
    """IEC 61966-2-1's sRGB decoding."""
    c = np.asarray(encoded, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def directions(theta_deg) -> tuple[np.ndarray, np.ndarray]:
    """``(sin θ, cos θ)`` of angles in degrees, ``cos`` exactly 0 at ±90°."""
    rad = np.radians(theta_deg)
    return np.sin(rad), np.where(np.abs(theta_deg) == 90, 0.0, np.cos(rad))


def plane(incident: float, theta_out=THETA) -> tuple[np.ndarray, np.ndarray]:
    """``l`` (3,) and ``v`` (N, 3) of docs/cli.md#lobe, n = z."""
    si, ci = directions(np.array(incident))
    so, co = directions(np.asarray(theta_out))
    return np.array([si, 0.0, ci]), np.stack([-so, np.zeros_like(so), co], axis=1)


@pytest.mark.parametrize("incident", INCIDENTS)
def test_lambert_is_flat_and_leaves_ambient_out(incident):
    R = lobe({"model": "lambert", "color": COLOR, "diffuse": 0.7, "ambient": 0.4}, incident, THETA)
    expected = 0.7 * decode(COLOR) * np.cos(np.radians(incident))
    np.testing.assert_allclose(R, np.broadcast_to(expected, R.shape), rtol=RTOL, atol=0)


def blinn_phong(l, v, kd, ks, p):
    h = (l + v) / np.linalg.norm(l + v, axis=1, keepdims=True)
    return kd * decode(COLOR) * l[2] + ks * decode(SPECULAR_COLOR) * np.maximum(h[:, 2:3], 0) ** p


def phong(l, v, kd, ks, p):
    r = 2 * l[2] * np.array([0.0, 0.0, 1.0]) - l
    return kd * decode(COLOR) * l[2] + ks * decode(SPECULAR_COLOR) * np.maximum(v @ r, 0)[:, None] ** p


@pytest.mark.parametrize("model, formula", [("blinn_phong", blinn_phong), ("phong", phong)])
@pytest.mark.parametrize("incident", INCIDENTS)
def test_specular_lobes_match_the_formula_and_peak_at_the_mirror(model, formula, incident):
    material = {"model": model, "color": COLOR, "diffuse": 0.6, "specular": 0.5, "specular_color": SPECULAR_COLOR,
                "shininess": 40}
    R = lobe(material, incident, THETA)
    l, v = plane(incident)
    np.testing.assert_allclose(R, formula(l, v, 0.6, 0.5, 40), rtol=RTOL, atol=0)
    assert THETA[np.argmax(R[:, 2])] == incident  # the mirror direction, θo = θi
    assert R[:, 2].max() == pytest.approx(0.6 * decode(COLOR)[2] * l[2] + 0.5 * decode(SPECULAR_COLOR)[2], rel=RTOL)


def ward(l, v, t, roughness, ks=1.0):
    """Ward's w (times π, docs/models.md#anisotropic) times k_s·max(n·l, 0) (k_d = 0, C_s white), n = z."""
    n = np.array([0.0, 0.0, 1.0])
    b = np.cross(n, t)
    h = l + v
    ax, ay = roughness
    nl, nv = l[2], v[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        w = np.exp(-((h @ t / ax) ** 2 + (h @ b / ay) ** 2) / h[:, 2] ** 2) / (4 * ax * ay * np.sqrt(nl * nv))
    return np.where((nl > 0) & (nv > 0), ks * nl * w, 0.0)


def half_width(theta: np.ndarray, values: np.ndarray) -> float:
    """Degrees between the two angles where ``values`` (one peak) falls to half its maximum."""
    above = theta[values >= values.max() / 2]
    return float(above.max() - above.min())


WARD = {"model": "anisotropic", "diffuse": 0.0, "specular": 1.0, "roughness": [0.3, 0.1]}


@pytest.mark.parametrize("tangent", [[1, 0, 0], [0, 1, 0], [1, 1, 0.5]])
@pytest.mark.parametrize("incident", (0.0, 30.0, 60.0))
def test_ward_matches_the_formula(tangent, incident):
    l, v = plane(incident)
    t = np.asarray(tangent, dtype=np.float64)
    t = (t - t[2] * np.array([0, 0, 1.0])) / np.linalg.norm(t[:2])  # its n part removed
    R = lobe(WARD | {"tangent": tangent}, incident, THETA)
    np.testing.assert_allclose(R, np.repeat(ward(l, v, t, (0.3, 0.1))[:, None], 3, axis=1), rtol=RTOL, atol=0)


def test_ward_is_elongated_along_the_tangent():
    """α_x = 0.3 along t, α_y = 0.1 along b: the lobe in the plane containing t is the wider,
    by about α_x/α_y (at normal incidence w ∝ exp(−tan²(θ/2)/α²)/sqrt(cos θ)): measured 3.08
    (58.5° against 19.0° on the 0.25° grid); ±5 %. On the hemisphere, 20° off the normal, the
    values along t and along b differ 15.9-fold."""
    along_t = half_width(THETA, lobe(WARD | {"tangent": [1, 0, 0]}, 0, THETA)[:, 0])  # plane of incidence ∋ t
    along_b = half_width(THETA, lobe(WARD | {"tangent": [0, 1, 0]}, 0, THETA)[:, 0])  # plane of incidence ∋ b
    assert along_t / along_b == pytest.approx(3.0, rel=0.05)
    # the same on the 3D lobe's hemisphere: along x (φ = 0) against along y (φ = 90°), 20° off the normal
    dirs, _, R = hemisphere(WARD | {"tangent": [1, 0, 0]}, 0.0)
    at = lambda x, y: R[np.argmin(np.linalg.norm(dirs - [x, y, np.sqrt(1 - x * x - y * y)], axis=1)), 0]
    s = np.sin(np.radians(20))
    assert at(s, 0) > 10 * at(0, s)
    assert at(s, 0) == pytest.approx(at(-s, 0), rel=RTOL) and at(0, s) == pytest.approx(at(0, -s), rel=RTOL)


def test_the_hemisphere_holds_the_formula_at_every_direction():
    dirs, faces, R = hemisphere(WARD | {"tangent": [1, 0, 0]}, 30.0, step_deg=5.0)
    assert dirs.shape == (1 + 18 * 72, 3) and faces.shape == (72 + 17 * 72 * 2, 3)
    np.testing.assert_allclose(np.linalg.norm(dirs, axis=1), 1.0, rtol=1e-15)
    assert dirs[:, 2].min() == 0.0 and faces.min() == 0 and faces.max() == len(dirs) - 1
    l, _ = plane(30.0)
    np.testing.assert_allclose(R[:, 0], ward(l, dirs, np.array([1.0, 0, 0]), (0.3, 0.1)), rtol=RTOL, atol=0)


def test_a_tangent_from_the_mesh_is_taken_as_x():
    np.testing.assert_array_equal(lobe(WARD | {"tangent": "u"}, 30, THETA), lobe(WARD | {"tangent": [1, 0, 0]}, 30, THETA))


@pytest.fixture(scope="module")
def lambert_brdf(tmp_path_factory):
    path = tmp_path_factory.mktemp("brdf") / "lambert.binary"
    merl.write(path, lambert_table(COLOR))  # C/π: renders as lambert with colour C
    return path


@pytest.mark.parametrize("incident", INCIDENTS)
def test_a_measured_table_of_c_over_pi_gives_the_lambert_lobe(lambert_brdf, incident):
    R = lobe({"model": "measured", "file": str(lambert_brdf)}, incident, THETA)
    expected = decode(COLOR) * np.cos(np.radians(incident))
    # docs/models.md#measured: 0 where n·v <= 0, i.e. at the grazing ends θo = ±90° (lambert has no such test)
    np.testing.assert_allclose(R[1:-1], np.broadcast_to(expected, R[1:-1].shape), rtol=RTOL, atol=0)
    assert not R[[0, -1]].any()


def test_colour_by_data_uses_the_colormaps_mid_range_colour():
    R = lobe({"model": "lambert", "color": {"array": "elevation", "cmap": "viridis"}}, 0, THETA)
    mid = np.asarray(matplotlib.colormaps["viridis"].resampled(256)(128)[:3])  # entry ⌊N/2⌋ of N = 256
    lo, hi = decode(mid - 1 / 255), decode(mid)  # VTK stores it in 8 bits, rounded down
    assert np.all((R >= lo - 1e-12) & (R <= hi + 1e-12))
    assert np.ptp(R, axis=0).max() == 0


def test_gooch_and_unlit_are_flat():
    incident = 40.0
    gooch = lobe({"model": "gooch", "color": COLOR}, incident, THETA)
    t = (1 + np.cos(np.radians(incident))) / 2
    c = decode(COLOR)
    tone = lambda c: t * (np.array([0.4, 0.4, 0.0]) + 0.6 * c) + (1 - t) * (np.array([0.0, 0.0, 0.4]) + 0.2 * c)  # noqa: E731
    expected = decode(tone(np.asarray(COLOR, dtype=float)))  # tone_space display: on the encoded colour, decoded
    np.testing.assert_allclose(gooch, np.broadcast_to(expected, gooch.shape), rtol=RTOL, atol=0)
    linear = lobe({"model": "gooch", "color": COLOR, "tone_space": "linear"}, incident, THETA)
    np.testing.assert_allclose(linear, np.broadcast_to(tone(c), linear.shape), rtol=RTOL, atol=0)
    unlit = lobe({"model": "unlit", "color": COLOR}, incident, THETA)
    np.testing.assert_allclose(unlit, np.broadcast_to(c, unlit.shape), rtol=RTOL, atol=0)


@pytest.mark.parametrize("args, path, message", [
    (({"model": "phong"}, 90, THETA), "incident_deg", "expected degrees in [0, 90), got 90"),
    (({"model": "phong"}, -1, THETA), "incident_deg", "expected degrees in [0, 90), got -1"),
    (({"model": "phong"}, 30, [0, 91]), "theta_out_deg", "expected a sequence of degrees in [-90, 90]"),
    (({"model": "phong", "shininess": -1}, 30, THETA), "material.shininess", "must be >= 0.0, got -1"),
])
def test_python_errors_name_the_argument(args, path, message):
    with pytest.raises(PipelineError) as err:
        lobe(*args)
    assert str(err.value) == f"lobe {path}: {message}"


SCENE = """\
objects:
  - name: plastic
    source: {primitive: sphere}
    material: {model: blinn_phong, color: [0.8, 0.5, 0.2], shininess: 40}
  - source: {primitive: cube}
    material: {model: lambert}
"""


@pytest.fixture
def scene(tmp_path):
    path = tmp_path / "scene.yaml"
    path.write_text(SCENE)
    return path


def test_the_csv_holds_the_lobe(scene, tmp_path, capsys):
    assert main(["lobe", str(scene), "--incident", "25", "--step", "5", "-o", str(tmp_path / "lobe.png"),
                 "--csv", str(tmp_path / "lobe.csv")]) == 0
    out = capsys.readouterr().out
    assert "peak R = (" in out and "at θo = 25°" in out and "note: ambient light is left out" in out
    with open(tmp_path / "lobe.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["theta_out_deg", "r", "g", "b"] and len(rows) == 1 + 37
    table = np.array(rows[1:], dtype=np.float64)
    np.testing.assert_array_equal(table[:, 0], np.arange(-90, 91, 5))
    material = {"model": "blinn_phong", "color": [0.8, 0.5, 0.2], "shininess": 40}
    np.testing.assert_array_equal(table[:, 1:], lobe(material, 25, table[:, 0]))  # float64 round-trips


def not_blank(image: np.ndarray) -> bool:
    return image.std() > 10 and len(np.unique(image.reshape(-1, image.shape[-1]), axis=0)) > 50


def test_example_invocation_writes_both_pngs(tmp_path):
    """The README's command line, as a user runs it (the example's MERL table of Ward's steel)."""
    result = run_cli("lobe", ROOT / "configs" / "measured_vs_analytic.yaml", "--incident", "45", "-o", "lobe.png",
                     "--csv", "lobe.csv", cwd=tmp_path)
    assert result.returncode == 0 and result.stderr == ""
    assert result.stdout.splitlines() == ["measured (measured), θi = 45°: peak R = (6.87, 6.879, 6.897) at θo = 47°",
                                          "wrote lobe.png, lobe_3d.png, lobe.csv"]
    for name in ("lobe.png", "lobe_3d.png"):
        assert (tmp_path / name).read_bytes().startswith(PNG_SIGNATURE)
        assert not_blank(read_png(tmp_path / name)), name


def test_log_plot_of_a_flat_lobe_and_the_notes(tmp_path, capsys):
    path = tmp_path / "scene.yaml"
    path.write_text("objects:\n  - source: {primitive: sphere}\n    material: {model: lambert}\n"
                    "  - name: brushed\n    source: {primitive: sphere}\n    material: {model: anisotropic, "
                    "color: {array: elevation, cmap: viridis}, tangent: curvature}\n")
    assert main(["lobe", str(path), "--object", "objects[0]", "--log", "-o", str(tmp_path / "flat.png")]) == 0
    out = capsys.readouterr().out
    assert "for every θo" in out and not_blank(read_png(tmp_path / "flat.png"))
    assert main(["lobe", str(path), "--object", "brushed", "-o", str(tmp_path / "brushed.png")]) == 0
    notes = [line for line in capsys.readouterr().out.splitlines() if line.startswith("note: ")]
    assert notes == ["note: ambient light is left out: R is what one light of E = 1 gives",
                     "note: C_d is the viridis colormap's mid-range colour (linear 0.01444, 0.2789, 0.2623): "
                     "the object's colour follows its data",
                     "note: the tangent is x, the plane of incidence's axis: the material's comes from a mesh"]


@pytest.mark.parametrize("material", [
    "{model: blinn_phong, color: [0.8, 0.5, 0.2], shininess: 40}",  # peak R 1.4
    "{model: blinn_phong, color: [0.8, 0.5, 0.2], metal: true, specular: 20, shininess: 40}",  # peak R 12.6
])
def test_the_3d_lobe_shows_the_materials_colour(tmp_path, material):
    """Orange-hued pixels that are not the light's arrow: measured 11520 and 6605 of 640×480 (a
    camera put below the surface by a large lobe, as once happened, showed none)."""
    (tmp_path / "scene.yaml").write_text(f"objects:\n  - source: {{primitive: sphere}}\n    material: {material}\n")
    assert main(["lobe", str(tmp_path / "scene.yaml"), "-o", str(tmp_path / "lobe.png")]) == 0
    image = read_png(tmp_path / "lobe_3d.png").astype(int)
    assert image.shape == (480, 640, 3)
    orange = (image[..., 0] > image[..., 1] + 40) & (image[..., 1] > image[..., 2] + 40)
    arrow = np.abs(image - [255, 165, 0]).sum(axis=-1) < 6  # unlit "orange"
    assert (orange & ~arrow).sum() > 4000


NOT_REPLACED = "the output exists and is not a PNG shadepipe wrote; not replaced (use --force to replace it)"


@pytest.mark.parametrize("extra, message", [
    (["--object", "nope"], "{scene} --object: no object named 'nope'; the file's objects: plastic, objects[1]"),
    (["-o", "{tmp}/lobe.jpg"], "-o {tmp}/lobe.jpg: the output must be a .png file, got 'lobe.jpg'"),
    (["-o", "{tmp}/missing/lobe.png"], "-o {tmp}/missing/lobe.png: the output folder {tmp}/missing does not exist"),
    (["-o", "{tmp}/notes.png"], "-o {tmp}/notes.png: " + NOT_REPLACED),
    (["-o", "{tmp}/text.png"], "-o {tmp}/text.png (its 3D lobe {tmp}/text_3d.png): " + NOT_REPLACED),
    (["--csv", "{tmp}/folder.csv"], "--csv {tmp}/folder.csv: the output is a folder"),
    (["--csv", "{scene}"], "--csv {scene}: the output must be a .csv file, got 'scene.yaml'"),
    (["--csv", "{tmp}/lobe_3d.png"], "--csv {tmp}/lobe_3d.png: the output is one of the plots; choose another name"),
])
def test_bad_input_is_exit_2_and_nothing_is_written(scene, tmp_path, capsys, extra, message):
    (tmp_path / "notes.png").write_text("my notes")
    (tmp_path / "text_3d.png").write_text("my notes")
    (tmp_path / "folder.csv").mkdir()
    before = sorted(tmp_path.iterdir())
    args = [a.format(tmp=tmp_path, scene=scene) for a in extra]
    if "-o" not in args:
        args += ["-o", str(tmp_path / "lobe.png")]
    assert main(["lobe", str(scene), *args]) == 2
    assert capsys.readouterr().err == message.format(tmp=tmp_path, scene=scene) + "\n"
    assert sorted(tmp_path.iterdir()) == before and (tmp_path / "notes.png").read_text() == "my notes"


def test_a_bad_pipeline_file_names_the_file_and_field(tmp_path, capsys):
    path = tmp_path / "bad.yaml"
    path.write_text("objects:\n  - source: {primitive: sphere}\n    material: {model: measured, file: nothing.binary}\n")
    assert main(["lobe", str(path), "-o", str(tmp_path / "lobe.png")]) == 2
    missing = f"measured BRDF file not found: {tmp_path}/nothing.binary"
    assert capsys.readouterr().err == f"{path}:3 objects[0].material.file: {missing}\n"
    assert main(["lobe", str(tmp_path / "none.yaml"), "-o", str(tmp_path / "lobe.png")]) == 2
    assert f"{tmp_path / 'none.yaml'}: " in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml"]


@pytest.mark.parametrize("option, value, expected", [
    ("--incident", "90", "expected degrees from the normal in [0, 90), got '90'"),
    ("--incident", "-5", "expected degrees from the normal in [0, 90), got '-5'"),
    ("--incident", "nan", "expected degrees from the normal in [0, 90), got 'nan'"),
    ("--step", "7", "expected degrees that divide 90 (e.g. 0.5, 1, 5), at least 0.01; got '7'"),
])
def test_bad_options_are_exit_2(scene, tmp_path, capsys, option, value, expected):
    with pytest.raises(SystemExit) as exit_:
        main(["lobe", str(scene), option, value, "-o", str(tmp_path / "lobe.png")])
    assert exit_.value.code == 2
    assert capsys.readouterr().err.splitlines()[-1] == f"shadepipe lobe: error: argument {option}: {expected}"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scene.yaml"]


def test_fluorescence_adds_white_lights_reradiation_at_every_viewer():
    """White RGB light is D65 under the default reduction, so the lobe's added term is D65's 1 nm
    double sum (written here from colour-science's data): k_d · cos θi · sRGB(Σ ê(λo) Σ_{λi<λo} q·a·E)."""
    import colour

    fl = {"absorption": {"wavelengths": [320, 420, 480], "values": [0, 0.85, 0]},
          "emission": {"wavelengths": [500, 550, 620], "values": [0, 1, 0]}, "quantum_yield": 0.6}
    plain = {"model": "lambert", "color": [0.1, 0.1, 0.1], "diffuse": 0.7, "ambient": 0.0}
    incident = 30.0
    added = lobe({**plain, "fluorescence": fl}, incident, THETA) - lobe(plain, incident, THETA)

    nm = np.arange(380, 731)
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].copy().align(colour.SpectralShape(380, 730, 1)).values
    d65 = colour.SDS_ILLUMINANTS["D65"].copy().align(colour.SpectralShape(380, 730, 1)).values
    d65 = d65 / (d65 @ cmfs[:, 1])  # a white reflector under it has Y = 1
    a = np.interp(nm, [320, 420, 480], [0, 0.85, 0])
    e = np.interp(nm, [500, 550, 620], [0, 1, 0])
    absorbed = 0.6 * a * d65
    out = (e / e.sum()) * np.concatenate([[0.0], np.cumsum(absorbed)[:-1]])  # λi < λo
    rgb = colour.models.RGB_COLOURSPACE_sRGB.matrix_XYZ_to_RGB @ (out @ cmfs)
    expected = 0.7 * np.cos(np.radians(incident)) * rgb
    assert rgb[1] > 0.05  # yellow-green: the test sees the term
    # measured: 3e-7 off (the reflectance basis sums to 1 within 1e-5); a wrong reduction is > 1e-2 off
    assert np.abs(added - expected).max() < 1e-4
