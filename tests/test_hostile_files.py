"""Mesh and pipeline files that once crashed the process, exhausted memory or gave tracebacks:
each is now one located line and exit status 2."""
from __future__ import annotations

import os
import textwrap

import numpy as np
import pytest
import pyvista as pv

import pipeline
from tests.conftest import run_cli

HEADER = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
TRIANGLE = "0 0 0\n1 0 0\n0 1 0\n"
FACE_HEADER = "element face {n}\nproperty list uchar int vertex_indices\nend_header\n"


def binary_ply(faces: np.ndarray, n_faces: int | None = None) -> bytes:
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype="<f4")
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
              "property float z\n" + FACE_HEADER.format(n=len(faces) if n_faces is None else n_faces)).encode()
    body = b"".join(bytes([len(f)]) + np.asarray(f, dtype="<i4").tobytes() for f in faces)
    return header + points.tobytes() + body


def hostile_meshes(tmp_path) -> dict[str, str]:
    """Minimal reproducers, by file name, with the part of the message each must give."""
    pv.Icosphere(nsub=1).save(tmp_path / "whole.ply", binary=True)
    whole = (tmp_path / "whole.ply").read_bytes()
    (tmp_path / "truncated.ply").write_bytes(whole[: len(whole) // 2])
    (tmp_path / "far_index.ply").write_text(HEADER + FACE_HEADER.format(n=1) + TRIANGLE + "3 0 1 10000\n")
    (tmp_path / "one_past.ply").write_text(HEADER + FACE_HEADER.format(n=1) + TRIANGLE + "3 0 1 3\n")  # index = count
    (tmp_path / "one_past_binary.ply").write_bytes(binary_ply(np.array([[0, 1, 3]])))
    (tmp_path / "minus_one.ply").write_text(HEADER + FACE_HEADER.format(n=1) + TRIANGLE + "3 0 1 -1\n")
    (tmp_path / "vertex_index.ply").write_text(HEADER + FACE_HEADER.format(n=1).replace("vertex_indices", "vertex_index")
                                               + TRIANGLE + "3 0 1 10000\n")
    (tmp_path / "one_past.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")  # OBJ counts from 1
    (tmp_path / "zero.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")
    (tmp_path / "negative.off").write_text("OFF\n3 -1 0\n0 0 0\n1 0 0\n0 1 0\n")
    (tmp_path / "two_corners.ply").write_text(HEADER + FACE_HEADER.format(n=1) + TRIANGLE + "2 0 1\n")
    (tmp_path / "far_index_binary.ply").write_bytes(binary_ply(np.array([[0, 1, 1_000_000_000]])))
    (tmp_path / "billion_faces.ply").write_text(HEADER + FACE_HEADER.format(n=2_000_000_000) + TRIANGLE + "3 0 1 2\n")
    (tmp_path / "billion_faces_binary.ply").write_bytes(binary_ply(np.array([[0, 1, 2]]), n_faces=2_000_000_000))
    (tmp_path / "billion_points.vtk").write_text("# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 2000000000 float\n")
    pv.Icosphere(nsub=1).save(tmp_path / "whole.vtk", binary=False)
    legacy = (tmp_path / "whole.vtk").read_text()
    (tmp_path / "lying_field.vtk").write_text(legacy + "FIELD FieldData 1\nfoo 1 2000000000 float\n0\n")
    (tmp_path / "lying_table.vtk").write_text(legacy + "POINT_DATA 42\nSCALARS s float 1\nLOOKUP_TABLE t\n" + "0 " * 42
                                              + "\nLOOKUP_TABLE t 2000000000\n0 0 0 0\n")
    (tmp_path / "garbage.vtk").write_bytes(bytes(range(256)) * 2)
    (tmp_path / "empty.vtk").write_bytes(b"")
    pv.Icosphere(nsub=1).save(tmp_path / "whole.vtp")
    text = (tmp_path / "whole.vtp").read_text()
    (tmp_path / "lying.vtp").write_text(text.replace('NumberOfPoints="42"', 'NumberOfPoints="2000000000"'))
    (tmp_path / "lying.off").write_text("OFF\n2000000000 1 0\n0 0 0\n")
    (tmp_path / "not_off.off").write_text("OFX\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    os.symlink("loop.ply", tmp_path / "loop.ply")
    os.mkfifo(tmp_path / "fifo.ply")
    (tmp_path / "folder.ply").mkdir()
    return {
        "truncated.ply": "the header promises 42 vertex records",
        "far_index.ply": "1 face corner(s) refer to points that do not exist (the file has 3 points)",
        "one_past.ply": "1 face corner(s) refer to points that do not exist (the file has 3 points)",
        "one_past_binary.ply": "1 face corner(s) refer to points that do not exist (the file has 3 points)",
        "minus_one.ply": "1 face corner(s) refer to points that do not exist (the file has 3 points)",
        "vertex_index.ply": "1 face corner(s) refer to points that do not exist (the file has 3 points)",
        "one_past.obj": "name a vertex that does not exist, the first 4 (the file has 3 vertices: indices 1..3)",
        "zero.obj": "name a vertex that does not exist, the first 0 (the file has 3 vertices: indices 1..3)",
        "negative.off": "the OFF header has a negative count",
        "two_corners.ply": "the mesh has no face with three or more corners",
        "far_index_binary.ply": "1 face corner(s) refer to points that do not exist (the file has 3 points)",
        "billion_faces.ply": "the header promises 2000000000 face records",
        "billion_faces_binary.ply": "the header promises 2000000000 face records",
        "billion_points.vtk": "the header promises 6000000000 values in its POINTS section",
        "lying_field.vtk": "the header promises a field array of 1×2000000000 values",
        "lying_table.vtk": "the header promises a lookup table of 2000000000 colours",
        "garbage.vtk": "not a legacy VTK file",
        "empty.vtk": "the mesh file is empty",
        "lying.vtp": "the header promises 2000000000 points (Piece NumberOfPoints)",
        "lying.off": "the header promises 2000000000 vertices and 1 faces",
        "not_off.off": "not an OFF file",
        "loop.ply": "cannot open the mesh file: Too many levels of symbolic links",
        "fifo.ply": "is not a regular file",
        "folder.ply": "the mesh file is a directory",
    }


def test_hostile_mesh_files_are_located_errors_not_crashes(tmp_path):
    """All in one file, through the command a user runs: every object reported, in order."""
    expected = hostile_meshes(tmp_path)
    scene = tmp_path / "scene.yaml"
    scene.write_text("objects:\n" + "".join(f"  - source: {{file: {name}}}\n" for name in expected))
    result = run_cli("validate", scene)
    assert result.returncode == 2, result.stderr
    lines = result.stderr.splitlines()
    assert len(lines) == len(expected), result.stderr
    for i, (line, (name, message)) in enumerate(zip(lines, expected.items())):
        assert line.startswith(f"{scene}:{i + 2} objects[{i}].source: ") and message in line, line


def test_the_checks_pass_good_files(tmp_path):
    mesh = pv.Icosphere(nsub=2)
    mesh.point_data["height"] = mesh.points[:, 2]
    mesh.cell_data["id"] = np.arange(mesh.n_cells)
    mesh.field_data["note"] = np.arange(7.0)
    paths = []
    for name, binary in (("a.ply", True), ("b.ply", False), ("c.vtk", True), ("d.vtk", False), ("e.vtp", True)):
        mesh.save(tmp_path / name, binary=binary)
        paths.append(tmp_path / name)
    scene = pipeline.load({"objects": [{"source": {"file": str(p)}} for p in paths]})
    assert [o.mesh.n_cells for o in scene.objects] == [mesh.n_cells] * len(paths)


def test_a_ply_with_mixed_polygons_and_extra_properties_loads(tmp_path):
    """The header walk reads list records one by one when their lengths differ."""
    path = tmp_path / "mixed.ply"
    path.write_bytes(
        b"ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
        b"element face 2\nproperty list uchar uint vertex_indices\nproperty uchar flags\nend_header\n"
        + np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 1]], dtype=">f8").tobytes()
        + bytes([4]) + np.array([0, 1, 2, 3], dtype=">u4").tobytes() + b"\x07"
        + bytes([3]) + np.array([0, 2, 3], dtype=">u4").tobytes() + b"\x01"
    )
    assert pipeline.load({"objects": [{"source": {"file": str(path)}}]}).objects[0].mesh.n_cells == 3
    path.write_bytes(path.read_bytes()[:-3])
    with pytest.raises(pipeline.PipelineError, match="ends inside its face records"):
        pipeline.load({"objects": [{"source": {"file": str(path)}}]})


