"""The quick look: ``render DATA`` draws a data or mesh file with the defaults and ``init DATA``
writes the pipeline file of the same scene, its arrays listed, through the real command."""
from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest
import pyvista as pv
from PIL import Image
from pyvista import examples

from tests.conftest import run_cli

EXAMPLES = Path(examples.__file__).parent
HEXBEAM = EXAMPLES / "hexbeam.vtk"
SIZE = ["--size", "160x120"]
HEXBEAM_NOTES = """\
# UnstructuredGrid: 99 points, 40 cells
# bounds: x 0..1, y 0..1, z 0..5
# point arrays (name: components, range, type):
#   sample_point_scalars: 1 component, 1..302, int64
#   VTKorigID: 1 component, 0..98, int64
# cell arrays (name: components, range, type):
#   sample_cell_scalars: 1 component, 1..40, int32
"""


def pixels(path: Path) -> np.ndarray:
    return np.asarray(Image.open(path).convert("RGB"))


def rendered(*args, cwd: Path) -> np.ndarray:
    """The PNG of ``shadepipe render ARGS -o look.png`` in ``cwd``, which must succeed quietly."""
    result = run_cli("render", *args, "-o", "look.png", cwd=cwd)
    assert result.returncode == 0 and result.stderr == "", result.stderr
    assert result.stdout.startswith("wrote look.png (")
    return pixels(cwd / "look.png")


def covered(image: np.ndarray) -> float:
    """The share of the image that is not the white background."""
    return float((image != 255).any(axis=2).mean())


