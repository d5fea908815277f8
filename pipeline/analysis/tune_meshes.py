"""The decimated meshes ``tune`` tries for a mesh file: its surface (as read, before the
object's transform and filters) decimated once per rung of the face ladder, each rung from the
next finer one, and written as ``.vtp`` (every point and cell array kept). A candidate reads
its rung's file in place of the original, so the tuned file renders a small mesh directly
instead of decimating a large one at every load."""
from __future__ import annotations

from pathlib import Path

import pyvista as pv

import filters
from pipeline.analysis.file_names import file_stem
from pipeline.config.schema import ObjectConfig
from pipeline.files.marks import mark_mesh
from pipeline.scene.sources import load_source, prepared_surface, outer_surface


def mesh_name(label: str, faces: int) -> str:
    """``<object>-<faces>.vtp``, the object's label with only letters, digits, - and _."""
    return f"{file_stem(label)}-{faces}.vtp"


def decimated_meshes(obj: ObjectConfig, stem: str, base_dir: Path, counts: list[int], folder: Path) -> dict[int, tuple[int, str]]:
    """The object's surface decimated towards each of ``counts`` faces (finest first, each from
    the one before), written in ``folder`` and named by the faces it has: for each target, the
    faces it reached and its file. A rung with no fewer faces than the one before (the faces left
    are all kept: boundaries, creases) adds nothing and is left out; one decimate refuses (its
    cost bound, or a target it cannot come within reach of) ends the ladder."""
    data = load_source(obj.source, base_dir)
    own_normals = not any(step.name == "normals" for step in obj.filters)  # as the scene keeps a file's normals
    mesh = prepared_surface(data if isinstance(data, pv.PolyData) else outer_surface(data), normals=own_normals)
    paths = {}
    for target in sorted(counts, reverse=True):
        try:
            decimated = filters.decimate(mesh, target)
        except ValueError:  # past decimate's cost bound, or a target it cannot come near: coarser ones neither
            break
        if decimated.n_cells >= mesh.n_cells:  # no fewer faces (creases, boundaries): the rung adds nothing
            continue
        mesh = decimated
        path = folder / mesh_name(stem, mesh.n_cells)
        mark_mesh(mesh.copy(deep=False)).save(path)
        paths[target] = (mesh.n_cells, str(path))
    return paths
