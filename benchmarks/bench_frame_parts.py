"""Where a steady frame's time goes: the benchmark scene of bench_frames.py drawn with parts of
shadepipe's fragment shader taken out, next to VTK's own, in one process.

    python benchmarks/bench_frame_parts.py [--case phong|kit] [--size 1920x1080] [--resolution 224]
        [--rounds N] [--frames 6] [--before TREE]

Variants (each its own plotter, all drawn in turns, each round starting one variant further on):

- ``shadepipe``: the composed shader as it is;
- ``no encode``: ``color_space: display``'s output line (no sRGB encode);
- ``no lighting``: ``sp_shade`` replaced by ``C_d · n_z`` (encode kept): what the light terms cost;
- ``neither``: both taken out: the frame's cost outside our code (rasterising, VTK's vertex
  shader and fragment template);
- ``before``, with ``--before TREE``: the fragment shader the tree at TREE composes for the
  same scene (its text, read in a child process), with this tree's uniforms for the values.

Times are this process's CPU time per frame (llvmpipe's threads included; see bench_frames.py
``--clock cpu``), reported as a ratio to VTK's frame with the spread of the per-round ratios.
Only for reading where time goes: the variants draw wrong pictures.
"""
from __future__ import annotations

import dataclasses
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

from _compare import ROOT, machine, orbit_frame_time, use_tree, vtk_peer

ENCODED = "sp_encode_srgb(clamp(sp_color, 0.0, 1.0))"
SHADED = "vec3 sp_color = sp_shade(s);"


def spec(case: str, size, resolution: int, pv) -> dict:
    from bench_frames import MATERIAL, kit_lights

    lights = kit_lights(pv) if case == "kit" else [{"type": "directional", "direction": [-1, -1, -1]}]
    return {
        "render": {"size": list(size), "background": "black"},
        "camera": {"position": [0, 0, 4], "focal_point": [0, 0, 0]},
        "lights": lights,
        "objects": [{"source": {"primitive": "sphere", "radius": 1, "resolution": resolution}, "material": MATERIAL}],
    }


def fragment_of(tree: Path, case: str) -> dict:
    """The fragment parts the tree at ``tree`` composes for the benchmark scene."""
    code = (
        "import json, sys, pyvista as pv, pipeline\n"
        f"sys.path.insert(0, {str(ROOT / 'benchmarks')!r})\n"
        "from bench_frame_parts import spec\n"
        f"scene = pipeline.load(spec({case!r}, (64, 48), 8, pv))\n"
        "sh = scene.shader(scene.objects[0])\n"
        "print(json.dumps({'fragment_dec': sh.fragment_dec, 'fragment_impl': sh.fragment_impl}))\n"
    )
    env = dict(os.environ, PYTHONPATH=str(Path(tree).resolve()), VTK_DEFAULT_OPENGL_WINDOW="vtkEGLRenderWindow")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def variant(shader, name: str, before: dict | None):
    dec, impl = shader.fragment_dec, shader.fragment_impl
    if name == "before":
        dec, impl = before["fragment_dec"], before["fragment_impl"]
    if name in ("no encode", "neither"):
        assert ENCODED in impl, "the output line changed: update bench_frame_parts.ENCODED"
        impl = impl.replace(ENCODED, "clamp(sp_color, 0.0, 1.0)")
    if name in ("no lighting", "neither"):
        assert SHADED in impl, "the shading line changed: update bench_frame_parts.SHADED"
        impl = impl.replace(SHADED, "vec3 sp_color = s.Cd * s.n.z;")
    return dataclasses.replace(shader, fragment_dec=dec, fragment_impl=impl)


def main() -> None:
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", choices=["phong", "kit"], default="phong")
    ap.add_argument("--size", default="1920x1080")
    ap.add_argument("--resolution", type=int, default=224)
    ap.add_argument("--rounds", type=int, default=None,
                    help="rounds, made a multiple of the variant count (default: two per variant)")
    ap.add_argument("--frames", type=int, default=6)
    ap.add_argument("--before", type=Path, help="a shadepipe tree whose composed fragment shader to time too")
    args = ap.parse_args()
    use_tree(ROOT)
    import pyvista as pv

    import pipeline
    from pipeline.scene.scene import Scene

    size = tuple(int(v) for v in args.size.split("x"))
    before = fragment_of(args.before, args.case) if args.before else None
    names = (["before"] if before else []) + ["shadepipe", "no encode", "no lighting", "neither"]
    composed = Scene.shader
    plotters = {}
    try:
        for name in names:
            Scene.shader = lambda self, obj, name=name: variant(composed(self, obj), name, before)
            scene = pipeline.load(spec(args.case, size, args.resolution, pv))
            plotters[name] = scene.plotter()
    finally:
        Scene.shader = composed
    peer = vtk_peer(scene.objects[0].mesh, size, args.case)
    plotters["VTK"] = peer

    def frames(pl) -> float:
        return orbit_frame_time(pl, args.frames, time.process_time)

    results = {name: [] for name in plotters}
    order = list(plotters)
    rounds = -(-(args.rounds or 2 * len(order)) // len(order)) * len(order)
    for r in range(rounds + 1):  # round 0 warms up
        # each round starts one variant further on, so each goes first equally often (a frame
        # drawn first in its round takes longer: _compare.py)
        start = (r - 1) % len(order)
        for name in order[start:] + order[:start]:
            t = frames(plotters[name])
            if r:
                results[name].append(t)
    print(f"frame parts, {args.case}, {scene.objects[0].mesh.n_cells:,} triangles, {args.size}, {machine()}")
    print("| variant | CPU ms per frame | / VTK | middle half of per-round ratios | min–max |\n|---|---:|---:|---:|---:|")
    vtk = results["VTK"]
    for name, times in results.items():
        ratios = sorted(a / b for a, b in zip(times, vtk))
        q = statistics.quantiles(ratios, n=4) if len(ratios) > 1 else ratios * 3
        print(f"| {name} | {statistics.median(times) * 1e3:.1f} | {statistics.median(times) / statistics.median(vtk):.2f} | "
              f"{q[0]:.2f}–{q[2]:.2f} | {ratios[0]:.2f}–{ratios[-1]:.2f} |")
    for pl in plotters.values():
        pl.close()


if __name__ == "__main__":
    main()
