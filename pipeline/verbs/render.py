"""``shadepipe render``: one pipeline file, or a data file's quick look, to a PNG (or stdout), off-screen."""
from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from pipeline.errors import EXIT_INVALID, EXIT_OK
from pipeline.files.png import png_bytes
from pipeline.scene.inputs import loaded_inputs
from pipeline.scene.scene import Scene, load
from pipeline.scene.sources import MESH_EXTENSIONS
from pipeline.verbs.arguments import add_force, size
from pipeline.verbs.planned import Output, Plan
from pipeline.verbs.quick_look import add_flags, is_data_file, quick_look, refuse_flags

HELP = "render a pipeline file, or a quick look of a data or mesh file, to a PNG, off-screen"
DESCRIPTION = (f"FILE is a pipeline file, or a data or mesh file ({' '.join(MESH_EXTENSIONS)}): "
               "its quick look, the pipeline file `shadepipe init` writes for it rendered with no file written.")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", help="pipeline file (YAML or JSON), or a data or mesh file")
    p.add_argument("-o", "--output", help="PNG to write, '-' for stdout (default: render.output, else FILE's name with .png)")
    add_force(p)
    p.add_argument("--size", type=size, help="WIDTHxHEIGHT, overrides render.size")
    p.add_argument("-v", "--verbose", action="store_true", help="also print what the filters did")
    add_flags(p)


@dataclass(kw_only=True)
class RenderPlan(Plan):
    scene: Scene
    out: Path | None  # None: to stdout
    start: float


def plan(args: argparse.Namespace) -> RenderPlan:
    """The scene, loaded, and its PNG (none for ``-o -``)."""
    start = time.perf_counter()
    if is_data_file(args.file):
        scene = quick_look(args)
    else:
        refuse_flags(args)
        scene = load(args.file)
    out = None if args.output == "-" else _output_path(args, scene)
    outputs = [] if out is None else [Output(out, _output_where(args, scene), force=args.force)]
    return RenderPlan(outputs=outputs, inputs=loaded_inputs(scene.loaded), scene=scene, out=out, start=start)


def run(args: argparse.Namespace, plan: RenderPlan) -> int:
    image = plan.scene.render(args.size)
    if plan.out is None:  # a full or closed stdout is main's to report
        if sys.stdout is not None:
            sys.stdout.buffer.write(png_bytes(image))
        return EXIT_OK
    try:
        plan.write(plan.out, png_bytes(image))
    except OSError as exc:
        print(f"{plan.out}: cannot write the image: {exc}", file=sys.stderr)
        return EXIT_INVALID
    if args.verbose:
        _report_filters(plan.scene)
    h, w = image.shape[:2]
    print(f"wrote {plan.out} ({w}x{h}) in {time.perf_counter() - plan.start:.2f} s")
    return EXIT_OK


def _output_path(args: argparse.Namespace, scene: Scene) -> Path:
    if args.output:
        return Path(args.output)
    if scene.config.render.output:
        return scene.loaded.base_dir / scene.config.render.output
    return Path(Path(args.file).stem + ".png")


def _output_where(args: argparse.Namespace, scene: Scene) -> str:
    """Where the output path was given, for messages: ``-o OUT``, or the file's ``render.output`` line."""
    if args.output:
        return f"-o {args.output}".replace("\0", "\\0")  # a NUL byte must not reach the terminal
    if scene.config.render.output:
        return str(scene.loaded.problem(("render", "output"), "")).rstrip(": ")
    return f"{args.file}: the default output"


def _report_filters(scene: Scene) -> None:
    """What the filters reported in the meshes' field data (counts of removed items, fallbacks)."""
    for obj in scene.objects:
        data = obj.mesh.field_data
        counts = [f"{name.replace('_', ' ')}: {int(data[name][0])}" for name in data.keys() if data[name].size == 1]
        print(f"{obj.label}: {obj.mesh.n_points} points, {obj.mesh.n_cells} faces" + "".join(f"; {c}" for c in counts))
