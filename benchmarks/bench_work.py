"""Scene work and decimate's cost: the measurements behind ``pipeline.config.work``'s and
``filters.decimate``'s constants, and how long the largest scenes they accept take.

Run ``python benchmarks/bench_work.py``; it prints the ``## Scene work and decimate`` section of
``benchmarks/RESULTS.md`` as Markdown. ``--quick`` decimates small meshes only.
"""
from __future__ import annotations

import argparse
import datetime
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pymeshlab  # noqa: F401  (imported before timing: decimate imports it on first use)
import pyvista as pv

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
import filters  # noqa: E402
from filters.decimate import MAX_SECONDS, decimate_seconds  # noqa: E402
from pipeline.config.work import MAX_SCENE_SECONDS, object_seconds  # noqa: E402
from pipeline.config import load_config  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def decimate_rows(cases: list[tuple[int, int]]) -> list[tuple[int, int, float, float]]:
    """(faces in, target, measured s, estimated s) for a sphere of each resolution decimated to its target."""
    rows = []
    for resolution, target in cases:
        sphere = pv.Sphere(theta_resolution=resolution, phi_resolution=resolution)
        start = time.perf_counter()
        filters.decimate(sphere, target)
        rows.append((sphere.n_cells, target, time.perf_counter() - start, decimate_seconds(sphere.n_cells, target)))
    return rows


def cli_seconds(text: str) -> float:
    """Wall seconds of ``shadepipe render`` of a pipeline file's ``text`` (a 40x30 frame), start-up included."""
    with tempfile.TemporaryDirectory() as folder:
        (Path(folder) / "s.yaml").write_text(text)
        start = time.perf_counter()
        subprocess.run([sys.executable, "-m", "pipeline.cli", "render", "s.yaml", "-o", "s.png"], cwd=folder, check=True,
                       capture_output=True, env={**os.environ, "PYTHONPATH": str(ROOT)})
        return time.perf_counter() - start


def largest_scenes() -> list[tuple[str, float, float]]:
    """(scene, estimated s, measured s) of the largest scenes of each kind the bound accepts."""
    head = "render: {size: [40, 30]}\nobjects:\n"
    big = "{source: {primitive: sphere, resolution: 2048}}"
    one = load_config({"objects": [{"source": {"primitive": "sphere", "resolution": 2048}}]}).config.objects[0]
    n_big = int(MAX_SCENE_SECONDS // object_seconds(one, one.source.mesh_size()))
    scenes = {
        f"{n_big} spheres of resolution 2048": head + f"  - &o {big}\n" + "  - *o\n" * (n_big - 1),
        "3000 spheres of resolution 8": head + "".join(f"  - {{source: {{primitive: sphere, resolution: 8}}, "
                                                        f"transform: {{translate: [{i % 60}, {i // 60}, 0]}}}}\n" for i in range(3000)),
    }
    rows = []
    for name, text in scenes.items():
        import yaml

        cfg = load_config(yaml.safe_load(text)).config
        estimate = sum(object_seconds(o, o.source.mesh_size()) for o in cfg.objects)
        rows.append((name, estimate, cli_seconds(text)))
    return rows


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    cases = [(64, 500), (128, 1000)] if args.quick else [(128, 1000), (256, 1000), (256, 100_000), (360, 1000)]
    cpu = next((line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name")), platform.processor())
    print("## Scene work and decimate\n")
    print(f"{datetime.date.today()}, `nproc` {os.cpu_count()}, {cpu}, Python {platform.python_version()}.\n")
    print(f"Decimate (sphere, welded, quadric edge collapse); the bound is {MAX_SECONDS:g} s estimated:\n")
    print("| faces in | target | measured s | estimated s |\n|---:|---:|---:|---:|")
    for n, target, measured, estimate in decimate_rows(cases):
        print(f"| {n} | {target} | {measured:.2f} | {estimate:.2f} |")
    if args.quick:
        return
    print(f"\nThe largest scenes the {MAX_SCENE_SECONDS:g} s bound accepts, `shadepipe render` at 40x30, start-up included:\n")
    print("| scene | estimated s | measured s |\n|---|---:|---:|")
    for name, estimate, measured in largest_scenes():
        print(f"| {name} | {estimate:.1f} | {measured:.1f} |")


if __name__ == "__main__":
    main()
