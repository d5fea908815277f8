"""Rendering many scenes: in this process, in local worker processes, or on Dask (docs/python.md).

Every worker is long-lived and renders its tasks one after another in its kept window
(:mod:`pipeline.batch.render_worker`). Results come back as they finish, tagged with their index.
"""
from __future__ import annotations

import os
import subprocess
import sys
import time
from collections import deque
from multiprocessing.connection import Connection, wait
from typing import Iterable, Iterator

import numpy as np

from pipeline.batch.render_worker import Outcome, RenderError, Spec, Task, run_task
from pipeline.errors import PipelineError, Problem


def outcomes(tasks: list[Task], jobs: int = 1, dask=None, isolated: bool = False,
             timeout: float | None = None) -> Iterator[tuple[int, Outcome]]:
    """``(index, outcome)`` for every task as it finishes: on ``dask`` (``"local:N"``,
    ``"tcp://HOST:PORT"`` or a ``distributed.Client``), else in ``jobs`` worker processes,
    else (``jobs=1``, not ``isolated``) here, in order. ``isolated``: worker processes even for
    one job, so a crash fails one scene, not the caller. ``timeout``: seconds a worker process
    may spend on one scene before it is killed and the scene reported (worker processes only)."""
    if dask is not None:
        from pipeline.batch.dask_pool import dask_outcomes

        yield from dask_outcomes(tasks, dask)
    elif isolated or (jobs > 1 and len(tasks) > 1):
        yield from local_outcomes(tasks, jobs, timeout)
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


def serve(read_fd: int, write_fd: int) -> None:
    """A worker process: render the tasks read from ``read_fd`` until told to stop (``None``) or
    the parent goes away, writing each outcome to ``write_fd``."""
    inbox, outbox = Connection(read_fd, writable=False), Connection(write_fd, readable=False)
    while True:
        try:
            item = inbox.recv()
        except EOFError:
            return
        if item is None:
            return
        index, task = item
        try:
            outbox.send(("started", index))  # the scene's clock starts now, after this process's imports
        except BrokenPipeError:
            return
        outcome = run_task(task)
        try:
            outbox.send((index, outcome))
        except BrokenPipeError:  # the parent went away (interrupted) while this one rendered
            return


class _Worker:
    """A fresh Python running :func:`serve`, fed one task at a time over a pair of pipes.

    Started as ``python -c`` rather than by multiprocessing, so it never re-imports the
    caller's main script, and inherits no GL or VTK state. It imports what this process
    imports (its ``sys.path``), and runs in its own session: a terminal's Ctrl-C reaches only
    this process, which stops the workers.
    """

    def __init__(self) -> None:
        task_r, task_w = os.pipe()
        done_r, done_w = os.pipe()
        code = f"from pipeline.batch.pool import serve; serve({task_r}, {done_w})"
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
        self.process = subprocess.Popen([sys.executable, "-c", code], pass_fds=(task_r, done_w), env=env,
                                        stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, start_new_session=True)
        os.close(task_r)
        os.close(done_w)
        self.tasks = Connection(task_w, readable=False)
        self.done = Connection(done_r, writable=False)
        self.index = -1
        self.deadline = float("inf")

    def give(self, index: int, task: Task) -> None:
        self.index = index
        self.deadline = float("inf")  # until the worker says it started
        self.tasks.send((index, task))

    def died(self) -> str:
        code = self.process.wait()
        self.close()
        return f"signal {-code}" if code < 0 else f"exit status {code}"

    def stop(self, kill: bool = False) -> None:
        if kill:
            self.process.kill()
        try:
            self.tasks.send(None)
        except OSError:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        self.close()

    def close(self) -> None:
        self.tasks.close()
        self.done.close()


def _timed_out(task: Task, timeout: float) -> Problem:
    """The one line of a scene stopped at the time limit."""
    spec = task.spec
    source = str(spec) if isinstance(spec, (str, os.PathLike)) else getattr(spec, "source", "<dict>")
    name = f" (variant {spec.name})" if hasattr(spec, "name") and not isinstance(spec, (str, os.PathLike)) else ""
    return Problem(source, "", f"stopped after {timeout:g} s{name}, the time limit of one scene (--timeout)")


def local_outcomes(tasks: list[Task], jobs: int, timeout: float | None = None) -> Iterator[tuple[int, Outcome]]:
    """Tasks on ``jobs`` worker processes, one task at a time each. A worker that dies (a crash
    in a reader or the driver) or spends more than ``timeout`` seconds on one scene fails only
    the task it held and is replaced."""
    pending = deque(enumerate(tasks))
    busy: dict[Connection, _Worker] = {}

    def give_next(worker: _Worker | None = None) -> None:
        if pending:
            worker = worker or _Worker()
            worker.give(*pending.popleft())
            busy[worker.done] = worker
        elif worker is not None:
            worker.stop()

    try:
        for _ in range(min(jobs, len(tasks))):
            give_next()
        while busy:
            now = time.monotonic()
            first = min(w.deadline for w in busy.values())
            ready = wait(list(busy), timeout=None if first == float("inf") else max(first - now, 0.0))
            for worker in [w for w in busy.values() if w.deadline <= time.monotonic()] if not ready else []:
                del busy[worker.done]
                worker.stop(kill=True)
                yield worker.index, Outcome(problems=(_timed_out(tasks[worker.index], timeout),), seconds=timeout)
                give_next()
            for conn in ready:
                worker = busy.pop(conn)
                try:
                    index, outcome = conn.recv()
                except (EOFError, OSError):
                    yield worker.index, Outcome(error=f"the worker process died ({worker.died()}) rendering this scene")
                    give_next()
                    continue
                if index == "started":
                    worker.deadline = time.monotonic() + timeout if timeout else float("inf")
                    busy[conn] = worker
                    continue
                yield index, outcome
                give_next(worker)
    finally:
        for worker in busy.values():
            worker.stop(kill=True)
