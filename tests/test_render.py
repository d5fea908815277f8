"""End-to-end renders: the pixels users get from the CLI, from Scene.render() and from Scene.plotter()."""
import numpy as np
import pytest

import pipeline
from pipeline.files.png import read_png
from pipeline.reference import delta_e, render_reference
from pipeline.shaders.binding import ShaderBinding, compile_errors_raised
from pipeline.shaders.composed import ComposedShader
from tests.conftest import (
    CONFIGS,
    REFERENCE_MEAN,
    REFERENCE_P99,
    ROOT,
    interior,
    run_cli,
)


@pytest.mark.parametrize("config", CONFIGS, ids=lambda p: p.stem)
def test_every_example_config_renders(config):
    scene = pipeline.load(config)
    first = scene.render()
    w, h = scene.config.render.size
    assert first.shape == (h, w, 3) and first.dtype == np.uint8
    background = np.rint(np.array(scene.config.render.background.encoded) * 255)
    covered = np.any(first != background, axis=2).mean()
    assert 0.03 < covered < 0.97, f"{config.name}: {covered:.1%} of pixels differ from the background"
    assert len(np.unique(first.reshape(-1, 3), axis=0)) > 50, "shading should vary across the image"
    np.testing.assert_array_equal(first, scene.render(), err_msg="samples: 0 must be bit-identical run to run")


def test_cli_render_and_plotter_give_identical_pixels(tmp_path):
    config = ROOT / "configs" / "lambert_sphere.yaml"
    out = tmp_path / "cli.png"
    result = run_cli("render", config, "-o", out, "--size", "200x150")
    assert result.returncode == 0, result.stderr
    assert result.stderr == "", "no X-server or VTK warning may reach the user"
    assert f"wrote {out} (200x150) in " in result.stdout
    cli = read_png(out)
    scene = pipeline.load(config)
    api = scene.render((200, 150))
    pl = scene.plotter((200, 150))
    shown = pl.screenshot(return_img=True)
    pl.close()
    np.testing.assert_array_equal(cli, api)
    np.testing.assert_array_equal(shown, api)


def test_lambert_matches_float64_ray_cast(sphere_scene):
    spec = sphere_scene(
        {"model": "lambert", "color": "tan", "ambient": 1.0},
        [{"type": "directional", "direction": [-1, -1, -1]}],
        ambient={"intensity": 0.2},
    )
    scene = pipeline.load(spec)
    gpu = scene.render()
    ref = render_reference(scene)
    mask = interior(ref.object_index >= 0)
    de = delta_e(gpu, ref.pixels)[mask]
    assert mask.sum() > 3000
    # the bound; the per-model matrix in test_lighting_reference holds 0.5
    assert de.mean() <= REFERENCE_MEAN, de.mean()
    assert np.percentile(de, 99) <= REFERENCE_P99


def iec_encode(c):
    return 12.92 * c if c <= 0.0031308 else 1.055 * c ** (1 / 2.4) - 0.055


@pytest.mark.parametrize("color_space", ["linear", "display"])
def test_lambert_pixel_equals_hand_computed_value(color_space):
    """A plane facing the camera, grey 0.5 (sRGB), light at 60° to its normal: R = k_d C_d cos 60°."""
    scene = pipeline.load({
        "render": {"size": [64, 64], "color_space": color_space},
        "camera": {"position": [0, 0, 3], "focal_point": [0, 0, 0], "projection": "parallel", "parallel_scale": 0.25},
        "lights": [{"type": "directional", "direction": [0, -np.sin(np.pi / 3), -0.5]}],
        "objects": [{"source": {"primitive": "plane", "size": 2}, "material": {"model": "lambert", "color": [0.5, 0.5, 0.5], "ambient": 0}}],
    })
    pixel = scene.render()[32, 32]
    if color_space == "linear":
        expected = round(255 * iec_encode(((0.5 + 0.055) / 1.055) ** 2.4 * 0.5))
    else:
        expected = round(255 * 0.5 * 0.5)
    assert np.abs(pixel.astype(int) - expected).max() <= 1, (pixel, expected)


def test_unlit_writes_the_colour_and_background_as_given():
    scene = pipeline.load({
        "render": {"size": [40, 30], "background": "#336699"},
        "objects": [{"source": {"primitive": "sphere", "radius": 1}, "material": {"model": "unlit", "color": "#ff8800"}}],
    })
    img = scene.render()
    assert img[15, 20].tolist() == [255, 136, 0]
    assert img[0, 0].tolist() == [0x33, 0x66, 0x99]


