"""Many scenes, one progress bar, one summary: the rendering under ``shadepipe batch`` and ``sweep``.

Each job's PNG is written atomically as its scene finishes; one scene's failure never stops
the others. Scenes render in worker processes (``--jobs``, default one), so even a crash in a
mesh reader fails only its scene. Ctrl-C stops the workers (:class:`Interrupted`; the PNGs
written so far are whole). The summary's exit status: 0 when every scene rendered, 2 when any
input was invalid, else 1 when any failed inside.
"""
from __future__ import annotations

import argparse
import os
import sys
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable, Iterator

from tqdm import tqdm

from pipeline.batch.pool import outcomes
from pipeline.batch.render_worker import Outcome, Spec, Task
from pipeline.errors import EXIT_INTERNAL, EXIT_INVALID, EXIT_OK, Problem


@dataclass(frozen=True)
class Job:
    """One scene of a batch: what the summary calls it, what to render, where the PNG goes."""

    name: str
    spec: Spec
    output: Path


def render_jobs(jobs: list[Job], args: argparse.Namespace, write: Callable[[Path, bytes], object]) -> list[Outcome]:
    """Render every job in worker processes (``args``: jobs, dask, size, shared_output, quiet,
    timeout), writing each PNG by ``write(path, data)`` as it arrives; the outcomes in job order."""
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
                    write(out, outcome.png)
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
