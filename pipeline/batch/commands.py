"""``shadepipe batch`` and ``shadepipe sweep``: many scenes, one progress bar, one summary (docs/cli.md#batch, docs/cli.md#sweep).

Outputs are named after the inputs (``DIR/<stem>.png``, a sweep's ``DIR/<stem>-<k>.png``) and
written atomically as each scene finishes; one scene's failure never stops the others. Exit
status 0 when every scene rendered, 2 when any input was invalid, else 1 when any failed inside.
Scenes render in worker processes (``--jobs``, default one), so even a crash in a mesh reader
fails only its scene. Ctrl-C stops the workers and exits 130 (the PNGs written so far are whole).
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable, Iterator

from tqdm import tqdm

from pipeline.batch.contact_sheet import contact_sheet
from pipeline.batch.dask_pool import DaskAddressError, check_address
from pipeline.batch.pool import outcomes
from pipeline.batch.render_worker import Outcome, Spec, Task
from pipeline.batch.sweep import SweepError, parse_setting, variants
from pipeline.errors import (
    EXIT_INTERNAL,
    EXIT_INTERRUPTED,
    EXIT_INVALID,
    EXIT_OK,
    Problem,
)
from pipeline.files.outputs import OutputError, make_folder, output_folder_problem, output_problem, write_bytes
from pipeline.files.png import read_png, write_png
from pipeline.scene.inputs import data_inputs, file_inputs


class UsageError(ValueError):
    """A command line that cannot run (clashing outputs, no output folder); one line, exit 2."""


@dataclass(frozen=True)
class Job:
    """One scene of a batch: what the summary calls it, what to render, where the PNG goes."""

    name: str
    spec: Spec
    output: Path


def output_folder(text: str) -> Path:
    """The ``-o DIR`` folder, created if missing."""
    try:
        return make_folder(text)
    except OutputError as exc:
        raise UsageError(f"-o {text}: {exc}") from None


def check_outputs(outputs: list[Path], inputs: list[Path], option: str) -> None:
    """Every output a batch or sweep will write, checked before any rendering: one line for the first refused."""
    problem = output_folder_problem(option)
    if problem:
        raise UsageError(f"-o {option}: {problem}")
    for out in outputs:
        problem = output_problem(out, inputs, force_option=None, folder_made=True)
        if problem:
            raise UsageError(f"-o {option}: {out.name}: {problem}")


def file_jobs(files: list[str], folder: Path) -> list[Job]:
    """A job per file, writing ``folder/<stem>.png``; two files with one stem are refused."""
    first: dict[str, str] = {}
    for file in files:
        stem = Path(file).stem
        if stem in first:
            raise UsageError(f"{first[stem]} and {file} would both write {folder / (stem + '.png')}; "
                             "rename one or render them in separate batches")
        first[stem] = file
    return [Job(file, file, folder / f"{Path(file).stem}.png") for file in files]


def run(jobs: list[Job], args: argparse.Namespace, inputs: list[Path] = ()) -> list[Outcome]:
    """Render every job in worker processes (``args``: jobs, dask, size, shared_output, quiet),
    writing each PNG as it arrives (never over one of ``inputs``); the outcomes in job order."""
    shared = bool(args.shared_output)
    # Dask workers run elsewhere, in another folder: they get absolute paths
    tasks = [Task(os.path.abspath(job.spec) if args.dask and isinstance(job.spec, str) else job.spec, args.size,
                  output=str(job.output.resolve()) if shared else None) for job in jobs]
    results: list[Outcome] = [Outcome()] * len(jobs)
    quiet = args.quiet or not sys.stderr.isatty()
    written = 0
    with tqdm(total=len(jobs), file=sys.stderr, unit="scene", disable=quiet, leave=False) as bar, \
            _interrupt_reported(lambda: written, len(jobs)):
        for index, outcome in outcomes(tasks, args.jobs, args.dask, isolated=True, timeout=getattr(args, "timeout", None)):
            if outcome.png is not None:
                out = jobs[index].output
                try:
                    write_bytes(out, outcome.png, inputs)
                    outcome = replace(outcome, png=None)
                except OSError as exc:
                    outcome = replace(outcome, png=None, problems=(Problem(str(out), "", f"cannot write the image: {exc}"),))
            results[index] = outcome
            written += outcome.ok
            bar.update()
    return results


class Interrupted(Exception):
    """Ctrl-C during a batch; the message says how many PNGs were written (each one whole)."""


@contextmanager
def _interrupt_reported(written: Callable[[], int], total: int) -> Iterator[None]:
    try:
        yield
    except KeyboardInterrupt:
        raise Interrupted(f"interrupted after writing {written()} of {total} scene(s); no file is half-written") from None


def report(jobs: list[Job], results: list[Outcome], seconds: float) -> int:
    """Print the summary table (stdout) and every problem (stderr); the exit status."""
    rows = [("status", "seconds", "scene", "output or reason")]
    for job, outcome in zip(jobs, results):
        reasons = [str(p) for p in outcome.problems] or ([f"{job.name}: internal error: {outcome.error}"] if outcome.error else [])
        if not reasons:
            rows.append(("ok", f"{outcome.seconds:.2f}", job.name, str(job.output)))
        for k, reason in enumerate(reasons):
            rows.append(("failed" if k == 0 else "", f"{outcome.seconds:.2f}" if k == 0 else "", job.name if k == 0 else "", reason))
            print(reason, file=sys.stderr)
    widths = [max(len(row[i]) for row in rows) for i in range(3)]
    for row in rows:
        print(f"{row[0]:<{widths[0]}}  {row[1]:>{widths[1]}}  {row[2]:<{widths[2]}}  {row[3]}".rstrip())
    done = sum(r.ok for r in results)
    rate = f" ({done / seconds:.1f} scenes/s)" if seconds > 0 and done else ""
    print(f"{done} rendered, {len(results) - done} failed in {seconds:.2f} s{rate}")
    if any(r.problems for r in results):
        return EXIT_INVALID
    return EXIT_INTERNAL if any(r.error for r in results) else EXIT_OK


def _check_options(args: argparse.Namespace) -> None:
    if args.jobs < 1:
        raise UsageError(f"--jobs {args.jobs}: expected at least 1 worker")
    if args.dask is not None:
        try:
            check_address(args.dask)
        except DaskAddressError as exc:
            raise UsageError(str(exc)) from None
    elif args.shared_output:
        raise UsageError("--shared-output: only with --dask (workers then write into -o DIR themselves)")


def batch_command(args: argparse.Namespace) -> int:
    """``shadepipe batch FILES... -o DIR``."""
    start = time.perf_counter()
    try:
        _check_options(args)
        jobs = file_jobs(args.files, Path(args.output))
        inputs = [path for file in args.files for path in file_inputs(file)]
        check_outputs([job.output for job in jobs], inputs, args.output)
        output_folder(args.output)
        results = run(jobs, args, inputs)
    except (UsageError, DaskAddressError) as exc:
        print(exc, file=sys.stderr)
        return EXIT_INVALID
    except Interrupted as exc:
        print(exc, file=sys.stderr)
        return EXIT_INTERRUPTED
    return report(jobs, results, time.perf_counter() - start)


def sweep_command(args: argparse.Namespace) -> int:
    """``shadepipe sweep FILE --set PATH=V1,V2,... -o DIR``: the variants, then ``DIR/sheet.png``."""
    start = time.perf_counter()
    try:
        _check_options(args)
        settings = [parse_setting(text) for text in args.set]
        grid = variants(args.file, settings)
        folder = Path(args.output)
        jobs = [Job(f"{v.name} {v.label}", v, folder / f"{v.name}.png") for v in grid]
        inputs = file_inputs(args.file) + [path for v in grid for path in data_inputs(v.data, v.base_dir)]
        sheet = folder / "sheet.png"
        check_outputs([job.output for job in jobs] + [sheet], inputs, args.output)
        output_folder(args.output)
        results = run(jobs, args, inputs)
    except (UsageError, SweepError, DaskAddressError) as exc:
        print(exc, file=sys.stderr)
        return EXIT_INVALID
    except Interrupted as exc:
        print(exc, file=sys.stderr)
        return EXIT_INTERRUPTED
    status = report(jobs, results, time.perf_counter() - start)
    cells = [(read_png(job.output) if r.ok else None, "\n".join(v.values + (() if r.ok else ("(failed)",))))
             for job, r, v in zip(jobs, results, grid)]
    columns = len(settings[-1].values) if len(settings) > 1 else min(len(cells), 6)
    try:
        write_png(sheet, contact_sheet(cells, columns), inputs)
    except OSError as exc:
        print(f"{sheet}: cannot write the contact sheet: {exc}", file=sys.stderr)
        return EXIT_INVALID
    print(f"wrote {sheet}")
    return status
