"""Many scenes: kept window against a fresh plotter, workers, batch against cold processes, Dask, RSS.

    python3 benchmarks/batch_bench.py            # prints Markdown for benchmarks/RESULTS.md

Every number is wall time on this machine, under whatever else runs on it (the load average is
printed with the results); no figure here is asserted by a test.
"""
from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pipeline
from pipeline.batch.pool import outcomes
from pipeline.batch.render_worker import KeptWindow, Task, run_task

SMALL = """\
version: 1
render: {{size: [320, 240], background: white}}
lights: [{{name: key, type: directional, direction: [-1, -1, -1]}}]
objects:
  - source: {{primitive: sphere, radius: 1, resolution: {resolution}}}
    material: {{model: blinn_phong, color: tan, shininess: {shininess}}}
"""
#: A UV sphere of resolution 708 has 999,696 triangles.
LARGE_RESOLUTION = 708


def write_scenes(folder: Path, count: int, resolution: int) -> list[Path]:
    paths = []
    for k in range(count):
        path = folder / f"s{resolution}-{k:03d}.yaml"
        path.write_text(SMALL.format(resolution=resolution, shininess=8 + k % 50))
        paths.append(path)
    return paths


def rss_mib() -> float:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


def kept_vs_fresh(paths: list[Path]) -> tuple[float, float]:
    """Median ms per scene (load excluded) in this warm process: fresh plotter each, kept window."""
    scenes = [pipeline.load(p) for p in paths]
    scenes[0].render()  # the process's first window
    fresh, kept = [], []
    window = KeptWindow()
    window.render(scenes[0], None)
    for scene in scenes[1:]:
        t = time.perf_counter()
        scene.render()
        fresh.append(time.perf_counter() - t)
        t = time.perf_counter()
        window.render(scene, None)
        kept.append(time.perf_counter() - t)
    window.close()
    return 1e3 * statistics.median(fresh), 1e3 * statistics.median(kept)


def rate(paths: list[Path], jobs: int, dask=None) -> tuple[float, float]:
    """Wall seconds for the whole batch (worker start-up included), and the steady-state seconds
    per scene: from the result by which every worker has surely started (the 2·jobs-th) to the last."""
    tasks = [Task(str(p)) for p in paths]
    t = time.perf_counter()
    arrivals = []
    for _, outcome in outcomes(tasks, jobs, dask, isolated=True):
        assert outcome.ok, outcome
        arrivals.append(time.perf_counter())
    first = 2 * jobs - 1
    return arrivals[-1] - t, (arrivals[-1] - arrivals[first]) / (len(arrivals) - 1 - first)


def cold(paths: list[Path], out: Path) -> float:
    """Mean wall seconds of one ``shadepipe render`` process per scene."""
    times = []
    for p in paths:
        t = time.perf_counter()
        subprocess.run([sys.executable, "-m", "pipeline.cli", "render", str(p), "-o", str(out)], check=True,
                       capture_output=True)
        times.append(time.perf_counter() - t)
    return statistics.mean(times)


def batch_cli(paths: list[Path], out: Path) -> float:
    t = time.perf_counter()
    subprocess.run([sys.executable, "-m", "pipeline.cli", "batch", *map(str, paths), "-o", str(out), "-q"], check=True,
                   capture_output=True)
    return time.perf_counter() - t


def main() -> None:
    folder = Path(tempfile.mkdtemp(prefix="shadepipe-bench-"))
    small = write_scenes(folder, 120, 32)
    large = write_scenes(folder, 6, LARGE_RESOLUTION)
    print(f"- Date: {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; `nproc` = {os.cpu_count()}; "
          f"load average at start {os.getloadavg()[0]:.1f}")

    print("\n### Kept window against a fresh Plotter per scene (same warm process, load excluded)\n")
    print("| scene | fresh Plotter ms | kept window ms |\n|---|---|---|")
    for name, paths in (("small (sphere 32, 320×240)", small[:15]), ("1M triangles", large[:4])):
        f, k = kept_vs_fresh(paths)
        print(f"| {name} | {f:.0f} | {k:.0f} |")

    print("\n### Scenes per second against local workers (start-up included)\n")
    print("| scenes | workers | wall s | scenes/s | steady scenes/s |\n|---|---|---|---|---|")
    for name, paths in (("120 small", small), ("6 × 1M triangles", large)):
        for jobs in (1, 2):
            wall, steady = rate(paths, jobs)
            print(f"| {name} | {jobs} | {wall:.2f} | {len(paths) / wall:.2f} | {1 / steady:.2f} |")

    print("\n### Batch against a cold process per scene (CLI, 1 worker)\n")
    c = cold(small[:5], folder / "cold.png")
    b = batch_cli(small[:20], folder / "out")
    print(f"| cold `shadepipe render` per scene | `shadepipe batch` of 20, per scene | ratio |\n|---|---|---|\n"
          f"| {c:.2f} s | {b / 20:.2f} s | {b / 20 / c:.2f} |")

    print("\n### Dask against local processes (120 small scenes)\n")
    from distributed import Client, LocalCluster

    print("| workers | local: wall s (start-up included) | local: steady ms/scene | Dask: cluster start s "
          "| Dask: first run s | Dask: second run s | Dask: steady ms/scene |\n|---|---|---|---|---|---|---|")
    for n in (1, 2):
        local, local_steady = rate(small, n)
        t = time.perf_counter()
        with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
                Client(cluster) as client:
            start = time.perf_counter() - t
            first, _ = rate(small, n, client)
            second, dask_steady = rate(small, n, client)
        print(f"| {n} | {local:.2f} | {1e3 * local_steady:.0f} | {start:.2f} | {first:.2f} | {second:.2f} "
              f"| {1e3 * dask_steady:.0f} |")

    print("\n### RSS of a fresh process over 500 scenes (kept window, run_task; blinn_phong spheres, "
          "gooch cylinders with edges, lambert cubes in turn)\n")
    mixed = []
    for k, (source, material) in enumerate((("{primitive: sphere, resolution: 32}", "{model: blinn_phong, shininess: 16}"),
                                            ("{primitive: cylinder, resolution: 32}", "{model: gooch}"),
                                            ("{primitive: cube}", "{model: lambert}"))):
        mixed.append(folder / f"mixed-{k}.yaml")
        mixed[-1].write_text(SMALL.splitlines()[0] + "\nrender: {size: [320, 240]}\nobjects:\n"
                             f"  - {{source: {source}, material: {material}}}\n")
    subprocess.run([sys.executable, __file__, "rss", *map(str, mixed)], check=True)
    print(f"\n- Load average at end {os.getloadavg()[0]:.1f}")


def rss_table(paths: list[str], count: int = 500) -> None:
    samples = []
    for k in range(count):
        outcome = run_task(Task(paths[k % len(paths)]))
        assert outcome.ok, outcome
        if k % 50 == 0 or k == count - 1:
            samples.append((k + 1, rss_mib()))
    print("| scenes | " + " | ".join(str(k) for k, _ in samples) + " |")
    print("|---|" + "---|" * len(samples))
    print("| RSS MiB | " + " | ".join(f"{r:.0f}" for _, r in samples) + " |", flush=True)


if __name__ == "__main__":
    rss_table(sys.argv[2:]) if sys.argv[1:2] == ["rss"] else main()
