"""``shadepipe init``: a starter pipeline file for a data or mesh file: the quick look's scene,
with the data's arrays, bounds, counts and the fitted camera as comments."""
from __future__ import annotations

import argparse
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyvista as pv
import yaml

from pipeline.errors import EXIT_OK
from pipeline.scene.camera import Camera
from pipeline.scene.inputs import loaded_inputs
from pipeline.scene.scene import Scene
from pipeline.scene.sources import MESH_EXTENSIONS, read_mesh
from pipeline.verbs.arguments import add_force
from pipeline.verbs.planned import Output, Plan, Refused, yaml_suffix
from pipeline.verbs.quick_look import add_flags, flag_problems, is_data_file, quick_look, scene_data

HELP = "write a starter pipeline file for a data or mesh file, its arrays, bounds and fitted camera as comments"
DESCRIPTION = ("The file loads FILE (its path relative to the output's folder) with the quick look's material and "
               "camera (what `shadepipe render FILE` draws with the same options), and lists as comments each point "
               "and cell array (components, range, type), the bounds, the numbers of points and cells and the "
               "fitted camera. An existing output is replaced only with --force.")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", help=f"data or mesh file ({' '.join(MESH_EXTENSIONS)})")
    p.add_argument("-o", "--output", required=True, metavar="SCENE.yaml", help="the pipeline file to write")
    add_force(p)
    add_flags(p)


@dataclass(kw_only=True)
class InitPlan(Plan):
    scene: Scene


def plan(args: argparse.Namespace) -> InitPlan:
    """The quick look's scene, loaded (every problem of the flags found now), and the file."""
    if not is_data_file(args.file):
        raise Refused(f"{args.file}: init starts from a data or mesh file ({' '.join(MESH_EXTENSIONS)})")
    scene = quick_look(args)
    where = f"-o {args.output}".replace("\0", "\\0")
    out = Output(Path(args.output), where, suffix=yaml_suffix(args.output), force=args.force, replaces_own=False)
    return InitPlan(outputs=[out], inputs=loaded_inputs(scene.loaded), scene=scene)


def run(args: argparse.Namespace, plan: InitPlan) -> int:
    with flag_problems():
        camera = plan.scene.camera()
    folder = os.path.realpath(Path(args.output).parent)
    data = scene_data(args, os.path.relpath(os.path.realpath(args.file), folder))
    notes = summary(read_mesh(Path(os.path.realpath(args.file))), Path(args.file).name)
    text = "\n".join(f"# {line}".rstrip() for line in notes + camera_lines(camera, plan.scene.size()))
    plan.write(args.output, (text + "\n" + yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=10000)).encode())
    print(f"wrote {args.output}")
    return EXIT_OK


def summary(data: pv.DataSet, name: str) -> list[str]:
    """What a user needs to write the file's scene: the data's kind, counts, bounds and arrays."""
    b = data.bounds
    lines = [f"shadepipe init: a starter pipeline file for {printable(name)} (every field: docs/pipeline-file.md)", "",
             f"{type(data).__name__}: {counted(data.n_points, 'point')}, {counted(data.n_cells, 'cell')}",
             "bounds: " + ", ".join(f"{axis} {number(b[2 * k])}..{number(b[2 * k + 1])}" for k, axis in enumerate("xyz"))]
    for kind, arrays in (("point", data.point_data), ("cell", data.cell_data)):
        lines.append(f"{kind} arrays (name: components, range, type):" if arrays.keys() else f"{kind} arrays: none")
        lines += [f"  {printable(key)}: {array_line(np.asarray(arrays[key]))}" for key in arrays.keys()]
    lines.append("colour by one: material.color: {array: NAME, cmap: viridis} (or init --scalars NAME)")
    return lines


def array_line(values: np.ndarray) -> str:
    """An array's components, range (of the magnitude, for vectors: what colouring maps) and type."""
    width = 1 if values.ndim == 1 else values.shape[1]
    components = counted(width, "component")
    if values.dtype.kind in "OSU":
        return f"{components}, no range, text"
    if not np.issubdtype(values.dtype, np.number) or np.issubdtype(values.dtype, np.complexfloating):
        return f"{components}, no range, {values.dtype}"
    s = values.astype(np.float64) if width == 1 else np.linalg.norm(values.astype(np.float64), axis=1)
    s = s[np.isfinite(s)]
    span = f"{number(s.min())}..{number(s.max())}" if s.size else "no finite values"
    return f"{components}, {'magnitude ' if width != 1 else ''}{span}, {values.dtype}"


def camera_lines(camera: Camera, size: tuple[int, int]) -> list[str]:
    """The fitted camera as the ``camera`` line that pins it."""
    return ["", f"the fitted camera at {size[0]}x{size[1]}; to pin it, put this line in place of camera: below",
            f"camera: {{position: {vec(camera.position)}, focal_point: {vec(camera.focal_point)}, "
            f"view_up: {vec(camera.view_up)}}}", ""]


def counted(n: int, what: str) -> str:
    """``n what``, plural unless n is 1."""
    return f"{n} {what}" + ("" if n == 1 else "s")


def vec(values) -> str:
    """A vector as a YAML list of :func:`number`."""
    return "[" + ", ".join(number(c) for c in values) + "]"


def number(value: float) -> str:
    """``value`` in six significant digits (``-0`` as ``0``)."""
    return f"{float(value) + 0.0:.6g}"


def printable(text: str) -> str:
    """``text`` as it is when it prints on one line, else its repr (a comment must not end early)."""
    return text if text.isprintable() else repr(text)
