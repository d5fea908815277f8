"""Error against time for flat / Gouraud / Phong, tessellation and light count.

For each case the frame time of shadepipe's composed shader is measured beside VTK's own
built-in Phong lighting of the same mesh in the same run (the ratio is what to compare
across machines), and the error of the image against the float64 ray-cast of the exact
sphere is reported in CIEDE2000 (mean and 99th percentile over interior pixels).

    python benchmarks/shading_bench.py [--size 800x600] [--frames 30] [--quick] [--plot PNG]

Prints a Markdown table for ``benchmarks/RESULTS.md`` and plots mean error against frame time
(``benchmarks/shading_trade.png``). ``--quick``: tessellations 8, 32, 128 only.
"""
from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time
from datetime import date
from pathlib import Path

import numpy as np

import pipeline  # noqa: F401  (selects the off-screen window first)
import pyvista as pv
from scipy import ndimage
from vtkmodules.vtkRenderingCore import vtkLight

from pipeline.reference import delta_e, render_reference

TESSELLATIONS = (8, 16, 32, 64, 128, 256)
QUICK_TESSELLATIONS = (8, 32, 128)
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
    ap.add_argument("--quick", action="store_true", help=f"tessellations {', '.join(map(str, QUICK_TESSELLATIONS))} only")
    ap.add_argument("--plot", type=Path, default=Path(__file__).with_name("shading_trade.png"), help="where the plot goes")
    args = ap.parse_args()
    size = tuple(int(v) for v in args.size.split("x"))
    rows = []
    for n_lights in LIGHT_COUNTS:
        reference = render_reference(pipeline.load(scene_dict(64, "phong", n_lights, size)))
        one_light = QUICK_TESSELLATIONS if args.quick else TESSELLATIONS
        for resolution in one_light if n_lights == 1 else (32, 128):
            for interpolation in INTERPOLATIONS:
                row = measure(resolution, interpolation, n_lights, size, args.frames, reference)
                rows.append(row)
                print(" ".join(f"{k}={v:.3f}" if isinstance(v, float) else f"{k}={v}" for k, v in row.items()),
                      file=sys.stderr, flush=True)
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.processor())
    command = "python benchmarks/shading_bench.py" + "".join(f" {a}" for a in sys.argv[1:])
    lines = [
        f"Measured {date.today()} on {os.cpu_count()} cores ({cpu}), Mesa llvmpipe via EGL, {size[0]}x{size[1]}, "
        f"median of {args.frames} orbiting frames, `{command}`.",
        "",
        "| lights | sphere res | triangles | interpolation | frame ms | VTK Phong ms | ratio | mean ΔE2000 | p99 ΔE2000 |",
        "|---:|---:|---:|---|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(f"| {r['lights']} | {r['res']} | {r['tris']} | {r['interp']} | {r['ms']:.1f} | {r['vtk_ms']:.1f} | "
                     f"{r['ratio']:.2f} | {r['de_mean']:.2f} | {r['de_p99']:.2f} |")
    print("\n".join(lines))
    trade_plot(rows, args.plot, f"{size[0]}x{size[1]}, {cpu}, {date.today()}")


MARKERS = {"flat": "s", "gouraud": "^", "phong": "o"}
LINES = {"flat": ":", "gouraud": "--", "phong": "-"}


def trade_plot(rows: list[dict], path: Path, where: str) -> None:
    """Mean ΔE00 against frame time: a marker and line style per interpolation, a colour per light
    count, each line joining one interpolation's tessellations (labelled by resolution)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    fig, ax = plt.subplots(figsize=(7.5, 5), dpi=110)
    colours = dict(zip(LIGHT_COUNTS, ("tab:blue", "tab:orange", "tab:green")))
    for n_lights in LIGHT_COUNTS:
        for interpolation in INTERPOLATIONS:
            line = sorted((r for r in rows if r["lights"] == n_lights and r["interp"] == interpolation), key=lambda r: r["res"])
            ax.plot([r["ms"] for r in line], [r["de_mean"] for r in line], marker=MARKERS[interpolation],
                    linestyle=LINES[interpolation], color=colours[n_lights], alpha=0.85)
            for r in line:
                ax.annotate(str(r["res"]), (r["ms"], r["de_mean"]), fontsize=6, textcoords="offset points", xytext=(3, 2))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("frame time, ms (median, log scale)")
    ax.set_ylabel("mean ΔE00 against the exact sphere (log scale)")
    ax.set_title(f"Shading: error against time ({where})", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    handles = [Line2D([], [], color=c, label=f"{n} light{'s' if n > 1 else ''}") for n, c in colours.items()]
    handles += [Line2D([], [], color="gray", marker=m, linestyle=LINES[i], label=i) for i, m in MARKERS.items()]
    ax.legend(handles=handles, fontsize=8, title="labels: sphere resolution", title_fontsize=7)
    fig.savefig(path, bbox_inches="tight")
    plt.close(fig)


if __name__ == "__main__":
    main()
