"""The whole scene's work, bounded before any of it is done: YAML aliases that multiply objects
each within its own limits, mesh files named many times, and multiblock files of many blocks.
Each ends as one located line and exit 2, through the real command under a 3 GiB address-space
cap, within seconds (before the bound each ran for minutes)."""
from __future__ import annotations

import resource
import subprocess
import sys
import time

import pytest
import pyvista as pv

from pipeline.config import load_config
from pipeline.config.work import MAX_SCENE_SECONDS, SECONDS_PER_OBJECT, SECONDS_PER_TRIANGLE
from pipeline.config.schema import MAX_OBJECTS
from pipeline.files.mesh_checks import MAX_BLOCKS
from tests.conftest import cli_env

MEMORY_CAP = 3 * 2**30
#: Each refusal takes 1-6 s here (2026-12-22, 2 shared cores); the old code ran for minutes.
TIMEOUT_S = 30


def _cap() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP, MEMORY_CAP))


def refused(path, verb: str = "validate") -> str:
    """The one line of stderr of ``shadepipe VERB path``, which must exit 2 within :data:`TIMEOUT_S`."""
    start = time.monotonic()
    result = subprocess.run([sys.executable, "-m", "pipeline.cli", verb, str(path)], capture_output=True, text=True,
                            timeout=TIMEOUT_S, preexec_fn=_cap, env=cli_env())
    assert result.returncode == 2, f"exit {result.returncode} after {time.monotonic() - start:.1f} s:\n{result.stderr}"
    assert "Traceback" not in result.stderr and len(result.stderr.splitlines()) == 1, result.stderr
    return result.stderr.strip()


def test_aliased_copies_of_a_large_sphere_are_refused_before_any_is_built(tmp_path):
    text = ("render: {size: [40, 30]}\nobjects:\n  - &big {source: {primitive: sphere, resolution: 2048}}\n"
            + "".join("  - *big\n" for _ in range(99)))
    assert len(text) < 3000
    (tmp_path / "s.yaml").write_text(text)
    line = refused(tmp_path / "s.yaml", "render")
    assert line.startswith(f"{tmp_path / 's.yaml'}:2 objects: the scene's work, about "), line
    assert f"exceeds {MAX_SCENE_SECONDS:g} s" in line


def test_thousands_of_objects_smoothing_many_times_are_refused(tmp_path):
    text = ("render: {size: [40, 30]}\nobjects:\n  - &o {source: {primitive: sphere}, filters: [{smooth: {iterations: 10000}}]}\n"
            + "".join("  - *o\n" for _ in range(MAX_OBJECTS - 1)))
    (tmp_path / "s.yaml").write_text(text)
    line = refused(tmp_path / "s.yaml", "render")
    assert line.startswith(f"{tmp_path / 's.yaml'}:2 objects: the scene's work, about "), line


def test_a_mesh_file_named_many_times_counts_once_read(tmp_path):
    """A file's size is known once it is read; every file is read (once) before any filter runs."""
    pv.Sphere(theta_resolution=128, phi_resolution=128).save(tmp_path / "ball.vtp")  # 16,130 points
    text = ("render: {size: [40, 30]}\nobjects:\n  - &o {source: {file: ball.vtp}, filters: [{smooth: {iterations: 10000}}]}\n"
            + "".join("  - *o\n" for _ in range(11)))
    (tmp_path / "s.yaml").write_text(text)
    load_config(tmp_path / "s.yaml")  # the config alone cannot know the file's size
    line = refused(tmp_path / "s.yaml")
    assert line.startswith(f"{tmp_path / 's.yaml'}:2 objects: the scene's work, about "), line


def test_the_largest_scenes_the_bound_accepts(tmp_path):
    """The estimate leaves room for what the scene's other limits allow: the most objects, small,
    and a few of the largest spheres."""
    small = 8 * 6 * 2  # triangles of a resolution-8 sphere
    assert MAX_OBJECTS * (SECONDS_PER_OBJECT + small * SECONDS_PER_TRIANGLE) <= MAX_SCENE_SECONDS
    spheres = int(MAX_SCENE_SECONDS // (SECONDS_PER_OBJECT + 2 * 2048 * 2046 * SECONDS_PER_TRIANGLE))
    assert spheres >= 4
    load_config({"objects": [{"source": {"primitive": "sphere", "resolution": 2048}}] * spheres})
    load_config({"objects": [{"source": {"primitive": "sphere", "resolution": 8}}] * MAX_OBJECTS})
    with pytest.raises(Exception, match="the scene's work"):
        load_config({"objects": [{"source": {"primitive": "sphere", "resolution": 2048}}] * (spheres + 1)})


@pytest.mark.parametrize("source", [
    {"primitive": "sphere", "resolution": 7}, {"primitive": "cube"},
    {"primitive": "cylinder", "resolution": 9}, {"primitive": "cylinder", "resolution": 9, "capping": False},
    {"primitive": "cone", "resolution": 9}, {"primitive": "cone", "resolution": 9, "capping": False},
    {"primitive": "torus", "resolution": 11}, {"primitive": "plane", "resolution": 5}])
def test_a_primitives_size_is_known_before_it_is_built(source):
    from pipeline.scene.sources import build_primitive

    src = load_config({"objects": [{"source": source}]}).config.objects[0].source
    mesh = build_primitive(src)
    assert src.mesh_size() == (mesh.n_points, mesh.n_cells)


def test_a_multiblock_file_of_too_many_blocks_is_refused_before_vtk_reads_it(tmp_path):
    pv.Sphere(theta_resolution=8, phi_resolution=8).save(tmp_path / "b.vtp")
    body = "".join(f'<DataSet index="{i}" file="b.vtp"/>' for i in range(20_000))
    (tmp_path / "m.vtm").write_text('<?xml version="1.0"?><VTKFile type="vtkMultiBlockDataSet" version="1.0">'
                                    f"<vtkMultiBlockDataSet>{body}</vtkMultiBlockDataSet></VTKFile>")
    (tmp_path / "s.yaml").write_text("render: {size: [40, 30]}\nobjects:\n  - source: {file: m.vtm}\n")
    line = refused(tmp_path / "s.yaml")
    assert line == (f"{tmp_path / 's.yaml'}:3 objects[0].source: cannot read mesh file {tmp_path / 'm.vtm'}: the multiblock "
                    f"file names 20000 or more block files (nested ones included); at most {MAX_BLOCKS} are read")
