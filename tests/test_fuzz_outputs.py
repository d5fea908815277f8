"""Property: wherever ``shadepipe tune -o`` is pointed, and whatever already lies there (a
user's files of every kind tune writes, links to the scene's inputs, object names that clean
alike), tune ends in exit 0 having written only its own marked files, or in exit 2 with one
line; every file that was there before is byte for byte as it was unless shadepipe wrote it,
and no temporary file is left. Runs the real command in a subprocess under ``test_fuzz``'s cap.
"""
from __future__ import annotations

import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pyvista as pv
from hypothesis import given, settings
from hypothesis import strategies as st

from pipeline.files.marks import is_ours
from pipeline.files.png import png_bytes
from tests.conftest import cli_env
from tests.test_fuzz import FUZZ, TIMEOUT_S, _cap_memory

FUZZ_OUTPUTS = settings(FUZZ, max_examples=int(os.environ.get("SHADEPIPE_FUZZ_EXAMPLES", 4)))
NAMES = st.sampled_from(["tuned.yaml", "t u n e d.yml", "é.yaml", "scene.yaml", "scan.vtp", "notes.txt", "-.yaml"])
#: What may already lie under a name tune could write: nothing, a user's file, one shadepipe wrote, a link to an input.
LYING = st.sampled_from(["nothing", "text", "user_png", "marked_png", "user_vtp", "link_scene", "link_mesh"])
OBJECT_NAMES = st.sampled_from([("scan", "ball"), ("part a", "part/a"), ("Lid", "lid")])


def lay(path: Path, what: str, folder: Path) -> None:
    if what == "text":
        path.write_text("my notes")
    elif what == "user_png":
        path.write_bytes(b"\x89PNG\r\n\x1a\n" + b"\0" * 32)
    elif what == "marked_png":
        path.write_bytes(png_bytes(np.zeros((2, 2, 3), np.uint8)))
    elif what == "user_vtp":  # a user's VTK mesh, whatever the name it lies under
        pv.Sphere(theta_resolution=6, phi_resolution=6).save(folder / "mine.vtp")
        path.write_bytes((folder / "mine.vtp").read_bytes())
    elif what in ("link_scene", "link_mesh"):
        os.symlink(folder / ("s.yaml" if what == "link_scene" else "scan.vtp"), path)


@FUZZ_OUTPUTS
@given(name=NAMES, lying=LYING, mesh_lying=LYING, objects=OBJECT_NAMES, report=st.booleans())
def test_tune_outputs_never_replace_what_is_not_its_own(name, lying, mesh_lying, objects, report):
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        pv.Sphere(theta_resolution=24, phi_resolution=24).save(folder / "scan.vtp")
        (folder / "s.yaml").write_text(
            "render: {size: [48, 36]}\nobjects:\n"
            f"  - {{name: '{objects[0]}', source: {{file: scan.vtp}}, transform: {{translate: [-0.6, 0, 0]}}}}\n"
            f"  - {{name: '{objects[1]}', source: {{primitive: sphere, resolution: 16}}, transform: {{translate: [0.6, 0, 0]}}}}\n")
        out = folder / name
        if not out.exists():
            lay(out, lying, folder)
        for stem in ("scan", "part_a-0", "Lid-0"):  # a mesh tune may pick: a user's file under its name
            for faces in (128, 256, 512):
                target = folder / f"{Path(name).stem}-{stem}-{faces}.vtp"
                if not os.path.lexists(target):
                    lay(target, mesh_lying, folder)
        before = {p.name: (p.is_symlink(), p.read_bytes()) for p in folder.iterdir()}
        argv = [sys.executable, "-m", "pipeline.cli", "tune", "s.yaml", "--max-error", "30", f"--output={name}"]
        argv += ["--report", "plots"] if report else []
        result = subprocess.run(argv, capture_output=True, text=True, timeout=TIMEOUT_S, preexec_fn=_cap_memory,
                                env=cli_env(), cwd=folder)
        context = f"\nargv: {argv}\nlying: {lying}, {mesh_lying}\nstderr: {result.stderr[-2000:]}"
        assert result.returncode in (0, 2) and "Traceback" not in result.stderr, context
        now = {p.name: (p.is_symlink(), p.read_bytes()) for p in folder.iterdir() if p.is_file()}
        assert not [n for n in now if n.endswith(".tmp")], context
        for file, (link, data) in before.items():  # a changed file is one shadepipe wrote (and marked)
            assert file in now, f"{file} removed" + context
            if now[file] != (link, data):
                assert result.returncode == 0 and not link and is_ours(folder / file, Path(file).suffix.lower()), \
                    f"{file} replaced" + context
        if result.returncode == 2:
            assert len(result.stderr.splitlines()) == 1, context
            assert set(now) == set(before) and not (folder / "plots").exists(), context  # nothing half-written
        else:
            assert is_ours(out, Path(name).suffix.lower()), context
