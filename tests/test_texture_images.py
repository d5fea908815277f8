"""Texture images that once exhausted memory, kept the decoder busy, gave a silently wrong
picture or a traceback: each is now a right picture, or exit 2 with one located line."""
from __future__ import annotations

import os
import resource
import subprocess
import sys
import time

import numpy as np
import pytest
from PIL import Image

import pipeline
from pipeline.files.png import read_png
from tests._hostile_images import PIXELS, cases, interlaced_png
from tests.conftest import cli_env, run_cli

GIB = 2**30
SIDE = 4096
#: The four quadrants' colours of the big texture, and the plane that shows it filling the frame.
QUADRANTS = np.array([[[200, 30, 30], [30, 200, 30]], [[30, 30, 200], [220, 220, 40]]], dtype=np.uint8)
PLANE = ("render: {{size: [32, 32], background: black}}\n"
         "camera: {{position: [0, 0, 5], focal_point: [0, 0, 0], view_up: [0, 1, 0], projection: parallel, parallel_scale: 0.5}}\n"
         "objects:\n  - source: {{primitive: plane, size: 1, resolution: 1}}\n"
         "    material: {{model: unlit, texture: {texture}}}\n")


def run_capped(*args, cap: int, cwd=None) -> subprocess.CompletedProcess:
    """The command under an address-space cap of ``cap`` bytes."""
    def limit():
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, timeout=300,
                          preexec_fn=limit, env=cli_env(), cwd=cwd)