@pytest.fixture(scope="module")
def hexbeam_vtu(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("data") / "beam.vtu"
    examples.load_hexbeam().save(path)
    return path


@pytest.mark.parametrize("name", ["beam.vtu", "hexbeam.vtk", "rectilinear.vtk", "uniform.vtk"])
def test_a_data_file_renders_with_no_pipeline_file(name, hexbeam_vtu, tmp_path):
    data = hexbeam_vtu if name == "beam.vtu" else EXAMPLES / name
    assert 0.02 < covered(rendered(data, *SIZE, cwd=tmp_path)) < 0.9


def test_scalars_colour_by_the_array_as_the_same_scene_in_a_file(tmp_path):
    look = rendered(HEXBEAM, "--scalars", "sample_point_scalars", "--cmap", "plasma", "--model", "lambert", *SIZE, cwd=tmp_path)
    (tmp_path / "s.yaml").write_text(
        f"camera: {{view: iso}}\nobjects:\n  - source: {{file: {HEXBEAM}}}\n"
        "    material: {model: lambert, color: {array: sample_point_scalars, cmap: plasma}}\n")
    assert np.array_equal(look, rendered("s.yaml", *SIZE, cwd=tmp_path))
    plain = rendered(HEXBEAM, "--model", "lambert", *SIZE, cwd=tmp_path)
    assert (look != plain).any(axis=2).mean() > 0.02  # coloured, not the one default colour


def test_view_xy_looks_down_minus_z_with_y_up_fitted_to_the_bounds(tmp_path):
    look = rendered(HEXBEAM, "--view", "xy", *SIZE, cwd=tmp_path)
    # PyVista's camera_position "xy": on +z of the bounds' centre, y up, the bounding sphere
    # filling the 30° view angle (vtkRenderer.ResetCamera).
    b = np.array(pv.read(HEXBEAM).bounds).reshape(3, 2)
    centre, radius = b.mean(axis=1), 0.5 * float(np.linalg.norm(b[:, 1] - b[:, 0]))
    position = centre + [0, 0, radius / math.sin(math.radians(15))]
    (tmp_path / "s.yaml").write_text(
        f"camera: {{position: {position.tolist()}, focal_point: {centre.tolist()}, view_up: [0, 1, 0]}}\n"
        f"objects:\n  - source: {{file: {HEXBEAM}}}\n    material: {{model: blinn_phong}}\n")
    assert np.array_equal(look, rendered("s.yaml", *SIZE, cwd=tmp_path))
    assert not np.array_equal(look, rendered(HEXBEAM, "--view", "xz", *SIZE, cwd=tmp_path))


def test_init_lists_the_arrays_and_its_file_renders_as_the_quick_look(tmp_path):
    (tmp_path / "scenes").mkdir()
    result = run_cli("init", HEXBEAM, "-o", "scenes/beam.yaml", "--scalars", "sample_cell_scalars", "--view", "xy", cwd=tmp_path)
    assert result.returncode == 0 and result.stderr == "" and result.stdout == "wrote scenes/beam.yaml\n", result.stderr
    text = (tmp_path / "scenes" / "beam.yaml").read_text()
    assert HEXBEAM_NOTES in text
    relative = os.path.relpath(os.path.realpath(HEXBEAM), tmp_path / "scenes")
    assert text.endswith(f"version: 1\ncamera: {{view: xy}}\nobjects:\n- source: {{file: {relative}}}\n  material:\n"
                         "    model: blinn_phong\n    color: {array: sample_cell_scalars, cmap: viridis}\n")
    # 12.5382 = z of the centre 2.5 + the radius √27/2 over sin 15°
    fitted = "# camera: {position: [0.5, 0.5, 12.5382], focal_point: [0.5, 0.5, 2.5], view_up: [0, 1, 0]}\n"
    assert fitted in text
    look = rendered(HEXBEAM, "--scalars", "sample_cell_scalars", "--view", "xy", *SIZE, cwd=tmp_path)
    assert np.array_equal(look, rendered("scenes/beam.yaml", *SIZE, cwd=tmp_path))


def test_init_never_replaces_an_existing_file_without_force(tmp_path):
    out = tmp_path / "scene.yaml"
    for before in (b"objects: []  # my own notes\n", None):
        if before is None:  # a file init wrote itself may have been edited since: refused too
            assert run_cli("init", HEXBEAM, "-o", out, "--force").returncode == 0
            before = out.read_bytes()
        else:
            out.write_bytes(before)
        result = run_cli("init", HEXBEAM, "-o", out, "--view", "xy")
        assert (result.returncode, result.stdout) == (2, "")
        assert result.stderr == f"-o {out}: the output exists; not replaced (use --force to replace it)\n"
        assert out.read_bytes() == before
    assert run_cli("init", HEXBEAM, "-o", out, "--view", "xy", "--force").returncode == 0
    assert "camera: {view: xy}" in out.read_text()


def test_the_quick_look_keeps_the_output_policy(tmp_path):
    notes = tmp_path / "notes.png"
    notes.write_bytes(b"my notes")
    result = run_cli("render", HEXBEAM, "-o", notes, *SIZE)
    assert (result.returncode, result.stdout) == (2, "")
    assert result.stderr == f"-o {notes}: the output exists and is not a PNG shadepipe wrote; not replaced (use --force to replace it)\n"
    assert notes.read_bytes() == b"my notes"
    assert run_cli("render", HEXBEAM, "-o", notes, *SIZE, "--force").returncode == 0
    assert notes.read_bytes().startswith(b"\x89PNG")
    vtu = tmp_path / "beam.vtu"
    examples.load_hexbeam().save(vtu)
    before = vtu.read_bytes()
    result = run_cli("init", vtu, "-o", vtu, "--force")
    assert result.returncode == 2 and result.stderr == f"-o {vtu}: the output must be a .yaml file, got 'beam.vtu'\n"
    assert vtu.read_bytes() == before


@pytest.mark.parametrize("verb", ["render", "init"])
def test_a_missing_array_names_the_file_and_lists_the_arrays(verb, tmp_path):
    result = run_cli(verb, HEXBEAM, "--scalars", "stress", "-o", tmp_path / "out.yaml" if verb == "init" else tmp_path / "out.png")
    assert result.returncode == 2 and result.stdout == ""
    assert result.stderr == (f"{HEXBEAM} --scalars: the mesh has no point or cell array 'stress'; it has point arrays: "
                             "sample_point_scalars, VTKorigID; cell arrays: sample_cell_scalars\n")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("args, line", [
    (["--model", "glossy"], "{data} --model: unknown model 'glossy'; choose from lambert, phong, blinn_phong, gooch, "
                            "gooch_metal, anisotropic, measured, unlit"),
    (["--cmap", "plasma"], "{data}: --cmap colours by an array: give --scalars NAME too"),
])
def test_a_bad_flag_is_one_line_at_the_flag(args, line, tmp_path):
    result = run_cli("render", HEXBEAM, *args, "-o", tmp_path / "out.png")
    assert (result.returncode, result.stderr) == (2, line.format(data=HEXBEAM) + "\n")


def test_data_flags_with_a_pipeline_file_are_refused(scene, tmp_path):
    result = run_cli("render", scene, "--scalars", "elevation", "--view", "xy", "-o", tmp_path / "out.png")
    assert (result.returncode, result.stdout) == (2, "")
    assert result.stderr == (f"{scene}: --scalars, --view only with a data or mesh file (.ply .obj .stl .vtk .vtp .vtu .vts "
                             ".vtr .vti .vtm .off); a pipeline file sets its material and camera itself\n")
    result = run_cli("init", scene, "-o", tmp_path / "out.yaml")
    assert result.returncode == 2 and result.stderr == (
        f"{scene}: init starts from a data or mesh file (.ply .obj .stl .vtk .vtp .vtu .vts .vtr .vti .vtm .off)\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.yaml"]


def test_init_lists_vector_text_and_unprintable_arrays():
    from pipeline.verbs.init import summary

    mesh = pv.Plane(i_resolution=1, j_resolution=1)
    mesh.point_data.clear()
    mesh.point_data["u"] = np.array([[3, 4, 0], [0, 0, 0], [1, 0, 0], [0, -2, 0]], dtype=np.float32)
    mesh.point_data["t"] = np.array([np.nan, -1.5, 2e-7, np.inf])
    mesh.cell_data["label"] = np.array(["a"])
    mesh.cell_data["bad\nname"] = np.array([np.nan])
    assert summary(mesh, "p.vtp")[2:] == [
        "PolyData: 4 points, 1 cell", "bounds: x -0.5..0.5, y -0.5..0.5, z 0..0",
        "point arrays (name: components, range, type):",
        "  u: 3 components, magnitude 0..5, float32",  # |(3, 4, 0)| = 5: what colouring by it maps
        "  t: 1 component, -1.5..2e-07, float64",  # NaN and inf left out
        "cell arrays (name: components, range, type):",
        "  label: 1 component, no range, text",
        "  'bad\\nname': 1 component, no finite values, float64",  # a newline would end the comment
        "colour by one: material.color: {array: NAME, cmap: viridis} (or init --scalars NAME)"]
