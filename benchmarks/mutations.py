"""The mutation campaign: apply each small deliberate mistake of ``benchmarks/mistakes/`` to a
scratch copy of the tree, one at a time, run the tests that cover the mutated file
(``COVERAGE``, with ``pytest -x``) and report which test kills it, or that it survived.

Every listed mutation must be killed: a survivor means a formula, guard or check that no test
would miss. The copy holds the files git tracks (and untracked ones it does not ignore), as they
are in the working tree; bytecode is never written, so a restored file is never shadowed by a
mutant's cache.

Run from the repository root:
``python3 benchmarks/mutations.py`` (all; about 15-40 s a mutation on 2 cores),
``--match TEXT`` (names containing TEXT), ``--slice auto`` (today's rotating share, as CI runs it:
about :data:`SLICE_SIZE` mutations, a different share each day), ``--slice K/N`` (share K of N;
a share leaves out the known survivors, ``benchmarks.mistakes.KNOWN_SURVIVORS``),
``--json FILE`` (the results, for RESULTS.md), ``--jobs N`` (N at once, each in its own copy),
``--again FILE`` (only what an earlier run's ``--json FILE`` left alive).
"""
from __future__ import annotations

import argparse
import datetime
import json
import math
import os
import queue
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.mistakes import KNOWN_SURVIVORS, Mutation, all_mutations, coverage  # noqa: E402

#: Mutations in CI's rotating share (a few minutes on 2 cores).
SLICE_SIZE = 6
#: Seconds one mutation's tests may run by default; past it the outcome is ``timeout`` (a hang,
#: or tests too slow to tell: neither killed nor survived).
TIMEOUT = 900


def scratch_copy(dest: Path) -> None:
    """The tree's files (tracked, and untracked but not ignored) copied to ``dest``."""
    listed = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                            check=True, capture_output=True).stdout.decode().split("\0")
    for name in filter(None, listed):
        source = ROOT / name
        if source.is_file():
            target = dest / name
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, target)


def run_one(tree: Path, m: Mutation, tests: list[str], timeout: float = TIMEOUT) -> tuple[str, str]:
    """(``killed``, the first failing test), (``survived``, pytest's last line) or (``timeout``, ...);
    the file restored."""
    target = tree / m.path
    original = target.read_text()
    if original.count(m.old) != 1:
        return "stale", f"old text found {original.count(m.old)} times"
    target.write_text(original.replace(m.old, m.new))
    env = dict(os.environ, PYTHONPATH=str(tree), PYTHONDONTWRITEBYTECODE="1")
    try:
        result = subprocess.run([sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:randomly", *tests], cwd=tree,
                                env=env, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return "timeout", f"no result in {timeout:.0f} s"
    finally:
        target.write_text(original)
    failed = [line.split(" - ")[0].split(" ", 1)[1] for line in result.stdout.splitlines()
              if line.startswith(("FAILED ", "ERROR "))]
    if failed or result.returncode not in (0, 5):
        return "killed", failed[0] if failed else f"pytest exit {result.returncode}"
    lines = result.stdout.strip().splitlines()
    return "survived", lines[-1] if lines else ""


def chosen(mutations: list[Mutation], match: str, share: str | None) -> list[Mutation]:
    """The mutations named with ``match``; of a ``share``, the known survivors left out."""
    picked = [m for m in mutations if match in m.name]
    if share is None:
        return picked
    picked = [m for m in picked if m.name not in KNOWN_SURVIVORS]
    if share == "auto":
        n = max(1, math.ceil(len(picked) / SLICE_SIZE))
        k = datetime.date.today().toordinal() % n
    else:
        k, n = (int(x) for x in share.split("/"))
    return picked[k::n]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--match", default="", help="only the mutations whose name contains this")
    parser.add_argument("--slice", dest="share", help="auto (today's share, as CI) or K/N")
    parser.add_argument("--json", type=Path, help="write the results here")
    parser.add_argument("--jobs", type=int, default=1, help="mutations tried at once, each in its own copy")
    parser.add_argument("--timeout", type=float, default=TIMEOUT, help="seconds a mutation's tests may run")
    parser.add_argument("--again", type=Path, help="only the mutations a --json FILE of an earlier run did not kill")
    args = parser.parse_args()
    tests_of = coverage()
    picked = chosen(all_mutations(), args.match, args.share)
    if args.again:
        alive = {row["name"] for row in json.loads(args.again.read_text())["rows"] if row["outcome"] != "killed"}
        picked = [m for m in picked if m.name in alive]
    start = time.monotonic()
    print("| mutation | file | result | killed by |\n|---|---|---|---|", flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        trees = queue.Queue()
        for j in range(args.jobs):  # one scratch copy a worker
            scratch_copy(Path(tmp) / str(j))
            trees.put(Path(tmp) / str(j))

        lock, done = threading.Lock(), []

        def attempt(m: Mutation) -> dict:
            tree = trees.get()
            try:
                t0 = time.monotonic()
                outcome, detail = run_one(tree, m, tests_of[m.path], args.timeout)
            finally:
                trees.put(tree)
            row = {"name": m.name, "path": m.path, "outcome": outcome, "detail": detail,
                   "seconds": round(time.monotonic() - t0, 1)}
            with lock:
                print(f"| {m.name} | {m.path} | {outcome} | {detail} |", flush=True)
                done.append(row)
                if args.json:  # as it goes: a stopped campaign keeps what it found
                    args.json.write_text(json.dumps({"date": datetime.date.today().isoformat(), "rows": done}, indent=1))
            return row

        with ThreadPoolExecutor(args.jobs) as pool:
            rows = list(pool.map(attempt, picked))
    killed = sum(r["outcome"] == "killed" for r in rows)
    total = time.monotonic() - start
    print(f"\n{killed} of {len(rows)} killed in {total:.0f} s", flush=True)
    if args.json:
        args.json.write_text(json.dumps({"date": datetime.date.today().isoformat(), "seconds": round(total),
                                         "rows": rows}, indent=1))
    return 0 if killed == len(rows) else 1


if __name__ == "__main__":
    sys.exit(main())
