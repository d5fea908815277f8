"""What ``shadepipe render`` may write: only PNGs, never over an input or a file
that is not a PNG (unless --force), with ordinary permissions, nothing half-written."""
from __future__ import annotations

import os
import stat
import sys

import numpy as np
import pytest

import pipeline
from pipeline.cli import main
from pipeline.files.marks import PNG_SIGNATURE
from pipeline.files.png import read_png, write_png
from tests.conftest import run_cli

SCENE = "render: {size: [40, 30]}\nobjects:\n  - source: {primitive: sphere}\n"


@pytest.fixture
def scene(tmp_path):
    path = tmp_path / "scene.yaml"
    path.write_text(SCENE)
    return path


def test_a_good_render_prints_only_its_result(scene, tmp_path):
    result = run_cli("render", scene, "-o", tmp_path / "out.png")
    assert result.returncode == 0 and result.stderr == ""
    assert result.stdout.startswith(f"wrote {tmp_path / 'out.png'} (40x30) in ")


@pytest.mark.parametrize("name, message", [
    ("scene.yaml", "the output must be a .png file, got 'scene.yaml'"),
    ("out.jpg", "the output must be a .png file, got 'out.jpg'"),
    ("notes.png", "the output exists and is not a PNG shadepipe wrote; not replaced (use --force to replace it)"),
    ("missing/out.png", "the output folder {tmp}/missing does not exist"),
    ("folder.png", "the output is a folder"),
])
def test_outputs_refused_before_rendering(scene, tmp_path, capsys, name, message):
    (tmp_path / "notes.png").write_text("my notes")
    (tmp_path / "folder.png").mkdir()
    assert main(["render", str(scene), "-o", str(tmp_path / name)]) == 2
    assert capsys.readouterr().err == f"-o {tmp_path / name}: {message.format(tmp=tmp_path)}\n"
    assert (tmp_path / "notes.png").read_text() == "my notes" and scene.read_text() == SCENE


def test_the_input_is_never_the_output_even_with_force(tmp_path, capsys):
    path = tmp_path / "scene.png"  # a pipeline file with a PNG's name
    path.write_text(SCENE)
    assert main(["render", str(path), "-o", str(path), "--force"]) == 2
    assert capsys.readouterr().err == f"-o {path}: the output is an input file; choose another name\n"
    assert path.read_text() == SCENE


def test_force_replaces_a_file_that_is_not_a_png(scene, tmp_path):
    (tmp_path / "notes.png").write_text("my notes")
    assert main(["render", str(scene), "-o", str(tmp_path / "notes.png"), "--force"]) == 0
    assert (tmp_path / "notes.png").read_bytes().startswith(PNG_SIGNATURE)


def test_render_output_in_the_file_is_checked_with_its_line(tmp_path, capsys):
    (tmp_path / "notes.png").write_text("my notes")
    path = tmp_path / "scene.yaml"
    path.write_text("render:\n  size: [40, 30]\n  output: notes.png\nobjects:\n  - source: {primitive: sphere}\n")
    assert main(["render", str(path)]) == 2
    assert capsys.readouterr().err == f"{path}:3 render.output: the output exists and is not a PNG shadepipe wrote; not replaced (use --force to replace it)\n"


def test_png_to_stdout(scene):
    result = run_cli("render", scene, "-o", "-", text=False)
    assert result.returncode == 0 and result.stderr == b""
    assert result.stdout.startswith(PNG_SIGNATURE)
    with_file = scene.with_suffix(".png")
    assert main(["render", str(scene), "-o", str(with_file)]) == 0
    assert result.stdout == with_file.read_bytes()


def test_modes_follow_the_umask_and_an_existing_file(tmp_path):
    image = np.zeros((4, 5, 3), dtype=np.uint8)
    old = os.umask(0o027)
    try:
        write_png(tmp_path / "new.png", image)
    finally:
        os.umask(old)
    assert stat.S_IMODE(os.stat(tmp_path / "new.png").st_mode) == 0o640
    (tmp_path / "kept.png").write_bytes(b"")
    os.chmod(tmp_path / "kept.png", 0o604)
    write_png(tmp_path / "kept.png", image)
    assert stat.S_IMODE(os.stat(tmp_path / "kept.png").st_mode) == 0o604


def test_a_symlink_is_written_through(scene, tmp_path):
    (tmp_path / "renders").mkdir()
    os.symlink(tmp_path / "renders" / "target.png", tmp_path / "link.png")
    assert main(["render", str(scene), "-o", str(tmp_path / "link.png")]) == 0
    assert (tmp_path / "link.png").is_symlink()
    assert read_png(tmp_path / "renders" / "target.png").shape == (30, 40, 3)


def test_a_failed_write_leaves_no_file(tmp_path):
    (tmp_path / "taken.png").mkdir()
    (tmp_path / "taken.png" / "inside").write_text("")  # a non-empty folder cannot be replaced
    with pytest.raises(OSError):
        write_png(tmp_path / "taken.png", np.zeros((4, 5, 3), dtype=np.uint8))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["taken.png"]


def test_an_interrupted_write_leaves_no_file(tmp_path):
    """Ctrl-C arriving as the finished file is renamed into place (the last step)."""

    def interrupt_at_rename(frame, event, arg):
        if event == "c_call" and arg is os.replace:
            raise KeyboardInterrupt

    sys.setprofile(interrupt_at_rename)
    try:
        with pytest.raises(KeyboardInterrupt):
            write_png(tmp_path / "out.png", np.zeros((4, 5, 3), dtype=np.uint8))
    finally:
        sys.setprofile(None)
    assert list(tmp_path.iterdir()) == []


def _physical_memory() -> int:
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


@pytest.mark.skipif(_physical_memory() < 12 * 2**30, reason="draws a 12000² multisampled frame (about 5 GB)")
def test_a_frame_too_large_to_multisample_is_refused_not_black(tmp_path):
    """12000² pixels with 2 samples: beyond llvmpipe's 1 GiB per buffer it read back all black.
    Wherever the driver can draw it, the sphere must be there."""
    scene = pipeline.load({"render": {"size": [12000, 12000], "samples": 2, "background": "black"},
                           "objects": [{"source": {"primitive": "sphere"}, "material": {"model": "unlit", "color": "white"}}]})
    try:
        image = scene.render()
    except pipeline.PipelineError as exc:
        (problem,) = exc.problems
        assert str(problem).startswith("<dict> render.samples: the GL cannot draw a frame of 12000x12000 pixels with 2 samples")
        return
    assert image[6000, 6000].tolist() == [255, 255, 255]
