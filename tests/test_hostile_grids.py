"""The hostile mesh-file reproducers: connectivity the readers trust, sizes that lie, files that
hang a reader. Each must end in exit 2 with a line naming the scene, the object, the mesh file
and what in it is wrong; never a signal, a traceback, a hang or an image.

The cases (``tests/_hostile_cases.py``) are small files made by VTK's own writers, then changed.
They run through the real command in a subprocess under a 3 GiB address-space cap (the cap
the hostile files were measured under), one subprocess per format family (XML; the others).
"""
from __future__ import annotations

import ctypes
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import pyvista as pv

from pipeline.scene import trial_read as trial
from tests._hostile_cases import cases, companions
from tests.conftest import cli_env

#: The hostile runs' cap; a render of a small scene needs about 1 GiB of address space.
MEMORY_CAP = 3 * 2**30
#: The hang bound; each family takes 2-4 s here (2026-12-17, 2 cores).
TIMEOUT_S = 60
FAMILIES = {
    "xml": [n for n, (f, _, _) in cases().items() if f.endswith((".vtu", ".vti", ".vtm"))],
    "legacy-off-obj-ply": [n for n, (f, _, _) in cases().items() if f.endswith((".vtk", ".off", ".obj", ".ply"))],
}


def _cap() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP, MEMORY_CAP))


def write_cases(folder: Path, names: list[str]) -> dict[str, tuple[Path, str]]:
    """Each case in its own subfolder (with the files a multiblock names); name -> (mesh, message)."""
    written = {}
    for name in names:
        file, data, message = cases()[name]
        sub = folder / name.replace("^", "")
        sub.mkdir()
        for companion, content in companions().items():
            (sub / companion).write_bytes(content)
        os.mkfifo(sub / "fifo.vtu")
        (sub / file).write_bytes(data)
        written[name] = (sub / file, message)
    return written


@pytest.mark.parametrize("family", FAMILIES)
def test_reproducers_are_located_errors(tmp_path, family):
    written = write_cases(tmp_path, FAMILIES[family])
    scene = tmp_path / "scene.yaml"
    scene.write_text("render: {size: [40, 30]}\nobjects:\n"
                     + "".join(f"  - source: {{file: {mesh.relative_to(tmp_path)}}}\n" for mesh, _ in written.values()))
    start = time.monotonic()
    result = subprocess.run([sys.executable, "-m", "pipeline.cli", "render", str(scene), "-o", str(tmp_path / "out.png")],
                            capture_output=True, text=True, timeout=TIMEOUT_S, preexec_fn=_cap, env=cli_env())
    assert result.returncode == 2, f"exit {result.returncode} after {time.monotonic() - start:.1f} s:\n{result.stderr}"
    assert "Traceback" not in result.stderr
    lines = result.stderr.splitlines()
    assert len(lines) == len(written), result.stderr
    for i, (line, (name, (mesh, message))) in enumerate(zip(lines, written.items())):
        prefix = f"{scene}:{i + 3} objects[{i}].source: cannot read mesh file {mesh}: "
        assert line.startswith(prefix) and message in line, f"{name}: {line}"
    assert not (tmp_path / "out.png").exists()


def _vtk_read(reader_class: str):
    def read(path: Path):
        from vtkmodules import vtkIOGeometry, vtkIOPLY, vtkIOXML

        for module in (vtkIOGeometry, vtkIOPLY, vtkIOXML):
            if hasattr(module, reader_class):
                reader = getattr(module, reader_class)()
        reader.SetFileName(str(path))
        reader.Update()
        return reader.GetOutput()
    return read


@pytest.mark.parametrize("name", ["ply-face-before-vertex", "ply-odd-index-list-name"])
def test_the_trial_read_survives_a_reader_that_crashes(tmp_path, name):
    """VTK's PLY reader itself, handed the files the header checks refuse: the crash (SIGSEGV or
    SIGABRT, which one depends on the heap) ends the child only. (The OBJ reader on ``vt`` past
    the end segfaults only now and then: it reads garbage where the heap allows, which is why
    the OBJ check exists.)"""
    file, data, _ = cases()[name]
    (tmp_path / file).write_bytes(data)
    with pytest.raises(trial.TrialReadError, match=r"^the reader crashed on it \(SIG(SEGV|ABRT|BUS)\)"):
        trial.trial_read(tmp_path / file, _vtk_read("vtkPLYReader"))