def test_broken_shader_raises_with_the_compile_log():
    scene = pipeline.load({"render": {"size": [32, 32]}, "objects": [{"source": {"primitive": "cube"}}]})
    pl = scene.plotter()
    actor = pl.renderer.GetActors().GetLastActor()
    ShaderBinding(actor, ComposedShader(fragment_dec="", fragment_impl="fragOutput0 = vec4(undefined_thing, 1.0);\n"))
    with pytest.raises(pipeline.ShaderCompileError, match="undefined_thing"):
        with compile_errors_raised():
            pl.ren_win.Render()
    pl.close()


def test_cli_exit_codes_and_nothing_half_written(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("objects:\n  - source: {primitive: sphere}\n    material: {model: lambert, diffuse: -1}\n")
    out = tmp_path / "out.png"
    result = run_cli("render", bad, "-o", out)
    assert result.returncode == 2
    assert result.stderr.strip() == f"{bad}:3 objects[0].material.diffuse: must be >= 0.0, got -1"
    assert "Traceback" not in result.stderr
    assert not out.exists() and list(tmp_path.iterdir()) == [bad]

    assert run_cli("validate", bad).returncode == 2
    assert run_cli("render", bad, "--size", "12by4").returncode == 2
    assert run_cli("render", tmp_path / "missing.yaml").returncode == 2
    good = tmp_path / "good.yaml"
    good.write_text("objects:\n  - source: {primitive: cube}\n")
    ok = run_cli("validate", good)
    assert ok.returncode == 0 and "ok (1 object(s), 1 light(s))" in ok.stdout
    assert run_cli("render", good, "-o", tmp_path / "no" / "dir.png").returncode == 2
    rendered = run_cli("render", good, cwd=tmp_path)
    assert rendered.returncode == 0 and (tmp_path / "good.png").exists()


def test_cli_schema_is_json():
    import json

    result = run_cli("schema")
    assert result.returncode == 0
    assert json.loads(result.stdout)["title"].startswith("shadepipe")


def test_verbose_render_reports_what_clean_removed(tmp_path):
    import pyvista as pv

    sphere = pv.Sphere(theta_resolution=12, phi_resolution=12)
    faces = sphere.regular_faces
    doubled = pv.PolyData(sphere.points, np.hstack([np.full((2 * len(faces), 1), 3), np.vstack([faces, faces])]).ravel())
    doubled.save(tmp_path / "doubled.vtp")
    config = tmp_path / "scene.yaml"
    config.write_text("objects:\n  - name: ball\n    source: {file: doubled.vtp}\n    filters: [{clean: {}}]\n")
    result = run_cli("render", config, "-o", tmp_path / "out.png", "-v")
    assert result.returncode == 0, result.stderr
    assert f"removed duplicate faces: {len(faces)}" in result.stdout


def test_objects_with_the_same_name_are_all_drawn():
    objects = [{"name": "part", "source": {"primitive": "sphere"}, "transform": {"translate": [x, 0, 0]},
                "material": {"model": "unlit", "color": c}} for x, c in ((-1, "red"), (1, "blue"))]
    img = pipeline.load({"render": {"size": [120, 60], "background": "black"}, "objects": objects}).render()
    assert np.all(img == [255, 0, 0], axis=2).sum() > 100 and np.all(img == [0, 0, 255], axis=2).sum() > 100


def test_out_of_gamut_background_and_edge_colours_are_clamped():
    scene = pipeline.load({"render": {"size": [40, 30], "background": {"temperature": 1500}},
                           "objects": [{"source": {"primitive": "cube"}, "edges": {"crease": True, "color": {"temperature": 2000}}}]})
    img = scene.render()
    assert img[0, 0].tolist() == scene.config.render.background.pixel().tolist()
    assert img[0, 0, 0] == 255  # a 1500 K blackbody at luminance 1 is brighter than sRGB red


def test_fitted_parallel_camera_fits_portrait_windows():
    img = pipeline.load({"render": {"size": [60, 180], "background": "black"}, "camera": {"projection": "parallel"},
                         "objects": [{"source": {"primitive": "sphere", "radius": 1}, "material": {"model": "unlit"}}]}).render()
    cols = np.nonzero(np.any(img > 0, axis=(0, 2)))[0]
    assert cols.min() > 0 and cols.max() < 59


def test_validate_resolves_the_camera_and_output_errors_name_the_field(tmp_path):
    bad = tmp_path / "cam.yaml"
    bad.write_text("camera: {position: [0, 0, 0], focal_point: [0, 0, 0]}\nobjects:\n  - source: {primitive: cube}\n")
    result = run_cli("validate", bad)
    assert result.returncode == 2 and "camera: camera.position and camera.focal_point coincide" in result.stderr
    out = tmp_path / "out.yaml"
    out.write_text("render: {output: nowhere/x.png}\nobjects:\n  - source: {primitive: cube}\n")
    result = run_cli("render", out)
    assert result.returncode == 2
    assert result.stderr.startswith(f"{out}:1 render.output: the output folder ")
