"""Error against time for flat / Gouraud / Phong, tessellation and light count.

For each case the frame time of shadepipe's composed shader is measured beside VTK's own
built-in Phong lighting of the same mesh in the same run (the ratio is what to compare
across machines), and the error of the image against the float64 ray-cast of the exact
sphere is reported in CIEDE2000 (mean and 99th percentile over interior pixels).

    python benchmarks/shading_bench.py [--size 800x600] [--frames 30]

Prints a Markdown table for ``benchmarks/RESULTS.md``.
"""
from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time
from datetime import date

import numpy as np

import pipeline  # noqa: F401  (selects the off-screen window first)
import pyvista as pv
from scipy import ndimage
from vtkmodules.vtkRenderingCore import vtkLight

from pipeline.reference import delta_e, render_reference

TESSELLATIONS = (8, 16, 32, 64, 128, 256)
INTERPOLATIONS = ("flat", "gouraud", "phong")
LIGHT_COUNTS = (1, 4, 16)
MATERIAL = {"model": "blinn_phong", "color": "tan", "ambient": 1.0, "specular": 0.6, "shininess": 40}


def lights(count: int) -> list[dict]:
    angles = np.linspace(0, 2 * np.pi, count, endpoint=False)
    return [{"type": "directional", "direction": [float(-np.cos(a)), float(-np.sin(a)), -1.5], "intensity": 1.0 / count}
            for a in angles]


def scene_dict(resolution: int, interpolation: str, n_lights: int, size) -> dict:
    return {
        "render": {"size": list(size), "background": "black"},
        "camera": {"position": [0, 0, 4], "focal_point": [0, 0, 0]},
        "ambient": {"intensity": 0.1},
        "lights": lights(n_lights),
        "objects": [{"source": {"primitive": "sphere", "radius": 1, "resolution": resolution},
                     "interpolation": interpolation, "material": MATERIAL}],
    }


def frame_time(pl: pv.Plotter, frames: int) -> float:
    """Median seconds per frame while the camera orbits (each frame really re-renders)."""
    pl.ren_win.Render()
    times = []
    for _ in range(frames):
        pl.camera.Azimuth(360.0 / frames)
        t = time.perf_counter()
        pl.ren_win.Render()
        pl.ren_win.WaitForCompletion()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def vtk_peer(mesh: pv.PolyData, n_lights: int, size) -> pv.Plotter:
    """The same mesh under VTK's built-in per-fragment Phong with the same number of lights."""
    pl = pv.Plotter(off_screen=True, window_size=size, lighting=None)
    pl.ren_win.SetMultiSamples(0)
    pl.add_mesh(mesh, color="tan", smooth_shading=True, specular=0.6, specular_power=40, ambient=0.1)
    for d in lights(n_lights):
        light = vtkLight()
        light.SetLightTypeToSceneLight()
        light.SetPosition(*(-np.asarray(d["direction"])))
        light.SetFocalPoint(0, 0, 0)
        light.SetIntensity(d["intensity"])
        pl.renderer.AddLight(light)
    pl.camera_position = [(0, 0, 4), (0, 0, 0), (0, 1, 0)]
    return pl


def measure(resolution, interpolation, n_lights, size, frames, reference):
    scene = pipeline.load(scene_dict(resolution, interpolation, n_lights, size))
    image = scene.render()
    mask = ndimage.binary_erosion(reference.object_index >= 0, iterations=2) & np.any(image != 0, axis=2)
    de = delta_e(image, reference.pixels)[mask]
    pl = scene.plotter()
    ours = frame_time(pl, frames)
    pl.close()
    peer = vtk_peer(scene.objects[0].mesh, n_lights, size)
    theirs = frame_time(peer, frames)
    peer.close()
    return {"res": resolution, "interp": interpolation, "lights": n_lights, "tris": scene.objects[0].mesh.n_cells,
            "ms": ours * 1e3, "vtk_ms": theirs * 1e3, "ratio": ours / theirs,
            "de_mean": float(de.mean()), "de_p99": float(np.percentile(de, 99))}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", default="800x600")
    ap.add_argument("--frames", type=int, default=30)
    args = ap.parse_args()
    size = tuple(int(v) for v in args.size.split("x"))
    rows = []
    for n_lights in LIGHT_COUNTS:
        reference = render_reference(pipeline.load(scene_dict(64, "phong", n_lights, size)))
        for resolution in TESSELLATIONS if n_lights == 1 else (32, 128):
            for interpolation in INTERPOLATIONS:
                row = measure(resolution, interpolation, n_lights, size, args.frames, reference)
                rows.append(row)
                print(" ".join(f"{k}={v:.3f}" if isinstance(v, float) else f"{k}={v}" for k, v in row.items()),
                      file=sys.stderr, flush=True)
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.processor())
    lines = [
        f"Measured {date.today()} on {os.cpu_count()} cores ({cpu}), Mesa llvmpipe via EGL, {size[0]}x{size[1]}, "
        f"median of {args.frames} orbiting frames, `python benchmarks/shading_bench.py`.",
        "",
        "| lights | sphere res | triangles | interpolation | frame ms | VTK Phong ms | ratio | mean ΔE2000 | p99 ΔE2000 |",
        "|---:|---:|---:|---|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(f"| {r['lights']} | {r['res']} | {r['tris']} | {r['interp']} | {r['ms']:.1f} | {r['vtk_ms']:.1f} | "
                     f"{r['ratio']:.2f} | {r['de_mean']:.2f} | {r['de_p99']:.2f} |")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
