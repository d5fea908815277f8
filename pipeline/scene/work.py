"""The scene's work counted again with its mesh files read (pipeline.config.work counted them
as empty): every file is read first, once however many objects name it, and its real size joins
the estimate before any object's filters run."""
from __future__ import annotations

import pyvista as pv

from pipeline.config import LoadedConfig
from pipeline.config.sources import MeshFile, MeshSize
from pipeline.config.work import StepRefused, object_seconds, too_much
from pipeline.errors import PipelineError, Problem
from pipeline.scene.sources import SourceError, read_mesh, resolve_mesh_path


def read_mesh_files(loaded: LoadedConfig) -> tuple[dict[int, pv.DataSet | None], list[tuple[int, Problem]]]:
    """Each mesh-file object's data as read (None where it could not be, or a filter step is past
    its own bound), and those problems with their object's index. A scene whose estimate, with
    the files' sizes, is past the bound is a :class:`PipelineError` at ``objects``."""
    cfg = loaded.config
    seconds = sum(object_seconds(obj, obj.source.mesh_size()) for obj in cfg.objects)
    data: dict[int, pv.DataSet | None] = {}
    read: dict = {}  # path -> data or its SourceError: a file named by many objects is read once
    problems = []
    for i, obj in enumerate(cfg.objects):
        if not isinstance(obj.source, MeshFile):
            continue
        data[i] = None
        try:
            path = resolve_mesh_path(obj.source, loaded.base_dir)
            if path not in read:
                try:
                    read[path] = read_mesh(path)
                except SourceError as exc:
                    read[path] = exc
            if isinstance(read[path], SourceError):
                raise read[path]
            size = MeshSize(read[path].n_points, read[path].n_cells) if isinstance(read[path], pv.PolyData) else MeshSize(0, 0)
            seconds += object_seconds(obj, size) - object_seconds(obj, MeshSize(0, 0))
        except SourceError as exc:
            problems.append((i, loaded.problem(("objects", i, "source"), str(exc))))
            continue
        except StepRefused as exc:
            problems.append((i, loaded.problem(("objects", i, "filters", exc.index, exc.name), str(exc))))
            continue
        data[i] = read[path]
    message = too_much(seconds, len(cfg.objects))
    if message:
        raise PipelineError([p for _, p in problems] + [loaded.problem(("objects",), message)])
    return data, problems
