"""``shadepipe compare``: the error a user's scene has against the float64 reference, and its cost."""
import json

import numpy as np
import pytest
import pyvista as pv

from pipeline.analysis import compare
from tests.conftest import run_cli

SCENE = """\
render: {size: [120, 90], background: black}
lights: [{type: directional, direction: [-1, -1, -1]}]
objects:
  - name: ball
    source: {primitive: sphere, radius: 1, resolution: 24}
    material: {model: blinn_phong, color: tan, specular: 0.5}
"""


def test_fine_sphere_small_error_coarse_sphere_large(tmp_path):
    (tmp_path / "scene.yaml").write_text(SCENE)
    result = run_cli("compare", tmp_path / "scene.yaml", "--resolutions", "6,128,6", "--interpolations", "phong,flat",
                     "-o", tmp_path / "new" / "folder")
    assert result.returncode == 0 and result.stderr == "", result.stderr
    out = tmp_path / "new" / "folder"  # made, as batch makes its -o
    run = json.loads((out / "report.json").read_text())
    assert "llvmpipe" in run["renderer"] or run["renderer"] != "unknown"
    report = {v["name"]: v for v in run["variants"]}
    assert set(report) == {"phong res 6", "phong res 128", "flat res 6", "flat res 128"}
    fine, coarse = report["phong res 128"]["objects"][0], report["phong res 6"]["objects"][0]
    assert fine["label"] == "ball" and fine["pixels"] > 1500 and fine["reference"] == "exact"
    assert fine["mean"] < 0.1 and coarse["mean"] > 2.0  # a 6-segment sphere is far from the sphere
    assert report["flat res 128"]["objects"][0]["mean"] > fine["mean"]  # flat costs accuracy at any tessellation
    for v in report.values():
        lo, hi = v["frame_ms_quartiles"]
        assert 0 < lo <= v["frame_ms"] <= hi and v["frame_cpu_ms"] > 0 and v["first_frame_ms"] > 0
    assert "phong res 128" in result.stdout and "ball" in result.stdout and f"renderer: {run['renderer']}" in result.stdout
    for name in ("error_phong_res_6.png", "error_flat_res_128.png", "trade.png"):
        image = pv.read(out / name)
        assert image.n_points > 100 * 100


def test_bad_files_exit_2(tmp_path):
    (tmp_path / "bad.yaml").write_text("objects: [{source: {primitive: teapot}}]\n")
    bad = run_cli("compare", tmp_path / "bad.yaml", "-o", tmp_path)
    assert bad.returncode == 2 and "objects[0].source" in bad.stderr and "Traceback" not in bad.stderr
    assert run_cli("compare", tmp_path / "bad.yaml", "--resolutions", "2").returncode == 2


def test_edge_lines_and_scalar_bars_are_left_out_of_the_figures(tmp_path):
    """The reference draws no edge lines or scalar bars: their pixels are not the shading's
    error. A Gooch cube (crease lines along its edges) with a colormap bar: measured mean
    7.2 with them counted, 0.000 left out."""
    path = tmp_path / "cube.yaml"
    path.write_text(
        "version: 1\nrender: {size: [160, 120]}\n"
        "camera: {position: [2.5, 2, 3], focal_point: [0, 0, 0]}\n"
        "lights: [{type: directional, direction: [-1, -2, -1.5]}]\n"
        "objects:\n  - source: {primitive: cube, size: 1.5}\n"
        "    filters: [{elevation: {low: [0, -1, 0], high: [0, 1, 0]}}]\n"
        "    material: {model: gooch, color: {array: elevation, cmap: viridis, scalar_bar: true}}\n"
        "    edges: {silhouette: true, crease: true, width: 2}\n"
    )
    result = run_cli("compare", path, "-o", tmp_path)
    assert result.returncode == 0, result.stderr
    [cube] = json.loads((tmp_path / "report.json").read_text())["variants"][0]["objects"]
    assert cube["mean"] < 0.05 and cube["max"] < 3


def test_resolutions_on_a_scene_of_mesh_files_is_an_argument_error(tmp_path):
    """They would all be the same scene: exit 2 before any rendering, nothing written."""
    mesh = tmp_path / "ball.vtp"
    pv.Sphere().save(mesh)
    (tmp_path / "scene.yaml").write_text(f"objects: [{{source: {{file: {mesh}}}}}]\n")
    result = run_cli("compare", tmp_path / "scene.yaml", "--resolutions", "8,16", "-o", tmp_path / "out")
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert result.stderr.strip().endswith("--resolutions: applies to primitives' source.resolution; this scene has no "
                                          "primitive with one (its sources are mesh files)")
    assert not (tmp_path / "out").exists()
    plain = run_cli("compare", tmp_path / "scene.yaml", "-o", tmp_path / "out")  # a mesh's error can be 0: no log-axis warning
    assert plain.returncode == 0 and plain.stderr == "", plain.stderr


def test_an_output_that_is_a_file_is_refused(tmp_path):
    (tmp_path / "scene.yaml").write_text(SCENE)
    (tmp_path / "taken").write_text("mine")
    result = run_cli("compare", tmp_path / "scene.yaml", "-o", tmp_path / "taken")
    assert result.returncode == 2 and "exists and is not a folder" in result.stderr
    assert (tmp_path / "taken").read_text() == "mine"


def test_every_error_map_of_a_run_shares_one_scale():
    maps = [np.array([[0.1, 0.2], [np.nan, 0.3]]), np.array([[4.0, 6.0], [8.0, np.nan]]), np.full((2, 2), np.nan)]
    assert compare.error_scale(maps) == pytest.approx(np.nanpercentile(maps[1], 95))
    assert compare.error_scale(maps[:1]) == 1.0  # at least 1
