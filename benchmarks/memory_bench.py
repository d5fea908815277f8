"""Resident memory over many in-process renders: it must stay flat.

Renders one small scene ``--renders`` times after a warm-up, loading it afresh every
``--reload`` renders as a long-running PyVista user would, and prints the resident set
size at intervals as a Markdown table for ``benchmarks/RESULTS.md``.

    python benchmarks/memory_bench.py [--renders 500] [--reload 10]
"""
from __future__ import annotations

import argparse
import os
import platform
import time
from datetime import date

import pipeline

SCENE = {
    "render": {"size": [160, 120]},
    "lights": [{"type": "directional", "direction": [-1, -1, -1]}, {"type": "point", "position": [2, 2, 3]}],
    "objects": [{"source": {"primitive": "sphere", "resolution": 48}, "material": {"model": "blinn_phong", "color": "tan"}}],
}
WARM_UP = 20


def rss_mib() -> float:
    """Resident set size of this process now, MiB."""
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--renders", type=int, default=500)
    parser.add_argument("--reload", type=int, default=10, help="load the scene afresh every N renders")
    args = parser.parse_args()
    scene = pipeline.load(SCENE)
    for _ in range(WARM_UP):
        scene.render()
    start, base = time.perf_counter(), rss_mib()
    print(f"- Machine: `nproc` = {os.cpu_count()}, {platform.processor() or platform.machine()}; Python {platform.python_version()}")
    print(f"- Date: {date.today()}; {args.renders} renders of 160×120 after {WARM_UP} warm-up renders, "
          f"the scene loaded afresh every {args.reload}\n")
    print("| renders | RSS MiB | growth since warm-up MiB |\n|---|---|---|")
    for i in range(1, args.renders + 1):
        if i % args.reload == 0:
            scene = pipeline.load(SCENE)
        scene.render()
        if i % (args.renders // 5) == 0:
            print(f"| {i} | {rss_mib():.1f} | {rss_mib() - base:+.1f} |")
    print(f"\n{(time.perf_counter() - start) / args.renders * 1e3:.0f} ms per render")


if __name__ == "__main__":
    main()
