"""``shadepipe tune`` / ``pipeline.tune``: the cheapest settings within an error budget, measured.

Every check looks at what a user gets: the tuned file (its keys, its comments, the user's own
text), the tuned render's error measured here independently against the float64 reference,
exit codes and messages, and the search against an exhaustive one.
"""
from __future__ import annotations

import math
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import pyvista as pv
import yaml

import pipeline
from pipeline.analysis import tune as tune_module
from pipeline.analysis import tune_measure
from pipeline.analysis.compare import measure
from pipeline.analysis.tune_candidates import apply, halvings, ladder
from pipeline.analysis.tune_scene import with_viewer
from pipeline.cli import main
from pipeline.config import load_config
from pipeline.files.png import write_png
from pipeline.reference import delta_e, render_reference
from tests.conftest import cli_env, interior, run_cli

SCENE = """\
# a ball and a scan: the user's comment stays
version: 1
render: {size: [80, 60]}   # small on purpose
lights:
  - {type: directional, direction: [-1, -1, -1]}
objects:
  - name: ball
    source: {primitive: sphere, resolution: 64}
    transform: {translate: [-0.6, 0, 0]}
    material: {model: blinn_phong, color: tan}   # the user's note
  - name: scan
    source: {file: scan.ply}
    transform: {translate: [0.6, 0, 0]}
    material: {model: lambert, color: steelblue}
"""


def _p95(image: np.ndarray, truth, k: int) -> float:
    mask = interior(truth.object_index == k)
    return float(np.percentile(delta_e(image[..., :3], truth.pixels)[mask], 95))


def bumpy_scan(path) -> None:
    """A 3,040-face sphere with bumps, its true normals: decimated to 512 faces it is off by more than 1."""
    s = pv.Sphere(theta_resolution=40, phi_resolution=40)
    p = np.asarray(s.points)
    theta, phi = np.arctan2(p[:, 1], p[:, 0]), np.arccos(np.clip(p[:, 2] / np.linalg.norm(p, axis=1), -1, 1))
    s.points = p * (1 + 0.06 * np.sin(6 * theta) * np.sin(6 * phi))[:, None]
    s.compute_normals().save(path)