@pytest.mark.parametrize("target, message", [
    ("/dev/zero", "the pipeline file is not a regular file (a device, FIFO or socket)"),
    ("folder", "the pipeline file is a directory"),
    ("loop.yaml", "cannot open the pipeline file: Too many levels of symbolic links"),
    ("huge.yaml", "the pipeline file is 5000000 bytes; at most 4194304 are read"),
])
def test_pipeline_files_that_are_not_read(tmp_path, target, message):
    (tmp_path / "folder").mkdir()
    os.symlink("loop.yaml", tmp_path / "loop.yaml")
    (tmp_path / "huge.yaml").write_text("#" * 4_999_999 + "\n")
    path = target if target.startswith("/") else tmp_path / target
    with pytest.raises(pipeline.PipelineError) as info:
        pipeline.load(path)
    assert str(info.value) == f"{path}: {message}"


def test_render_of_dev_zero_exits_2_at_once():
    result = run_cli("render", "/dev/zero")
    assert result.returncode == 2 and result.stderr == "/dev/zero: the pipeline file is not a regular file (a device, FIFO or socket)\n"


def test_obj_with_lines_loads_quietly(tmp_path):
    (tmp_path / "lines.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nl 1 4\n")
    (tmp_path / "scene.yaml").write_text(textwrap.dedent("""\
        render: {size: [40, 30]}
        objects: [{source: {file: lines.obj}}]
        """))
    result = run_cli("render", tmp_path / "scene.yaml", "-o", tmp_path / "out.png")
    assert result.returncode == 0 and result.stderr == ""