def big_texture() -> np.ndarray:
    return np.repeat(np.repeat(QUADRANTS, SIDE // 2, axis=0), SIDE // 2, axis=1)


def test_a_pyvista_texture_wider_than_the_gl_table_is_an_error():
    import pyvista as pv

    pl = pv.Plotter(off_screen=True, window_size=(16, 16))
    actor = pl.add_mesh(pv.Plane(), texture=pv.Texture(np.zeros((2, 16385, 3), np.uint8)))
    with pytest.raises(pipeline.PipelineError, match=r"the actor's texture is 16385 x 2 texels; each side must be 1 to 4096"):
        pipeline.apply_material(actor, {"model": "unlit"}, renderer=pl)
    pl.close()


def test_hostile_texture_images_are_located_errors(tmp_path):
    """All in one file, through the command a user runs, and quickly (thousands of scans were
    80 s of decoding); no file there is changed."""
    expected = cases()
    for file, data, _ in expected.values():
        (tmp_path / file).write_bytes(data)
    scene = tmp_path / "scene.yaml"
    scene.write_text("objects:\n" + "".join(
        f"  - {{source: {{primitive: plane}}, material: {{model: unlit, texture: {{file: {file}}}}}}}\n"
        for file, _, _ in expected.values()))
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    start = time.monotonic()
    result = run_cli("validate", scene)
    assert time.monotonic() - start < 30
    assert result.returncode == 2, result.stderr
    lines = result.stderr.splitlines()
    assert len(lines) == len(expected), result.stderr
    for i, (line, (file, _, message)) in enumerate(zip(lines, expected.values())):
        assert line.startswith(f"{scene}:{i + 2} objects[{i}].material.texture.file: {file}: ") and message in line, line
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before


def test_a_name_with_a_lone_surrogate_is_a_located_error(tmp_path):
    """Through the command, with the pipeline file's path given as bytes the file system cannot
    decode, and through pipeline.load with a str holding one."""
    folder = tmp_path / os.fsdecode(b"d\xff")
    folder.mkdir()
    Image.fromarray(np.full((4, 4, 3), 90, np.uint8)).save(folder / os.fsdecode(b"t\xff.png"))
    (folder / "s.yaml").write_text('objects:\n  - {source: {primitive: plane}, material: {model: unlit, texture: {file: "t\\udcff.png"}}}\n'
                                   '  - {source: {primitive: plane}, material: {model: unlit, texture: {file: "gone\\udcff.png"}}}\n'
                                   '  - {source: {primitive: plane}, material: {model: unlit, texture: {file: "odd\\ud800.png"}}}\n')
    path = os.fsencode(folder / "s.yaml")
    result = subprocess.run([sys.executable, "-m", "pipeline.cli", "validate", path], capture_output=True, env=cli_env(), timeout=300)
    shown = str(folder / "s.yaml").encode("utf-8", "backslashreplace").decode()  # as stderr writes it
    assert result.returncode == 2 and b"Traceback" not in result.stderr, result.stderr
    assert result.stderr.decode().splitlines() == [
        f"{shown}:3 objects[1].material.texture.file: gone\\xff.png: texture image not found",
        f"{shown}:4 objects[2].material.texture.file: odd\\ud800.png: the texture image's name holds a character this "
        "file system cannot encode",
    ]
    for name in ("gone\udcff.png", "odd\ud800.png"):
        with pytest.raises(pipeline.PipelineError, match=r"objects\[0\]\.material\.texture\.file: (gone\\xff|odd\\ud800)\.png: "):
            pipeline.load({"objects": [{"source": {"primitive": "plane"}, "material": {"model": "unlit", "texture": {"file": name}}}]})


@pytest.mark.parametrize("shape", [(64, 64), (5, 3), (1, 9)])
def test_an_interlaced_png_reads_as_it_was_written(tmp_path, shape):
    """Adam7 passes hold fewer rows than the image; the row check counts each pass's."""
    from pipeline.files.image import read_image

    pixels = PIXELS[:shape[0], :shape[1]]
    (tmp_path / "i.png").write_bytes(interlaced_png(pixels))
    np.testing.assert_array_equal(read_image(tmp_path / "i.png"), pixels)


# -- the big ones (a 4096² texture each: about 8 s a render on 2 cores) --------------------------

def test_a_4096_texture_renders_under_3_gib(tmp_path):
    """PNG (mipmapped) and JPEG, through the command a user runs: the picture is the texture's four
    quadrants (row 0 of the file at the top)."""
    Image.fromarray(big_texture()).save(tmp_path / "big.png", compress_level=1)
    Image.fromarray(big_texture()).save(tmp_path / "big.jpg", quality=95)
    for name, extra in (("big.png", ""), ("big.jpg", ", filter: nearest")):
        (tmp_path / "s.yaml").write_text(PLANE.format(texture=f"{{file: {name}{extra}}}"))
        result = run_capped("-m", "pipeline.cli", "render", "s.yaml", "-o", "out.png", cap=3 * GIB, cwd=tmp_path)
        assert result.returncode == 0 and result.stderr == "", result.stderr[-2000:]
        image = read_png(tmp_path / "out.png").astype(int)
        for r, c in np.ndindex(2, 2):
            quadrant = image[16 * r + 4:16 * r + 12, 16 * c + 4:16 * c + 12]
            assert np.abs(quadrant - QUADRANTS[r, c]).max() <= 3, (name, r, c)  # JPEG: a few levels


CHECKER_AND_PYVISTA = """
import numpy as np, pyvista as pv, pipeline
scene = pipeline.load({"render": {"size": [32, 32]}, "objects": [{"source": {"primitive": "plane"},
    "material": {"model": "unlit", "texture": {"checker": {"squares": [64, 64]}, "filter": "nearest"}}}]})
assert scene.render().std() > 0
pl = pv.Plotter(off_screen=True, window_size=(32, 32))
texels = np.array([[[255, 0, 0], [0, 0, 255]]], np.uint8).repeat(2048, axis=1).repeat(4096, axis=0)
actor = pl.add_mesh(pv.Plane(i_resolution=1, j_resolution=1), texture=pv.Texture(texels))
pl.camera_position = "xy"
pipeline.apply_material(actor, {"model": "unlit"}, renderer=pl)
pl.render()
image = pl.screenshot(return_img=True)
print(image[16, 9].tolist(), image[16, 23].tolist())
"""


def test_a_4096_checker_and_pyvista_texture_render_under_3_gib():
    result = run_capped("-c", CHECKER_AND_PYVISTA, cap=3 * GIB)
    assert result.returncode == 0, result.stderr[-2000:]
    assert result.stdout.split("\n")[-2] == "[255, 0, 0] [0, 0, 255]", result.stdout


def test_a_texture_larger_than_the_memory_left_is_a_located_error(tmp_path):
    Image.fromarray(big_texture()).save(tmp_path / "big.png", compress_level=1)
    (tmp_path / "s.yaml").write_text(PLANE.format(texture="{file: big.png}"))
    result = run_capped("-m", "pipeline.cli", "render", "s.yaml", "-o", "out.png", cap=3 * GIB // 2, cwd=tmp_path)
    assert result.returncode == 2 and not (tmp_path / "out.png").exists(), result.stderr[-2000:]
    assert result.stderr.startswith("s.yaml:5 objects[0].material.texture.file: big.png: the texture image (4096 x 4096 "
                                    "texels) needs 1024 MiB to shade, more than the ") and result.stderr.count("\n") == 1