def test_tuned_file_renders_within_budget_of_the_truth(tmp_path):
    bumpy_scan(tmp_path / "scan.ply")
    (tmp_path / "s.yaml").write_text(SCENE)
    result = run_cli("tune", "s.yaml", "--max-error", "1", "-o", "tuned.yaml", "--report", "plots", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    text = (tmp_path / "tuned.yaml").read_text()
    assert text.startswith("# shadepipe tune: ΔE00 p95 <= 1")
    for kept in ("# a ball and a scan: the user's comment stays", "render: {size: [80, 60]}   # small on purpose",
                 "material: {model: blinn_phong, color: tan}   # the user's note"):
        assert kept in text
    data = yaml.safe_load(text)
    ball, scan = data["objects"]
    assert ball["source"]["resolution"] < 64  # Phong-identical well below 64 at 80×60
    faces = int(scan["source"]["file"].removeprefix("tuned-scan-").removesuffix(".vtp"))
    assert 512 < faces < 3040 and pv.read(tmp_path / scan["source"]["file"]).n_cells == faces  # written beside the tuned file
    assert f"lambert {faces} faces" in result.stdout or f"phong {faces} faces" in result.stdout or f"gouraud {faces} faces" in result.stdout
    changed = [line for line in text.splitlines() if "resolution:" in line or "source: {file:" in line]
    assert len(changed) == 2 and all("# tune: " in line and "ΔE00 p95 " in line and " ms (was " in line for line in changed)
    # measured here: the tuned file's render against the truth of the input (exact sphere, undecimated scan)
    truth = render_reference(pipeline.load(tmp_path / "s.yaml"), viewer="local")
    tuned = pipeline.load(tmp_path / "tuned.yaml")
    assert tuned.camera().position == pytest.approx(pipeline.load(tmp_path / "s.yaml").camera().position)
    image = tuned.render()
    for k in (0, 1):
        assert _p95(image, truth, k) <= 1.0
    assert "ball" in result.stdout and "scan" in result.stdout and "tuned scene" in result.stdout
    for name in ("trade_ball.png", "trade_scan.png"):
        assert (tmp_path / "plots" / name).read_bytes().startswith(b"\x89PNG")


def _exhaustive(loaded, obj, camera, truth, max_error, metric):
    """Every candidate of ``obj`` measured; per interpolation the coarsest rung within the budget."""
    best = {}
    for c in ladder(obj.config, obj.mesh.n_cells):
        scene = tune_measure.PinnedScene(pipeline.load(tune_measure.with_objects(loaded, [apply(obj.config, c)])), camera)
        stats = dict(zip(("mean", "p95", "max"), tune_measure.object_stats(*measure(scene), truth, obj.index)))
        if stats[metric] <= max_error and c.interpolation not in best:
            best[c.interpolation] = c
    return best


SPHERE = {"primitive": "sphere", "resolution": 32}
#: Under a near point light a plane is exact at resolution 1 with Phong, while Gouraud needs more
#: rungs: the ladder's lowest rung passes for one interpolation and not for another.
PLANE = {"primitive": "plane", "size": 2, "resolution": 16}
NEAR = {"type": "point", "position": [0.3, 0.2, 0.6], "falloff": "inverse_square"}


@pytest.mark.parametrize("source, light, metric, budget, lowest", [
    (SPHERE, {"type": "directional", "direction": [-1, -1, -1]}, "p95", 1.0, None),
    (SPHERE, {"type": "directional", "direction": [-1, -1, -1]}, "mean", 3.0, 8),
    (PLANE, NEAR, "p95", 0.5, 1),
])
def test_search_never_skips_a_cheaper_candidate_within_budget(source, light, metric, budget, lowest):
    cfg = {"render": {"size": [60, 45]}, "camera": {"position": [0, 0, 3], "focal_point": [0, 0, 0]}, "lights": [light],
           "objects": [{"source": source, "material": {"model": "blinn_phong", "color": "white"}}]}
    loaded = load_config(cfg)
    scene = pipeline.load(loaded)
    truth = tune_measure.truth_of(loaded)
    result = tune_module.search(loaded, budget, metric)
    expected = _exhaustive(with_viewer(loaded, result.viewer), scene.objects[0], scene.camera(), truth, budget, metric)
    found = {}
    for t in result.objects[0].trials:
        if t.error(metric) <= budget:
            found.setdefault(t.candidate.interpolation, t.candidate)
    assert found == expected  # per interpolation, the same coarsest rung within the budget
    assert result.objects[0].chosen.candidate in expected.values()
    if lowest is not None:  # the case reaches the ladder's low end
        assert min(c.resolution for c in expected.values()) == lowest
    if source is PLANE:
        assert expected["phong"].resolution == 1 and expected["gouraud"].resolution > 1


def test_python_api_returns_the_tuned_scene_and_the_table():
    cfg = {"render": {"size": [60, 45]}, "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
           "objects": [{"name": "ball", "source": {"primitive": "sphere", "resolution": 48},
                        "material": {"model": "blinn_phong", "shininess": 64}}]}
    scene, result = pipeline.tune(pipeline.load(cfg), max_error=2.0)
    assert isinstance(scene, pipeline.Scene)
    assert scene.config.objects[0].source.resolution == result.objects[0].chosen.candidate.resolution < 48
    table = result.table()
    assert "ball" in table and "* " in table and "candidates in" in table
    assert result.verified[0].p95 <= 2.0
    viewers = {v.viewer: v.worst for v in result.viewer_trials}
    assert viewers["infinite"] > viewers["local"]  # perspective: one view vector is off near the highlight


def test_impossible_budget_names_the_object_and_writes_nothing(scene, tmp_path):
    result = run_cli("tune", scene, "--max-error", "0.001", "-o", tmp_path / "out.yaml", "--report", tmp_path / "r")
    assert result.returncode == 2
    assert "objects[0]" in result.stderr and "the most accurate" in result.stderr and "measures" in result.stderr
    assert not (tmp_path / "out.yaml").exists() and not (tmp_path / "r").exists()


@pytest.mark.parametrize("args, message", [
    (["--max-error", "0"], "expected a ΔE00 budget > 0"),
    (["--max-error", "-1"], "expected a ΔE00 budget > 0"),
    (["--max-error", "nan"], "expected a ΔE00 budget > 0"),
    (["--max-error", "1", "--metric", "median"], "invalid choice: 'median'"),
])
def test_bad_arguments_are_exit_2(scene, capsys, args, message):
    with pytest.raises(SystemExit) as exc:
        main(["tune", str(scene), *args])
    assert exc.value.code == 2 and message in capsys.readouterr().err


def test_output_in_another_folder_than_relative_meshes_is_refused(tmp_path, capsys):
    pv.Sphere().save(tmp_path / "scan.ply")
    (tmp_path / "s.yaml").write_text(SCENE)
    (tmp_path / "elsewhere").mkdir()
    assert main(["tune", str(tmp_path / "s.yaml"), "--max-error", "1", "-o", str(tmp_path / "elsewhere" / "t.yaml")]) == 2
    assert "relative paths (scan.ply) would not resolve" in capsys.readouterr().err
    assert not list((tmp_path / "elsewhere").iterdir())


def test_output_onto_the_input_is_refused(scene, capsys):
    before = scene.read_bytes()
    assert main(["tune", str(scene), "--max-error", "1", "-o", str(scene)]) == 2
    assert "the output is an input file" in capsys.readouterr().err
    assert scene.read_bytes() == before
    assert main(["tune", str(scene), "--max-error", "1", "-o", str(scene.with_suffix(".png"))]) == 2
    assert "must be a .yaml file" in capsys.readouterr().err


def test_python_api_checks_the_budget():
    for bad in (0.0, -2.0, math.nan, math.inf):
        with pytest.raises(pipeline.PipelineError, match="--max-error"):
            tune_module.check_budget(bad, "p95")
    with pytest.raises(pipeline.PipelineError, match="--metric"):
        tune_module.check_budget(1.0, "median")


def test_spectral_band_count_under_fl2(tmp_path):
    (tmp_path / "c.yaml").write_text("""\
render: {size: [40, 30], background: black}
camera: {position: [0, 0, 10], focal_point: [0, 0, 0], projection: parallel, parallel_scale: 0.6}
lights: [{name: lamp, type: directional, direction: [0, 0, -1], color: {illuminant: FL2}}]
objects:
  - name: red
    source: {primitive: plane, size: 0.9, resolution: 1}
    transform: {translate: [-0.5, 0, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'red'}}
  - name: cyan
    source: {primitive: plane, size: 0.9, resolution: 1}
    transform: {translate: [0.5, 0, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'cyan'}}
""")
    result = run_cli("tune", "c.yaml", "--max-error", "1", "-o", "t.yaml", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    text = (tmp_path / "t.yaml").read_text()
    bands = yaml.safe_load(text)["render"]["spectral"]["bands"]
    assert bands >= 3 and "RGB" in result.stdout  # RGB is far off under FL2: a band count is needed
    assert "spectral: {bands: " in text and "# tune: worst object ΔE00 p95 " in text
    row = re.search(r"^  ([* ]) infinite +([\d.]+) ", result.stdout, re.M)
    assert row and float(row[2]) <= 1.0  # parallel projection, matte patches: the infinite viewer is exact
    assert (row[1] == "*") == ("viewer: infinite" in text)  # written, with its note, when it is chosen
    truth = render_reference(pipeline.load(load_config(tmp_path / "c.yaml").config.model_dump() | {
        "render": {"size": [40, 30], "background": "black", "spectral": {"bands": 96}}}), viewer="local")
    image = pipeline.load(tmp_path / "t.yaml").render()
    assert max(_p95(image, truth, k) for k in (0, 1)) <= 1.0


def test_halvings_end_at_the_file_value():
    assert halvings(400, 3) == [4, 8, 16, 32, 64, 128, 256, 400]
    assert halvings(64, 3) == [4, 8, 16, 32, 64]
    assert halvings(1, 1) == [1] and halvings(4, 3) == [3, 4]


def test_the_written_mesh_has_the_faces_the_table_reports_on_pymeshlabs_cow(tmp_path):
    """pymeshlab's cow (5,804 faces, many creases): its crease faces collapse last, not never, so
    every rung is reached and none keeps every face; the chosen rung's file has the faces the table
    and the tuned file's comment report."""
    import pymeshlab

    cow = Path(pymeshlab.__file__).parent / "tests" / "sample_meshes" / "cow.obj"
    (tmp_path / "cow.yaml").write_text(f"render: {{size: [80, 60]}}\nobjects:\n  - name: cow\n    source: {{file: {cow}}}\n"
                                       "    material: {model: lambert, color: tan}\n")
    result = run_cli("tune", "cow.yaml", "--max-error", "8", "-o", "tuned.yaml", cwd=tmp_path)
    assert result.returncode == 0 and result.stderr == "", result.stderr
    source = yaml.safe_load((tmp_path / "tuned.yaml").read_text())["objects"][0]["source"]
    faces = int(source["file"].removeprefix("tuned-cow-").removesuffix(".vtp"))
    assert faces < 5804 and pv.read(tmp_path / source["file"]).n_cells == faces
    assert f" {faces} faces" in result.stdout and not re.search(r" 5804 faces", result.stdout)  # no rung kept every face
    assert f"decimated to {faces} faces" in (tmp_path / "tuned.yaml").read_text()


def test_objects_whose_names_clean_alike_keep_their_own_meshes_and_plots(tmp_path):
    """``part a`` and ``part/a`` both clean to ``part_a``: each gets its own decimated mesh (its
    own shape, not the other's) and its own trade plot."""
    bumpy_scan(tmp_path / "scan.ply")
    pv.Cube().triangulate().subdivide(4).save(tmp_path / "box.ply")
    (tmp_path / "s.yaml").write_text(
        "render: {size: [80, 60]}\nlights: [{type: directional, direction: [-1, -1, -1]}]\nobjects:\n"
        "  - {name: part a, source: {file: scan.ply}, transform: {translate: [-0.7, 0, 0]}}\n"
        "  - {name: part/a, source: {file: box.ply}, transform: {translate: [0.7, 0, 0]}}\n")
    result = run_cli("tune", "s.yaml", "--max-error", "6", "-o", "tuned.yaml", "--report", "plots", cwd=tmp_path)
    assert result.returncode == 0 and result.stderr == "", result.stderr
    scan, box = (yaml.safe_load((tmp_path / "tuned.yaml").read_text())["objects"][k]["source"]["file"] for k in (0, 1))
    assert scan.startswith("tuned-part_a-0-") and box.startswith("tuned-part_a-1-")  # both decimated, apart
    for written, original in ((scan, "scan.ply"), (box, "box.ply")):  # each the object's own shape
        np.testing.assert_allclose(pv.read(tmp_path / written).bounds, pv.read(tmp_path / original).bounds, atol=0.05)
    assert sorted(p.name for p in (tmp_path / "plots").iterdir()) == ["trade_part_a-0.png", "trade_part_a-1.png"]


def test_a_pipeline_file_with_a_utf8_bom_is_tuned_and_swept(tmp_path):
    """A BOM (as Windows editors write) is no part of the first key: tune's edited file loads and
    keeps the user's text; sweep renders its grid."""
    (tmp_path / "s.yaml").write_bytes("\ufeff# mine\nrender: {size: [40, 30]}\nobjects:\n  - source: {primitive: sphere, resolution: 64}\n"
                                      .encode("utf-8"))
    tuned = run_cli("tune", "s.yaml", "--max-error", "3", "-o", "tuned.yaml", cwd=tmp_path)
    assert tuned.returncode == 0 and tuned.stderr == "", tuned.stderr
    text = (tmp_path / "tuned.yaml").read_text(encoding="utf-8")
    assert "\ufeff" not in text and "# mine\nrender: {size: [40, 30]}" in text
    assert pipeline.load(tmp_path / "tuned.yaml").config.objects[0].source.resolution < 64
    swept = run_cli("sweep", "s.yaml", "--set", "objects[0].source.radius=0.5,1", "-o", "out", "-q", cwd=tmp_path)
    assert swept.returncode == 0 and swept.stderr == "", swept.stderr


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT])
def test_a_signal_during_the_search_leaves_no_temporary_meshes_and_no_output(tmp_path, signum):
    """SIGTERM as SIGINT: exit 130, one line, no tuned file, and the temporary folder of
    decimated meshes gone (TMPDIR is the test's own, so any leftover is seen)."""
    pv.Sphere(theta_resolution=160, phi_resolution=160).save(tmp_path / "scan.vtp")
    (tmp_path / "m.yaml").write_text("render: {size: [80, 60]}\nobjects:\n  - name: scan\n    source: {file: scan.vtp}\n")
    temp = tmp_path / "tmp"
    temp.mkdir()
    env = cli_env() | {"TMPDIR": str(temp)}
    proc = subprocess.Popen([sys.executable, "-m", "pipeline.cli", "tune", "m.yaml", "--max-error", "0.2", "-o", "tuned.yaml"],
                            cwd=tmp_path, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while not any(p.name.startswith("shadepipe-tune-") for p in temp.iterdir()) and time.monotonic() < deadline:
        time.sleep(0.05)  # until the search has made its folder of meshes
    while proc.poll() is None and time.monotonic() < deadline:  # again, as a user would, should Python swallow
        proc.send_signal(signum)                                  # one arriving inside a finaliser
        try:
            proc.wait(timeout=0.5)
        except subprocess.TimeoutExpired:
            pass
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130 and err.endswith("interrupted; nothing written\n"), err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.yaml", "scan.vtp", "tmp"] and list(temp.iterdir()) == []


def test_an_interrupt_while_writing_removes_the_new_files_it_wrote(tmp_path, capsys, monkeypatch):
    """Interrupted between the decimated mesh and the tuned file: the mesh it had just written is
    removed again (an output set is whole or absent)."""
    bumpy_scan(tmp_path / "scan.ply")
    (tmp_path / "s.yaml").write_text(SCENE)
    from pipeline.verbs.planned import Plan

    write = Plan.write

    def interrupted_second_write(self, path, data):
        if self.created:
            raise KeyboardInterrupt
        return write(self, path, data)

    monkeypatch.setattr(Plan, "write", interrupted_second_write)
    assert main(["tune", str(tmp_path / "s.yaml"), "--max-error", "1", "-o", str(tmp_path / "tuned.yaml")]) == 130
    assert capsys.readouterr().err == "interrupted; the 1 new file(s) it had written removed\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.yaml", "scan.ply"]


def test_a_normal_mapped_object_is_tuned_among_the_settings_it_can_take(tmp_path):
    """A normal map needs per-pixel shading: flat and gouraud are skipped, not the user's error;
    the tuned file keeps phong and loads."""
    texels = np.full((32, 32, 3), (128, 128, 255), np.uint8)
    texels[::4] = (200, 128, 220)  # ridges: a normal map that changes the picture
    write_png(tmp_path / "ridges.png", texels)
    (tmp_path / "s.yaml").write_text(
        "render: {size: [80, 60]}\nobjects:\n  - source: {primitive: sphere, resolution: 32}\n"
        "    filters: [{texture_map: {sphere: {}}}]\n    material: {model: phong, normal_map: {file: ridges.png}}\n")
    result = run_cli("tune", "s.yaml", "--max-error", "3", "-o", "tuned.yaml", cwd=tmp_path)
    assert result.returncode == 0 and result.stderr == "", result.stderr
    rows = [line for line in result.stdout.splitlines() if line.startswith("objects[0] ")]
    assert rows and all(" phong" in row for row in rows)
    tuned = pipeline.load(tmp_path / "tuned.yaml").config.objects[0]
    assert tuned.interpolation == "phong" and tuned.source.resolution < 32
