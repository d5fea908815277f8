"""Cold start: `shadepipe render` of a small scene vs a Python script that imports PyVista
and screenshots the same mesh (each a fresh process, whole-process wall time).

    python benchmarks/bench_cold_start.py [--rounds 9] [--root TREE]

The scene is configs/lambert_sphere.yaml (a 96-segment sphere, one light, 480x360). The
PyVista script draws the same sphere with its default lighting, multisampling off as in
shadepipe (``samples: 0``), with the same EGL window choice, and writes the PNG.
"""
from __future__ import annotations

import sys
import tempfile
from pathlib import Path

from _compare import HEADER, alternate, line, machine, parser, run_process, summary

PYVISTA_SCRIPT = """\
import pyvista as pv
mesh = pv.Sphere(radius=1, theta_resolution=96, phi_resolution=96)
pl = pv.Plotter(off_screen=True, window_size=(480, 360))
pl.ren_win.SetMultiSamples(0)
pl.set_background("#20242a")
pl.add_mesh(mesh, color="tan", smooth_shading=True)
pl.camera_position = [(0, 0, 5), (0, 0, 0), (0, 1, 0)]
pl.screenshot(OUT)
"""


def main() -> None:
    args = parser(__doc__).parse_args()
    root = args.root.resolve()
    config = Path(__file__).resolve().parents[1] / "configs" / "lambert_sphere.yaml"
    with tempfile.TemporaryDirectory() as tmp:
        ours = [sys.executable, "-c", "import sys; from pipeline.cli import main; sys.exit(main())",
                "render", str(config), "-o", f"{tmp}/ours.png"]
        theirs = [sys.executable, "-c", f"OUT = {tmp + '/pv.png'!r}\n" + PYVISTA_SCRIPT]
        ra, rb = alternate(lambda: run_process(ours, cwd=root), lambda: run_process(theirs, cwd=tmp), args.rounds)
    stderr = {r["stderr"] for r in ra if r["stderr"]}
    print(f"cold start, {machine()}, tree {root}")
    print(HEADER)
    print(line("cold render, lambert_sphere.yaml vs PyVista script: wall", summary(ra, rb)))
    print(line("peak memory", summary(ra, rb, "MiB"), "MiB"))
    print(f"shadepipe stderr: {stderr or 'empty'}")


if __name__ == "__main__":
    main()
