"""Rendering on Dask distributed: a ``LocalCluster`` of worker processes, or a running scheduler.

Tasks are :func:`pipeline.batch.render_worker.run_task` calls; each Dask worker process imports
shadepipe once and keeps its window and shader cache across the tasks it runs. Workers need
shadepipe installed, and input files at the same paths (a shared file system), since a task
carries the file's path, not its contents.
"""
from __future__ import annotations

import re
from typing import Iterator

from pipeline.batch.render_worker import Outcome, Task, run_task

_LOCAL = re.compile(r"local:([1-9]\d*)")


class DaskAddressError(ValueError):
    """A ``--dask`` value that names no cluster we can use; the message says why."""


def check_address(text: str) -> str:
    """``local:N`` or ``tcp://HOST:PORT``, else :class:`DaskAddressError` (``tls://`` needs
    certificates shadepipe has no options for)."""
    if _LOCAL.fullmatch(text) or re.fullmatch(r"tcp://[^\s/:]+:\d+", text):
        return text
    if text.startswith("tls://"):
        raise DaskAddressError(f"--dask {text}: tls:// needs TLS certificates, which shadepipe takes no options for; "
                               "use tcp://HOST:PORT (e.g. through an SSH tunnel)")
    raise DaskAddressError(f"--dask {text}: expected local:N (N worker processes here) or tcp://HOST:PORT (a running scheduler)")


def connect(address):
    """A ``distributed.Client``: on a new ``LocalCluster`` for ``local:N``, else joined to the scheduler."""
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise DaskAddressError(f"--dask {address}: Dask is not installed; pip install 'shadepipe[dask]'") from None
    m = _LOCAL.fullmatch(address)
    if m:
        cluster = LocalCluster(n_workers=int(m[1]), threads_per_worker=1, processes=True, dashboard_address=None)
        return Client(cluster)
    try:
        return Client(address, timeout="10s")
    except OSError as exc:
        raise DaskAddressError(f"--dask {address}: cannot reach the scheduler: {exc}") from None


def dask_outcomes(tasks: list[Task], dask) -> Iterator[tuple[int, Outcome]]:
    """``(index, outcome)`` as Dask finishes each task; ``dask`` is an address or a ``Client``."""
    from distributed import as_completed

    own = isinstance(dask, str)
    client = connect(check_address(dask)) if own else dask
    try:
        futures = {client.submit(run_task, task, pure=False): index for index, task in enumerate(tasks)}
        for future in as_completed(futures):
            try:
                outcome = future.result()
            except Exception as exc:  # the worker died (KilledWorker) or the task could not run
                outcome = Outcome(error=f"Dask could not run this scene: {type(exc).__name__}: {exc}")
            yield futures[future], outcome
    finally:
        if own:
            cluster = client.cluster
            client.close()
            if cluster is not None:
                cluster.close()
