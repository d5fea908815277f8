"""Many small objects in one process: `pipeline.load` + `Scene.render` of N spheres vs N
`add_mesh` calls on a PyVista plotter and a screenshot (N = 50, 200, 800 by default).

    python benchmarks/bench_many_objects.py [--rounds 5] [--counts 50 200 800] [--root TREE]

Both build their N sphere meshes (resolution 16) themselves. Time per object at each N
shows whether the cost is linear in N.
"""
from __future__ import annotations

from _compare import HEADER, alternate, line, machine, parser, summary, use_tree


def scene(n: int) -> dict:
    objects = [{"source": {"primitive": "sphere", "radius": 0.4, "resolution": 16},
                "transform": {"translate": [float(i % 20), float(i // 20), 0.0]},
                "material": {"model": "blinn_phong", "color": "tan"}} for i in range(n)]
    return {"render": {"size": [800, 600], "background": "white"},
            "lights": [{"type": "directional", "direction": [-1, -1, -1]}], "objects": objects}


def main() -> None:
    ap = parser(__doc__)
    ap.add_argument("--counts", type=int, nargs="+", default=[50, 200, 800])
    args = ap.parse_args()
    use_tree(args.root)
    import time

    import pipeline
    import pyvista as pv

    def ours(n: int) -> float:
        spec = scene(n)
        start = time.perf_counter()
        pipeline.load(spec).render()
        return time.perf_counter() - start

    def theirs(n: int) -> float:
        start = time.perf_counter()
        pl = pv.Plotter(off_screen=True, window_size=(800, 600))
        pl.ren_win.SetMultiSamples(0)
        for i in range(n):
            mesh = pv.Sphere(radius=0.4, theta_resolution=16, phi_resolution=16, center=(i % 20, i // 20, 0))
            pl.add_mesh(mesh, color="tan", smooth_shading=True, specular=0.5, specular_power=32)
        pl.screenshot(return_img=True)
        pl.close()
        return time.perf_counter() - start

    print(f"many objects, in one process, {machine()}, tree {args.root.resolve()}")
    print(HEADER)
    for n in args.counts:
        s = summary(*alternate(lambda: ours(n), lambda: theirs(n), args.rounds))
        print(line(f"{n} objects: load + render vs {n} add_mesh + screenshot", s), flush=True)
        print(f"|   per object | {s['a'] / n * 1e3:.2f} ms | {s['b'] / n * 1e3:.2f} ms | | | | |", flush=True)


if __name__ == "__main__":
    main()
