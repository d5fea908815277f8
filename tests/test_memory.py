"""Memory stays flat over many in-process renders (issue 10). 500 renders are in
``benchmarks/memory_bench.py`` (RESULTS.md: +2.2 MiB); here 100 keep the suite short."""
import os

import pipeline

SCENE = {"render": {"size": [64, 48]}, "objects": [{"source": {"primitive": "sphere", "resolution": 24}}]}
#: A plotter left open costs about 7 MiB (measured), so this bound catches one leaked per
#: render many times over, while the ~5 KB per render measured today passes.
MAX_GROWTH_MIB = 5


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
