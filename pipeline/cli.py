"""The ``shadepipe`` command: one subcommand per verb, each below with its options.

Exit status: 0 ok, 2 invalid input (one line per problem: file, field path, what was
expected), 1 internal error, 130 interrupted.
"""
from __future__ import annotations

import argparse
import errno
import gc
import os
import signal
import sys
import threading
import warnings

from pipeline.errors import EXIT_INTERNAL, EXIT_INTERRUPTED, EXIT_INVALID, FileWarning
from pipeline.verbs import VERBS
from pipeline.verbs.planned import Refused, prepare


def parser() -> argparse.ArgumentParser:
    """The command line: one subcommand per verb of :data:`~pipeline.verbs.VERBS` (docs/cli.md is written from its help)."""
    p = argparse.ArgumentParser(prog="shadepipe", description="Render pipeline files with classic local illumination.")
    sub = p.add_subparsers(dest="command", required=True)
    for name, verb in VERBS.items():
        verb.add_arguments(sub.add_parser(name, help=verb.HELP, description=verb.DESCRIPTION))
    return p


def _dispatch(args: argparse.Namespace) -> int:
    """The verb's plan, every output it names checked (and its folders made), then its run."""
    verb = VERBS[args.command]
    try:
        plan = verb.plan(args)
    except Refused as exc:
        print(exc, file=sys.stderr)
        return EXIT_INVALID
    problem = prepare(plan)
    if problem:
        print(problem, file=sys.stderr)
        return EXIT_INVALID
    try:
        return verb.run(args, plan)
    except KeyboardInterrupt:
        removed = plan.remove_created()
        print("interrupted; " + (f"the {removed} new file(s) it had written removed" if removed else "nothing written"),
              file=sys.stderr)
        return EXIT_INTERRUPTED


def _stdout_gone() -> None:
    """Point the process's stdout at /dev/null, so that nothing fails again as Python exits."""
    if sys.stdout is sys.__stdout__ and sys.stdout is not None:
        try:
            null = os.open(os.devnull, os.O_WRONLY)
            os.dup2(null, sys.stdout.fileno())
            os.close(null)
        except (OSError, ValueError):
            pass


def _interrupt(signum, frame) -> None:
    raise KeyboardInterrupt


def _show_warning(message, category, filename, lineno, file=None, line=None, show=warnings.showwarning) -> None:
    """A :class:`FileWarning` as its one located line on stderr; other warnings as Python shows them."""
    if issubclass(category, FileWarning):
        print(message, file=sys.stderr)
    else:
        show(message, category, filename, lineno, file, line)


def main(argv: list[str] | None = None) -> int:
    """Run one command; its exit status. ``argv`` None means the process's own arguments (then
    SIGTERM interrupts as SIGINT does: temporary files and new outputs are removed)."""
    args = parser().parse_args(argv)
    import pipeline  # sets up the off-screen window before VTK loads

    if argv is None and threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, _interrupt)
    warnings.showwarning = _show_warning

    try:
        status = _dispatch(args)
        if sys.stdout is not None:
            sys.stdout.flush()  # a full or closed stdout fails here, not at exit
        return status
    except OSError as exc:
        if exc.filename is not None or exc.errno not in (errno.EPIPE, errno.ENOSPC, errno.EIO, errno.EFBIG, errno.EDQUOT):
            raise
        _stdout_gone()
        if exc.errno != errno.EPIPE:  # a closed pipe (`| head -c1`) is what the reader wanted: quietly
            print(f"stdout: cannot write: {exc.strerror}", file=sys.stderr)
        return EXIT_INVALID
    except pipeline.PipelineError as exc:
        for problem in exc.problems:
            print(problem, file=sys.stderr)
        return EXIT_INVALID
    except pipeline.ShaderCompileError as exc:
        print(f"internal error: {exc}", file=sys.stderr)
        return EXIT_INTERNAL
    except KeyboardInterrupt:
        print("interrupted; nothing written", file=sys.stderr)
        return EXIT_INTERRUPTED
    finally:
        if argv is None:
            # Run as the command, the process ends next. Interpreter shutdown would otherwise
            # spend ~0.2 s in garbage collections walking every object the imports made
            # (VTK, PyVista, matplotlib, pydantic); frozen objects are skipped. Nothing of
            # ours is left to finalise: the image is written and closed.
            gc.freeze()


if __name__ == "__main__":
    sys.exit(main())
