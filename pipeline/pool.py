"""Rendering many scenes: in this process, in local worker processes, or on Dask (SPEC §5).

Every worker is long-lived and renders its tasks one after another in its kept window
(:mod:`pipeline.render_worker`). Results come back as they finish, tagged with their index.
"""
from __future__ import annotations

import multiprocessing as mp
import signal
import threading
from collections import deque
from contextlib import contextmanager
from multiprocessing.connection import Connection, wait
from typing import Iterable, Iterator

import numpy as np

from pipeline.errors import PipelineError
from pipeline.render_worker import Outcome, RenderError, Spec, Task, run_task


def outcomes(tasks: list[Task], jobs: int = 1, dask=None, isolated: bool = False) -> Iterator[tuple[int, Outcome]]:
    """``(index, outcome)`` for every task as it finishes: on ``dask`` (``"local:N"``,
    ``"tcp://HOST:PORT"`` or a ``distributed.Client``), else in ``jobs`` worker processes,
    else (``jobs=1``, not ``isolated``) here, in order. ``isolated``: worker processes even for
    one job, so a crash fails one scene, not the caller."""
    if dask is not None:
        from pipeline.dask_pool import dask_outcomes

        yield from dask_outcomes(tasks, dask)
    elif isolated or (jobs > 1 and len(tasks) > 1):
        yield from local_outcomes(tasks, jobs)
    else:
        for index, task in enumerate(tasks):
            yield index, run_task(task)


def render_many(specs: Iterable[Spec], jobs: int = 1, dask=None,
                size: tuple[int, int] | None = None) -> Iterator[tuple[Spec, np.ndarray | Exception]]:
    """Render pipeline files, mappings or sweep variants; yield ``(spec, image)`` as each finishes,
    or ``(spec, error)``: a :class:`PipelineError` for invalid input, a :class:`RenderError` otherwise."""
    specs = list(specs)
    for index, outcome in outcomes([Task(spec, size, encode=False) for spec in specs], jobs, dask):
        yield specs[index], result(outcome)


def result(outcome: Outcome) -> np.ndarray | Exception:
    if outcome.problems:
        return PipelineError(list(outcome.problems))
    if outcome.error is not None:
        return RenderError(outcome.error)
    return outcome.image


def _serve(conn: Connection) -> None:
    """A worker process: render tasks until told to stop (``None``) or the parent goes away.
    It ignores Ctrl-C (see :func:`_sigint_ignored`): the parent handles it and stops the workers."""
    while True:
        try:
            item = conn.recv()
        except EOFError:
            return
        if item is None:
            return
        index, task = item
        conn.send((index, run_task(task)))


def local_outcomes(tasks: list[Task], jobs: int) -> Iterator[tuple[int, Outcome]]:
    """Tasks on ``jobs`` spawned worker processes, one task at a time each. A worker that dies
    (a crash in a reader or the driver) fails only the task it held and is replaced."""
    ctx = mp.get_context("spawn")  # no GL or VTK state inherited from this process
    pending = deque(enumerate(tasks))
    busy: dict[Connection, tuple[mp.Process, int]] = {}

    def start_next(conn: Connection | None = None, process: mp.Process | None = None) -> None:
        if not pending:
            return
        if conn is None:
            conn, child = ctx.Pipe()
            process = ctx.Process(target=_serve, args=(child,), daemon=True, name="shadepipe-worker")
            with _sigint_ignored():  # inherited from the start, so Ctrl-C during its imports prints nothing
                process.start()
            child.close()
        index, task = pending.popleft()
        conn.send((index, task))
        busy[conn] = (process, index)

    try:
        for _ in range(min(jobs, len(tasks))):
            start_next()
        while busy:
            for conn in wait(list(busy)):
                process, index = busy.pop(conn)
                try:
                    done, outcome = conn.recv()
                except (EOFError, OSError):
                    process.join()
                    conn.close()
                    code = process.exitcode
                    how = f"signal {-code}" if code is not None and code < 0 else f"exit status {code}"
                    yield index, Outcome(error=f"the worker process died ({how}) rendering this scene")
                    start_next()
                    continue
                yield done, outcome
                if pending:
                    start_next(conn, process)
                else:
                    _stop(conn, process)
    finally:
        for conn, (process, _) in busy.items():
            process.terminate()
            _stop(conn, process)


@contextmanager
def _sigint_ignored() -> Iterator[None]:
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def _stop(conn: Connection, process: mp.Process) -> None:
    try:
        conn.send(None)
    except OSError:
        pass
    conn.close()
    process.join(timeout=10)
    if process.is_alive():
        process.kill()
        process.join()