@pytest.mark.parametrize("crash, signal_name", [(lambda path: ctypes.string_at(0), "SIGSEGV"), (lambda path: os.abort(), "SIGABRT")])
def test_the_trial_read_names_the_signal(tmp_path, crash, signal_name):
    (tmp_path / "m.vtu").write_bytes(b"x")
    with pytest.raises(trial.TrialReadError, match=f"^the reader crashed on it \\({signal_name}\\)"):
        trial.trial_read(tmp_path / "m.vtu", crash)


def test_the_trial_read_reports_bad_cells_and_reader_errors(tmp_path):
    file, data, message = cases()["id-past-points"]
    (tmp_path / file).write_bytes(data)
    with pytest.raises(trial.TrialReadError, match=message.replace("(", r"\(").replace(")", r"\)")):
        trial.trial_read(tmp_path / file, _vtk_read("vtkXMLUnstructuredGridReader"))

    def refuses(path):
        raise ValueError("no such thing\nsecond line")

    with pytest.raises(trial.TrialReadError, match="^the reader failed: no such thing$"):
        trial.trial_read(tmp_path / file, refuses)


def test_the_trial_read_ends_a_reader_that_hangs(tmp_path, monkeypatch):
    """A reader stuck like VTK's on 2³² components (measured: past 60 s) is killed at the limit."""
    monkeypatch.setattr(trial, "TIME_BASE_S", 1.0)
    (tmp_path / "m.vtu").write_bytes(b"x")
    start = time.monotonic()
    with pytest.raises(trial.TrialReadError, match="did not finish within 1 s"):
        trial.trial_read(tmp_path / "m.vtu", lambda path: time.sleep(30))
    assert time.monotonic() - start < 5


def test_the_trial_read_caps_the_childs_memory(tmp_path):
    """An allocation a lying size asks for fails in the child (under this process's cap or the
    machine's memory), whatever this process may use."""
    (tmp_path / "m.vtu").write_bytes(b"x")
    physical = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    with pytest.raises(trial.TrialReadError, match="the reader failed: MemoryError"):
        trial.trial_read(tmp_path / "m.vtu", lambda path: bytearray(2 * physical))


def test_the_cell_size_table_is_vtks():
    """Every fixed size in the table is the point count of VTK's own cell of that type."""
    from vtkmodules.vtkCommonDataModel import vtkGenericCell

    from pipeline.scene.cell_checks import FIXED_SIZES

    for cell_type, size in FIXED_SIZES.items():
        cell = vtkGenericCell()
        cell.SetCellType(cell_type)
        assert cell.GetNumberOfPoints() == size, cell_type


@pytest.mark.parametrize("cell_type, ids, problem", [
    (pv.CellType.LAGRANGE_HEXAHEDRON, 27, None), (pv.CellType.LAGRANGE_WEDGE, 21, None),
    (pv.CellType.BEZIER_TRIANGLE, 10, None), (pv.CellType.POLYGON, 5, None),
    (pv.CellType.LAGRANGE_HEXAHEDRON, 26, "cell 0 is a Lagrange hexahedron (type 72) with 26 point ids"),
    (pv.CellType.POLYGON, 2, "cell 0 (type 7) has 2 point ids; that type needs at least 3"),
    (pv.CellType.QUADRATIC_TETRA, 4, "cell 0 is a cell (type 24) with 4 point ids; that type has 10"),
])
def test_cells_of_every_kind_are_held_to_their_size(cell_type, ids, problem):
    from pipeline.scene.cell_checks import cells_problem

    grid = pv.UnstructuredGrid(np.array([ids, *range(ids)]), np.array([int(cell_type)], dtype=np.uint8),
                               np.random.default_rng(0).random((ids, 3)))
    found = cells_problem(grid)
    assert (found is None) if problem is None else found.startswith(problem), found
