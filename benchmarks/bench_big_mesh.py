"""A 2M-triangle PLY: clean + normals (angle, crease 30) + blinn_phong, whole process, vs a
PyVista script doing clean + compute_normals + add_mesh(smooth) + screenshot.

    python benchmarks/bench_big_mesh.py [--rounds 5] [--root TREE]

The mesh is a 1000-segment UV sphere (1,996,000 triangles) written once as binary PLY
without normals. Wall time and peak resident memory of each whole process (``wait4``).
The PyVista script splits at 30° as shadepipe's normals filter does (``split_vertices``).
"""
from __future__ import annotations

import sys
import tempfile
from pathlib import Path

from _compare import HEADER, alternate, line, machine, parser, run_process, summary

SCENE = """\
render: {{size: [800, 600], background: white}}
lights: [{{type: directional, direction: [-1, -1, -1]}}]
objects:
  - source: {{file: {mesh}}}
    filters:
      - clean: {{tolerance: 0.0}}
      - normals: {{crease_angle: 30, weighting: angle}}
    material: {{model: blinn_phong, color: tan}}
"""

PYVISTA_SCRIPT = """\
import pyvista as pv
mesh = pv.read(MESH).clean().compute_normals(split_vertices=True, feature_angle=30.0)
pl = pv.Plotter(off_screen=True, window_size=(800, 600))
pl.ren_win.SetMultiSamples(0)
pl.add_mesh(mesh, color="tan", smooth_shading=True, specular=0.5, specular_power=32)
pl.screenshot(OUT)
"""


def make_mesh(path: Path) -> None:
    import pyvista as pv

    pv.Sphere(radius=1, theta_resolution=1000, phi_resolution=1000).save(path, binary=True, texture=None)


def main() -> None:
    args = parser(__doc__).parse_args()
    root = args.root.resolve()
    with tempfile.TemporaryDirectory() as tmp:
        mesh = Path(tmp) / "sphere2M.ply"
        make_mesh(mesh)
        scene = Path(tmp) / "big.yaml"
        scene.write_text(SCENE.format(mesh=mesh))
        ours = [sys.executable, "-c", "import sys; from pipeline.cli import main; sys.exit(main())",
                "render", str(scene), "-o", f"{tmp}/ours.png"]
        theirs = [sys.executable, "-c", f"MESH, OUT = {str(mesh)!r}, {tmp + '/pv.png'!r}\n" + PYVISTA_SCRIPT]
        ra, rb = alternate(lambda: run_process(ours, cwd=root), lambda: run_process(theirs, cwd=tmp), args.rounds)
    print(f"2M-triangle PLY, {machine()}, tree {root}")
    print(HEADER)
    print(line("2M triangles, clean + normals + blinn_phong: wall", summary(ra, rb)))
    print(line("peak memory", summary(ra, rb, "MiB"), "MiB"))


if __name__ == "__main__":
    main()
