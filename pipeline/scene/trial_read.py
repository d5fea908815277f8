"""A mesh file read first in a forked child, so that a reader that crashes, aborts or hangs on
a corrupt file ends the child and not the render.

VTK's readers (and pymeshlab's OFF reader) trust what a file says: truncated or negative
appended offsets, OBJ ``vt`` and OFF indices past the end and lying zlib headers segfault,
abort (``std::bad_alloc``) or hang inside the reader (measured 2026-12-17, VTK 9.7.2). The
child runs the same reader under an address-space cap and a time limit, then checks the cells
it got (:mod:`~pipeline.scene.cell_checks`); only a file that passes is read in this process.
``fork`` keeps the imports: the trial costs one more read (benchmarks/RESULTS.md, "Mesh-file checks").
"""
from __future__ import annotations

import faulthandler
import os
import resource
import select
import signal
import time
from collections.abc import Callable
from pathlib import Path

from pipeline.files.checks import memory_limit
from pipeline.scene.cell_checks import cells_problem

#: The trial's time limit: a fixed allowance plus time per byte. Measured (2026-12-17, 2 cores):
#: a valid 2M-cell .vtu read at 0.1 s per 10 MB at worst; 30 s + 1 s per 10 MB is ~10x that.
TIME_BASE_S, TIME_PER_BYTE_S = 30.0, 1e-7
#: Exit statuses of the child: read and checked, cells refused, reader raised.
_OK, _REFUSED, _RAISED = 0, 3, 4


class TrialReadError(ValueError):
    """The trial read failed; the message says how (the caller names the file)."""


def trial_read(path: Path, read: Callable[[Path], object]) -> None:
    """Run ``read(path)`` in a forked child and check the dataset it returns; raise
    :class:`TrialReadError` when the child dies, hangs, raises or finds bad cells."""
    limit = TIME_BASE_S + TIME_PER_BYTE_S * os.path.getsize(path)
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: never returns
        os.close(r)
        _child(path, read, w)
    os.close(w)
    try:
        message, timed_out = _collect(r, limit)
    except BaseException:  # e.g. Ctrl-C: leave no child reading on
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
        raise
    finally:
        os.close(r)
    if timed_out:
        os.kill(pid, signal.SIGKILL)
    _, status = os.waitpid(pid, 0)
    if timed_out:
        raise TrialReadError(f"the reader did not finish within {limit:.0f} s (a size or count in the file lies)")
    if os.WIFSIGNALED(status):
        name = signal.Signals(os.WTERMSIG(status)).name
        raise TrialReadError(f"the reader crashed on it ({name}): a size, offset, count or index in the file "
                             "points past its data (truncated or corrupt)")
    code = os.WEXITSTATUS(status)
    if code == _REFUSED:
        raise TrialReadError(message)
    if code == _RAISED:
        raise TrialReadError(f"the reader failed: {message}")
    if code != _OK:
        raise TrialReadError(f"the reader stopped (exit status {code}): the file is corrupt")


def _collect(fd: int, limit: float) -> tuple[str, bool]:
    """What the child writes to ``fd`` until it closes it; True when ``limit`` passed first."""
    chunks, deadline = [], time.monotonic() + limit
    while True:
        left = deadline - time.monotonic()
        if left <= 0 or not select.select([fd], [], [], left)[0]:
            return "", True
        chunk = os.read(fd, 4096)
        if not chunk:
            return b"".join(chunks).decode("utf-8", "replace").strip(), False
        chunks.append(chunk)


def _child(path: Path, read: Callable[[Path], object], fd: int) -> None:
    """Read, check, report on ``fd`` and exit (``os._exit``: no handler of the parent's runs)."""
    code = _RAISED
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)  # a C++ abort message would reach the user's terminal
        faulthandler.disable()  # and so would its dump of a crash (it may hold another descriptor)
        _cap_memory()
        data = read(path)
        problem = cells_problem(data) if data is not None else None
        code = _REFUSED if problem else _OK
        os.write(fd, (problem or "").encode())
    except BaseException as exc:  # noqa: BLE001 - anything the reader raises ends the trial
        try:
            os.write(fd, (str(exc).splitlines() or [type(exc).__name__])[0].encode()[:500])
        except BaseException:  # noqa: BLE001 - the pipe is gone: the exit status alone tells the parent
            pass
    finally:
        os._exit(code)


def _cap_memory() -> None:
    """Cap the child's address space at this process's limit or the machine's memory, so that a
    size that lies ends in a failed allocation, not in swapping."""
    resource.setrlimit(resource.RLIMIT_AS, (memory_limit(), resource.getrlimit(resource.RLIMIT_AS)[1]))
