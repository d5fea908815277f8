"""``shadepipe batch FILES... -o DIR``: many pipeline files to ``DIR/<stem>.png``, with a summary.

Exit status 0 when every scene rendered, 2 when any input was invalid, else 1 when any failed
inside; one scene's failure never stops the others. Ctrl-C exits 130 (the PNGs written so far are whole).
"""
from __future__ import annotations

import argparse
import time
from dataclasses import dataclass
from pathlib import Path

from pipeline.batch.jobs import Job, report
from pipeline.scene.inputs import file_inputs
from pipeline.verbs import many_scenes
from pipeline.verbs.planned import Plan, Refused

HELP = "render many pipeline files to DIR/<stem>.png, with a summary"
DESCRIPTION = None


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("files", nargs="+", metavar="FILE")
    many_scenes.add_options(p)


@dataclass(kw_only=True)
class BatchPlan(Plan):
    jobs: list[Job]
    start: float


def plan(args: argparse.Namespace) -> BatchPlan:
    """A job per file and its PNG; two files of one stem are refused."""
    start = time.perf_counter()
    many_scenes.check_options(args)
    jobs = file_jobs(args.files, Path(args.output))
    inputs = [path for file in args.files for path in file_inputs(file)]
    return BatchPlan(outputs=many_scenes.outputs(args, [job.output for job in jobs]), inputs=inputs, jobs=jobs, start=start)


def run(args: argparse.Namespace, plan: BatchPlan) -> int:
    results = many_scenes.render(plan.jobs, args, plan)
    if isinstance(results, int):
        return results
    return report(plan.jobs, results, time.perf_counter() - plan.start)


def file_jobs(files: list[str], folder: Path) -> list[Job]:
    """A job per file, writing ``folder/<stem>.png``; two files with one stem are :class:`Refused`."""
    first: dict[str, str] = {}
    for file in files:
        stem = Path(file).stem
        if stem in first:
            raise Refused(f"{first[stem]} and {file} would both write {folder / (stem + '.png')}; "
                          "rename one or render them in separate batches")
        first[stem] = file
    return [Job(file, file, folder / f"{Path(file).stem}.png") for file in files]
