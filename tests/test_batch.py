"""shadepipe batch and render_many: the files, bytes, messages and exit codes users get."""
import fcntl
import os
import re
import signal
import struct
import subprocess
import sys
import termios
import time

import numpy as np
import pytest
import pyvista as pv

import pipeline
from pipeline.cli import main
from pipeline.files.png import read_png
from tests.conftest import ROOT, run_cli

SMALL = """\
version: 1
render: {{size: [96, 72], background: white}}
lights: [{{name: key, type: directional, direction: [-1, -1, -1]}}]
objects:
  - source: {{primitive: {primitive}, resolution: 24}}
    material: {{model: {model}, color: tan}}
"""


def small(folder, name, primitive="sphere", model="blinn_phong"):
    path = folder / f"{name}.yaml"
    path.write_text(SMALL.format(primitive=primitive, model=model))
    return path


def cli(*args, cwd=None, stderr=subprocess.PIPE):
    """The CLI as a user runs it; PYTHONPATH so worker processes import this checkout too."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, "-m", "pipeline.cli", *map(str, args)], stdout=subprocess.PIPE,
                          stderr=stderr, text=True, cwd=cwd, env=env, timeout=300)


@pytest.fixture(scope="module")
def scenes(tmp_path_factory):
    """Two small scenes, an example with edges, and what `shadepipe render` writes for each."""
    folder = tmp_path_factory.mktemp("scenes")
    files = [small(folder, "ball"), small(folder, "nut_like", "cylinder", "gooch"), ROOT / "configs" / "gooch_nut.yaml"]
    rendered = {}
    for file in files:
        out = folder / f"render-{file.stem}.png"
        result = run_cli("render", file, "-o", out, "--size", "96x72")
        assert result.returncode == 0, result.stderr
        rendered[file.stem] = out.read_bytes()
    return folder, files, rendered


def test_batch_writes_the_bytes_of_render_and_reports_every_bad_file(scenes, tmp_path):
    folder, files, rendered = scenes
    bad = folder / "bad.yaml"
    bad.write_text(SMALL.format(primitive="sphere", model="phong").replace("color: tan", "color: tan, shininess: -4"))
    out = tmp_path / "out"  # created by the batch
    result = cli("batch", files[0], bad, files[1], folder / "missing.yaml", files[2], "-o", out, "--size", "96x72", "--jobs", "2")
    assert result.returncode == 2, result.stderr
    assert result.stderr.splitlines() == [
        f"{bad}:6 objects[0].material.shininess: must be >= 0.0, got -4",
        f"{folder / 'missing.yaml'}: pipeline file not found",
    ]
    assert sorted(p.name for p in out.iterdir()) == ["ball.png", "gooch_nut.png", "nut_like.png"]  # no temporaries
    for file in files:
        assert (out / f"{file.stem}.png").read_bytes() == rendered[file.stem], file.stem
    lines = result.stdout.splitlines()
    assert lines[0].split() == ["status", "seconds", "scene", "output", "or", "reason"]
    assert any(line.startswith("failed") and str(bad) in line and "shininess: must be >= 0.0" in line for line in lines)
    assert lines[-1].startswith("3 rendered, 2 failed in ")


def test_batch_exit_0_when_all_render_and_no_progress_bar_off_a_terminal(scenes, tmp_path):
    folder, files, rendered = scenes
    result = cli("batch", files[0], files[1], "-o", tmp_path, "--size", "96x72")
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    assert (tmp_path / "ball.png").read_bytes() == rendered["ball"]


def test_progress_bar_on_a_terminal_unless_quiet(scenes, tmp_path):
    folder, files, _ = scenes
    seen = {}
    for quiet in (False, True):
        master, slave = os.openpty()
        fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))  # a terminal 100 wide
        result = cli("batch", files[0], "-o", tmp_path, *(["-q"] if quiet else []), stderr=slave)
        os.close(slave)
        text = b""
        while True:
            try:
                chunk = os.read(master, 65536)
            except OSError:
                break
            if not chunk:
                break
            text += chunk
        os.close(master)
        assert result.returncode == 0
        seen[quiet] = text.decode()
    assert "1/1" in seen[False] and "scene" in seen[False]
    assert seen[True] == ""


def test_two_inputs_with_one_stem_are_refused_before_rendering(tmp_path, capsys):
    a, b = tmp_path / "a", tmp_path / "b"
    a.mkdir(), b.mkdir()
    first, second = small(a, "part"), small(b, "part")
    assert main(["batch", str(first), str(second), "-o", str(tmp_path / "out")]) == 2
    assert capsys.readouterr().err.strip() == f"{first} and {second} would both write {tmp_path / 'out' / 'part.png'}; " \
                                              "rename one or render them in separate batches"
    assert not (tmp_path / "out").exists()


def test_bad_options_are_one_line(tmp_path, capsys):
    target = tmp_path / "taken"
    target.write_text("")
    ball = str(small(tmp_path, "ball"))
    for args, message in (
        (["-o", str(target)], f"-o {target}: exists and is not a folder"),
        (["-o", str(tmp_path), "--jobs", "0"], "--jobs 0: expected at least 1 worker"),
        (["-o", str(tmp_path), "--shared-output"], "--shared-output: only with --dask (workers then write into -o DIR themselves)"),
    ):
        assert main(["batch", ball, *args]) == 2
        assert capsys.readouterr().err.strip() == message


def test_a_crashing_scene_fails_alone(tmp_path):
    """A truncated binary PLY crashes VTK 9.7's reader or is refused: either way only that scene fails."""
    pv.Sphere().save(tmp_path / "whole.ply", binary=True)
    data = (tmp_path / "whole.ply").read_bytes()
    (tmp_path / "cut.ply").write_bytes(data[: len(data) // 3])
    crash = tmp_path / "crash.yaml"
    crash.write_text("version: 1\nobjects:\n  - source: {file: cut.ply}\n    material: {model: lambert}\n")
    result = cli("batch", small(tmp_path, "one"), crash, small(tmp_path, "two"), "-o", tmp_path / "out", "-q")
    assert result.returncode in (1, 2), result.stderr
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["one.png", "two.png"]
    assert result.stderr.startswith(str(crash)) and len(result.stderr.splitlines()) == 1
    assert "2 rendered, 1 failed" in result.stdout


def test_render_many_yields_images_and_errors(tmp_path):
    good = {"render": {"size": [64, 48]}, "objects": [{"source": {"primitive": "cube"}, "material": {"model": "lambert"}}]}
    bad = {"objects": [{"source": {"primitive": "cube"}, "material": {"model": "lambert", "diffuse": -1}}]}
    path = small(tmp_path, "ball")
    got = list(pipeline.render_many([good, bad, path]))
    assert [spec for spec, _ in got] == [good, bad, path]
    np.testing.assert_array_equal(got[0][1], pipeline.load(good).render())
    np.testing.assert_array_equal(got[2][1], pipeline.load(path).render())
    assert isinstance(got[1][1], pipeline.PipelineError)
    assert [str(p) for p in got[1][1].problems] == ["<dict> objects[0].material.diffuse: must be >= 0.0, got -1"]


def test_ctrl_c_stops_the_batch_with_one_line_and_whole_files(tmp_path):
    files = [small(tmp_path, f"s{k:03d}") for k in range(200)]
    out = tmp_path / "out"
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    proc = subprocess.Popen([sys.executable, "-m", "pipeline.cli", "batch", *map(str, files), "-o", str(out)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, start_new_session=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))  # as a terminal's Ctrl-C
    while not (out.is_dir() and any(p.suffix == ".png" for p in out.iterdir())) and proc.poll() is None:
        time.sleep(0.005)
    os.killpg(proc.pid, signal.SIGINT)  # to the whole process group, workers included
    stdout, stderr = proc.communicate(timeout=120)
    if proc.returncode == 0:
        pytest.skip("the batch finished before the interrupt arrived")
    assert proc.returncode == 130, stderr
    assert re.fullmatch(r"interrupted after writing \d+ of 200 scene\(s\); no file is half-written\n", stderr), stderr
    written = [p for p in out.iterdir()]
    assert written and all(p.suffix == ".png" and not p.name.startswith(".") for p in written)
    for p in written:
        assert read_png(p).shape == (72, 96, 3)


def test_render_many_in_worker_processes_from_an_unguarded_script(tmp_path):
    """Workers never re-import the caller's script (no ``if __name__ == "__main__"`` needed)."""
    script = tmp_path / "many.py"
    script.write_text(
        "import pipeline\n"
        "specs = [{'render': {'size': [40, 30]}, 'objects': [{'source': {'primitive': p}}]} for p in ('cube', 'cone', 'cube')]\n"
        "for spec, image in pipeline.render_many(specs, jobs=2):\n"
        "    print(spec['objects'][0]['source']['primitive'], image.shape, (image == pipeline.load(spec).render()).all())\n"
    )
    result = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=300,
                            env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert result.returncode == 0, result.stderr
    assert sorted(result.stdout.splitlines()) == ["cone (30, 40, 3) True", "cube (30, 40, 3) True", "cube (30, 40, 3) True"]
