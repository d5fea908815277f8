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
from pipeline.scene.sources import load_source, prepared_surface, outer_surface


def mesh_name(label: str, faces: int) -> str:
    """``<object>-<faces>.vtp``, the object's label with only letters, digits, - and _."""
    return f"{file_stem(label)}-{faces}.vtp"


def decimated_meshes(obj: ObjectConfig, label: str, base_dir: Path, counts: list[int], folder: Path) -> dict[int, str]:
    """The object's surface decimated to each of ``counts`` faces (finest first, each from the
    one before), written in ``folder``; the path of each count's file. Where a rung leaves the
    mesh as it was (the faces left are all kept: boundaries, creases), the coarser rungs would
    be the same mesh and are left out."""
    data = load_source(obj.source, base_dir)
    own_normals = not any(step.name == "normals" for step in obj.filters)  # as the scene keeps a file's normals
    mesh = prepared_surface(data if isinstance(data, pv.PolyData) else outer_surface(data), normals=own_normals)
    paths = {}
    for faces in sorted(counts, reverse=True):
        before, mesh = mesh.n_cells, filters.decimate(mesh, faces)
        if paths and mesh.n_cells == before:
            break
        path = folder / mesh_name(label, faces)
        mesh.save(path)
        paths[faces] = str(path)
    return paths
