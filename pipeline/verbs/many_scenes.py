"""What ``batch`` and ``sweep`` share: their options, the checks of those options, and the
rendering of their jobs with its summary (:mod:`pipeline.batch.jobs`)."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from pipeline.batch.dask_pool import DaskAddressError, check_address
from pipeline.batch.jobs import Interrupted, Job, render_jobs
from pipeline.batch.render_worker import Outcome
from pipeline.errors import EXIT_INTERRUPTED, EXIT_INVALID, short
from pipeline.verbs.arguments import add_force, number, size
from pipeline.verbs.planned import Folder, Output, Plan, Refused

#: ``batch`` and ``sweep``'s default time limit of one scene, seconds: the largest scenes a file may
#: hold (10,000 objects, 128 lights) take under a minute here.
SCENE_TIMEOUT_S = 300.0


def _seconds(text: str) -> float:
    value = number(text)
    if not 0 < value <= 86400:
        raise argparse.ArgumentTypeError(f"expected seconds in (0, 86400], got {short(text)}")
    return value


def add_options(p: argparse.ArgumentParser) -> None:
    """The options ``batch`` and ``sweep`` share."""
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="folder for the PNGs (created if missing)")
    p.add_argument("--jobs", type=int, default=1, metavar="N", help="worker processes (default 1; not with --dask)")
    p.add_argument("--dask", metavar="local:N|tcp://HOST:PORT", help="render on Dask: N local worker processes, or a running scheduler")
    p.add_argument("--shared-output", action="store_true", help="with --dask: workers write into DIR themselves (a folder they all see)")
    p.add_argument("--size", type=size, help="WIDTHxHEIGHT, overrides render.size")
    p.add_argument("--timeout", type=_seconds, default=SCENE_TIMEOUT_S, metavar="S",
                   help=f"seconds one scene may take before its worker is stopped and the scene reported "
                   f"(default {SCENE_TIMEOUT_S:g}; not with --dask)")
    add_force(p)
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")


def check_options(args: argparse.Namespace) -> None:
    """The shared options' values that cannot run together; :class:`Refused`."""
    if args.jobs < 1:
        raise Refused(f"--jobs {args.jobs}: expected at least 1 worker")
    if args.dask is not None:
        try:
            check_address(args.dask)
        except DaskAddressError as exc:
            raise Refused(str(exc)) from None
    elif args.shared_output:
        raise Refused("--shared-output: only with --dask (workers then write into -o DIR themselves)")


def outputs(args: argparse.Namespace, paths: list[Path]) -> list[Folder | Output]:
    """The ``-o DIR`` folder, made before any rendering, and the PNGs written in it."""
    return [Folder(args.output, f"-o {args.output}")] + [
        Output(path, f"-o {args.output}: {path.name}", force=args.force, folder_made=True) for path in paths]


def render(jobs: list[Job], args: argparse.Namespace, plan: Plan) -> list[Outcome] | int:
    """Every job rendered and written through the plan; an exit status where it stopped (Ctrl-C,
    a Dask cluster that cannot be used), with its line on stderr."""
    try:
        return render_jobs(jobs, args, plan.write)
    except DaskAddressError as exc:
        print(exc, file=sys.stderr)
        return EXIT_INVALID
    except Interrupted as exc:
        print(exc, file=sys.stderr)
        return EXIT_INTERRUPTED