OFF_TEXT = "OFF\n3 20 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
LEGACY_HEAD = "# vtk DataFile Version 3.0\nshort\nASCII\nDATASET POLYDATA\nPOINTS 40 float\n"


@pytest.mark.parametrize("name, data, promise", [
    # a face needs four numbers ("3 0 1 2 "): 20 faces cannot fit in 100 bytes (one byte a face would)
    ("short.off", (OFF_TEXT + "#" * (99 - len(OFF_TEXT)) + "\n").encode(), "3 vertices and 20 faces"),
    # an ASCII value needs a digit and a separator: 120 values cannot fit in 200 bytes (one byte a value would)
    ("short.vtk", (LEGACY_HEAD + "0 " * 100).encode()[:200], "120 values in its POINTS section"),
])
def test_a_header_promising_what_its_bytes_cannot_hold_is_refused_by_count(tmp_path, name, data, promise):
    """Refused by the count, before any reader runs, at the least bytes each value needs."""
    path = tmp_path / name
    path.write_bytes(data)
    assert len(data) in (100, 200)
    scene = tmp_path / "s.yaml"
    scene.write_text(f"objects:\n  - source: {{file: {name}}}\n")
    done = run_cli("validate", scene)
    assert done.returncode == 2
    assert done.stderr == (f"{scene}:2 objects[0].source: cannot read mesh file {path}: the header promises {promise}, more "
                           f"than the file's {len(data)} bytes can hold (truncated or corrupt)\n"), done.stderr


def nested_multiblock(folder, levels: int):
    """``v0.vtm`` naming ``v1.vtm`` ... naming ``v{levels-1}.vtm``, which names a sphere."""
    pv.Sphere(theta_resolution=8, phi_resolution=8).save(folder / "leaf.vtp")
    for k in reversed(range(levels)):
        child = "leaf.vtp" if k == levels - 1 else f"v{k + 1}.vtm"
        (folder / f"v{k}.vtm").write_text(
            '<?xml version="1.0"?>\n<VTKFile type="vtkMultiBlockDataSet" version="1.0">\n  <vtkMultiBlockDataSet>\n'
            f'    <DataSet index="0" file="{child}"/>\n  </vtkMultiBlockDataSet>\n</VTKFile>\n')
    return folder / "v0.vtm"


def test_multiblocks_nest_as_deep_as_the_limit_and_no_deeper(tmp_path):
    """The nesting check stops at exactly MAX_BLOCK_DEPTH levels, before any reader runs (at the
    limit it passes and VTK's reader has its say: it reads no .vtm named as a block file)."""
    from pipeline.files.mesh_checks import MAX_BLOCK_DEPTH

    for levels in (MAX_BLOCK_DEPTH, MAX_BLOCK_DEPTH + 1):
        folder = tmp_path / str(levels)
        folder.mkdir()
        nested_multiblock(folder, levels)
        (folder / "s.yaml").write_text("render: {size: [40, 30]}\nobjects:\n  - source: {file: v0.vtm}\n")
        done = run_cli("validate", folder / "s.yaml")
        assert done.returncode == 2 and len(done.stderr.splitlines()) == 1, done.stderr
        deep = f"multiblock files nest deeper than {MAX_BLOCK_DEPTH} levels (or name themselves)" in done.stderr
        assert deep == (levels > MAX_BLOCK_DEPTH), done.stderr
