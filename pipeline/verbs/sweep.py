"""``shadepipe sweep FILE --set PATH=V1,V2,... -o DIR``: a file's variants over a grid of field
values, rendered like a batch (``DIR/<stem>-<k>.png``), then their contact sheet ``DIR/sheet.png``."""
from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from pipeline.batch.contact_sheet import contact_sheet
from pipeline.batch.jobs import Job, report
from pipeline.batch.sweep import Setting, SweepError, Variant, parse_setting, variants
from pipeline.errors import EXIT_INVALID
from pipeline.files.png import png_bytes, read_png
from pipeline.scene.inputs import data_inputs, file_inputs
from pipeline.verbs import many_scenes
from pipeline.verbs.planned import Plan, Refused

HELP = "render a file's variants over a grid of field values, and a contact sheet"
DESCRIPTION = None


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", help="pipeline file (YAML or JSON)")
    p.add_argument("--set", action="append", required=True, metavar="PATH=V1,V2,...",
                   help="a field path as in error messages and its values (YAML), e.g. objects[0].material.shininess=8,32,128")
    many_scenes.add_options(p)


@dataclass(kw_only=True)
class SweepPlan(Plan):
    settings: list[Setting]
    grid: list[Variant]
    jobs: list[Job]
    sheet: Path
    start: float


def plan(args: argparse.Namespace) -> SweepPlan:
    """A job per variant and its PNG, and the sheet; every variant's meshes are inputs."""
    start = time.perf_counter()
    many_scenes.check_options(args)
    try:
        settings = [parse_setting(text) for text in args.set]
        grid = variants(args.file, settings)
    except SweepError as exc:
        raise Refused(str(exc)) from None
    folder = Path(args.output)
    jobs = [Job(f"{v.name} {v.label}", v, folder / f"{v.name}.png") for v in grid]
    inputs = file_inputs(args.file) + [path for v in grid for path in data_inputs(v.data, v.base_dir)]
    sheet = folder / "sheet.png"
    return SweepPlan(outputs=many_scenes.outputs(args, [job.output for job in jobs] + [sheet]), inputs=inputs,
                     settings=settings, grid=grid, jobs=jobs, sheet=sheet, start=start)


def run(args: argparse.Namespace, plan: SweepPlan) -> int:
    results = many_scenes.render(plan.jobs, args, plan)
    if isinstance(results, int):
        return results
    status = report(plan.jobs, results, time.perf_counter() - plan.start)
    cells = [(read_png(job.output) if r.ok else None, "\n".join(v.values + (() if r.ok else ("(failed)",))))
             for job, r, v in zip(plan.jobs, results, plan.grid)]
    columns = len(plan.settings[-1].values) if len(plan.settings) > 1 else min(len(cells), 6)
    sheet = contact_sheet(cells, columns)
    try:
        plan.write(plan.sheet, png_bytes(sheet))
    except OSError as exc:
        print(f"{plan.sheet}: cannot write the contact sheet: {exc}", file=sys.stderr)
        return EXIT_INVALID
    print(f"wrote {plan.sheet}")
    return status
