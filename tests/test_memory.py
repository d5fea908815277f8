"""Memory stays flat over many in-process renders. 500 renders are in
``benchmarks/memory_bench.py`` (RESULTS.md: +2.2 MiB); here 100 keep the suite short."""
import os

import pipeline

SCENE = {"render": {"size": [64, 48]}, "objects": [{"source": {"primitive": "sphere", "resolution": 24}}]}
#: A plotter left open costs about 7 MiB (measured), so one leaked per render grows 700 MiB
#: here. Measured 2026-12-17: ~5 KB per render (0.5 MiB over the 100), and in about one run
#: of three a single step of 7 MiB early on, then flat (the allocator taking a new pool; the
#: tree before that day's changes does the same). 20 MiB passes both and still catches a
#: plotter leaked every third render.
MAX_GROWTH_MIB = 20


def rss_mib() -> float:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def test_memory_is_flat_over_renders():
    scene = pipeline.load(SCENE)
    for _ in range(20):  # caches, shader programs, the allocator's pools
        scene.render()
    base = rss_mib()
    for i in range(100):
        if i % 10 == 0:
            scene = pipeline.load(SCENE)
        scene.render()
    assert rss_mib() - base < MAX_GROWTH_MIB
