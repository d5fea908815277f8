"""shadepipe sweep: the variants' files and bytes, the contact sheet, and located messages."""
import numpy as np

from pipeline.cli import main
from pipeline.files.png import read_png
from tests.conftest import run_cli
from tests.test_batch import cli

BASE = """\
version: 1
render: {size: [80, 60], background: "#204060"}
lights:
  - {name: key, type: directional, direction: [-1, -1, -1], intensity: 1.0}
objects:
  - source: {primitive: sphere, radius: 1, resolution: 24}
    material: {model: blinn_phong, color: tan, shininess: 32}
"""


def test_sweep_renders_the_grid_reports_invalid_variants_and_writes_a_sheet(tmp_path):
    base = tmp_path / "ball.yaml"
    base.write_text(BASE)
    out = tmp_path / "out"
    result = cli("sweep", base, "--set", "objects[0].material.shininess=8,-1", "--set", "lights[0].intensity=0.5,1.5,2",
                 "-o", out)
    assert result.returncode == 2, result.stderr
    # the invalid value is named by the base file's line, its field path and the value
    assert result.stderr.splitlines() == [f"{base}:7 objects[0].material.shininess: must be >= 0.0, got -1"] * 3
    assert sorted(p.name for p in out.iterdir()) == ["ball-0.png", "ball-1.png", "ball-2.png", "sheet.png"]
    lines = result.stdout.splitlines()
    assert any(line.startswith("ok") and "ball-1 shininess=8 intensity=1.5" in line for line in lines)
    assert any(line.startswith("failed") and "ball-5 shininess=-1 intensity=2" in line for line in lines)
    assert lines[-2].startswith("3 rendered, 3 failed in ") and lines[-1] == f"wrote {out / 'sheet.png'}"

    # a variant's bytes are those of the same file written out and rendered
    (tmp_path / "v.yaml").write_text(BASE.replace("intensity: 1.0", "intensity: 1.5").replace("shininess: 32", "shininess: 8"))
    assert run_cli("render", tmp_path / "v.yaml", "-o", tmp_path / "v.png").returncode == 0
    assert (out / "ball-1.png").read_bytes() == (tmp_path / "v.png").read_bytes()

    # the sheet: one row per shininess, one column per intensity, labels under the images
    sheet = read_png(out / "sheet.png")
    assert sheet.shape[1] > 3 * 80 and sheet.shape[0] > 2 * 60
    first = read_png(out / "ball-0.png")
    y, x = np.argwhere(np.all(sheet == first[0, 0], axis=2))[0]  # top-left corner of cell 0
    np.testing.assert_array_equal(sheet[y:y + 60, x:x + 80], first)
    label = sheet[y + 60:y + 100, x:x + 80]
    assert (label < 100).any(), "the label's text is drawn under the image"
    assert (sheet == 200).all(axis=2).sum() >= 3 * 80 * 60, "failed variants are grey cells"


def test_set_that_cannot_apply_is_one_line_and_writes_nothing(tmp_path, capsys):
    base = tmp_path / "ball.yaml"
    base.write_text(BASE)
    cases = {
        "objects[2].material.shininess=8": "--set objects[2].material.shininess=8: objects has 1 item(s), no [2]",
        "objects[0]..x=1": "--set objects[0]..x=1: 'objects[0]..x' is not a field path like objects[0].material.shininess",
        "render.size[0].w=1": "--set render.size[0].w=1: render.size[0] is not a mapping",
        "lights[0].intensity": "--set lights[0].intensity: expected PATH=V1,V2,..., e.g. objects[0].material.shininess=8,32,128",
        "lights[0].intensity=[1,": "--set lights[0].intensity=[1,: the values are not a YAML list: expected ',' or ']', but got '<stream end>'",
    }
    result = cli("sweep", base, "--set", "objects[2].material.shininess=8", "-o", tmp_path / "out")  # as users run it
    assert (result.returncode, result.stderr.strip()) == (2, cases["objects[2].material.shininess=8"])
    for option, message in cases.items():  # the same entry point, in this process
        assert main(["sweep", str(base), "--set", option, "-o", str(tmp_path / "out")]) == 2, option
        assert capsys.readouterr().err.strip() == message, option
        assert not (tmp_path / "out").exists()


def test_sweep_over_a_field_the_file_does_not_set(tmp_path):
    base = tmp_path / "ball.yaml"
    base.write_text("\n".join(line for line in BASE.splitlines() if not line.startswith("render:")))
    result = cli("sweep", base, "--set", "render.size=[40,30],[60,20]", "-o", tmp_path, "-q")
    assert result.returncode == 0, result.stderr
    assert read_png(tmp_path / "ball-0.png").shape == (30, 40, 3)
    assert read_png(tmp_path / "ball-1.png").shape == (20, 60, 3)
