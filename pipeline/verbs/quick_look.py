"""The quick look (``render DATA``, ``init DATA``): a data or mesh file shown with the defaults,
no pipeline file. The flags make the pipeline file a user would write (:func:`scene_data`),
validated and loaded exactly as that file; each problem is placed at the flag that set the field.
"""
from __future__ import annotations

import argparse
import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from pipeline.config.load import load_data
from pipeline.errors import PipelineError, Problem
from pipeline.scene.scene import Scene, load
from pipeline.scene.sources import MESH_EXTENSIONS
from pipeline.verbs.planned import Refused

#: The quick look's lighting model (README's first example's) and view (PyVista's ``plot``'s).
DEFAULT_MODEL, DEFAULT_VIEW = "blinn_phong", "iso"
#: The options that describe a data file's scene, as ``--NAME``.
FLAGS = ("scalars", "cmap", "model", "view")
#: The field each flag sets, as error messages name it.
FLAG_OF_FIELD = {
    "objects[0].material.color.array": "--scalars",
    "objects[0].material.color.cmap": "--cmap",
    "objects[0].material": "--model",
    "objects[0].material.model": "--model",
    "camera.view": "--view",
    "camera": "--view",
    "objects[0].source": "",
}


def add_flags(p: argparse.ArgumentParser) -> None:
    """The options of a data file's scene (render and init)."""
    p.add_argument("--scalars", metavar="NAME", help="data file: colour by this point or cell array (default: one colour)")
    p.add_argument("--cmap", metavar="NAME", help="data file, with --scalars: a matplotlib colormap (default viridis)")
    p.add_argument("--model", metavar="M", help=f"data file: the lighting model (default {DEFAULT_MODEL}; docs/models.md)")
    p.add_argument("--view", metavar="V", help=f"data file: iso, xy, xz, yz, -xy, ... as PyVista's camera_position "
                   f"(default {DEFAULT_VIEW}), the camera fitted to the data")


def is_data_file(file: str) -> bool:
    """Whether ``file`` is a data or mesh file (by its extension), not a pipeline file."""
    return Path(file).suffix.lower() in MESH_EXTENSIONS


def refuse_flags(args: argparse.Namespace) -> None:
    """Refuse the data file's options given with a pipeline file (its scene says all that)."""
    given = [f"--{name}" for name in FLAGS if getattr(args, name) is not None]
    if given:
        raise Refused(f"{args.file}: {', '.join(given)} only with a data or mesh file ({' '.join(MESH_EXTENSIONS)}); "
                      "a pipeline file sets its material and camera itself")


def scene_data(args: argparse.Namespace, file: str) -> dict:
    """The pipeline file of a quick look of ``file`` (the source's path as the file will name it)."""
    if args.cmap is not None and args.scalars is None:
        raise Refused(f"{args.file}: --cmap colours by an array: give --scalars NAME too")
    material: dict = {"model": args.model or DEFAULT_MODEL}
    if args.scalars is not None:
        material["color"] = {"array": args.scalars, "cmap": args.cmap or "viridis"}
    return {"version": 1, "camera": {"view": args.view or DEFAULT_VIEW},
            "objects": [{"source": {"file": file}, "material": material}]}


def quick_look(args: argparse.Namespace) -> Scene:
    """The scene of ``args.file``, a data file, loaded as its pipeline file would be."""
    with flag_problems():
        return load(load_data(scene_data(args, args.file), args.file, Path(os.getcwd())))


@contextmanager
def flag_problems() -> Iterator[None]:
    """Re-raise a :class:`PipelineError` with each problem at the flag that set its field."""
    try:
        yield
    except PipelineError as exc:
        raise PipelineError([Problem(p.source, FLAG_OF_FIELD.get(p.path, p.path), p.message, p.line)
                             for p in exc.problems]) from None
