"""Steady frames: shadepipe's per-fragment Phong with one light vs VTK's built-in Phong, and
five lights vs VTK's light kit, on the same mesh in one process.

    python benchmarks/bench_frames.py [--rounds 9] [--frames 10] [--root TREE]
        [--cases phong kit] [--sizes 800x600 1920x1080] [--resolutions 224 708] [--clock wall|cpu]

Each round renders ``--frames`` orbiting frames (the camera moves every frame, so each
really redraws) with shadepipe's plotter, then as many with VTK's; a round's ratio is the
ratio of the two medians. Multisampling is off in both. Sphere resolution 224 is 99,456
triangles, 708 is 999,696.

- ``phong``: material ``phong`` (k_s 0.5, p 32, no ambient), one directional light; VTK:
  ``add_mesh(smooth_shading=True, specular=0.5, specular_power=32)`` under one scene light.
- ``kit``: VTK's ``lighting="light_kit"`` (key, fill, two back lights, headlight) vs the same
  five lights as shadepipe camera-frame directional lights (directions, colours and
  intensities read from the kit), same material.

``--clock cpu`` times each frame by this process's CPU time (all threads: llvmpipe's
rasteriser threads block, they do not spin) instead of the wall clock: on a machine shared
with other work it counts the frame's own work, not the time spent waiting for a core.
"""
from __future__ import annotations

import time

import numpy as np

from _compare import HEADER, alternate, line, machine, orbit_frame_time, parser, summary, use_tree, vtk_peer

MATERIAL = {"model": "phong", "color": "tan", "specular": 0.5, "shininess": 32}


def kit_lights(pv) -> list[dict]:
    """VTK's light kit as shadepipe lights: camera-frame directional, same colour and intensity."""
    pl = pv.Plotter(off_screen=True, lighting="light_kit")
    out = []
    for light in pl.renderer.lights:
        # camera lights are given in a frame with the camera at (0, 0, 1) looking at the
        # origin (VTK's vtkLight), i.e. shadepipe's camera frame; the headlight looks along -z
        d = (0.0, 0.0, -1.0) if light.GetLightType() == 1 else np.subtract(light.GetFocalPoint(), light.GetPosition())
        out.append({"type": "directional", "frame": "camera", "direction": [float(c) for c in d],
                    "color": [float(c) for c in light.GetDiffuseColor()], "intensity": float(light.GetIntensity())})
    pl.close()
    return out


def main() -> None:
    ap = parser(__doc__)
    ap.add_argument("--frames", type=int, default=10)
    ap.add_argument("--cases", nargs="+", default=["phong", "kit"])
    ap.add_argument("--sizes", nargs="+", default=["800x600", "1920x1080"])
    ap.add_argument("--resolutions", type=int, nargs="+", default=[224, 708])
    ap.add_argument("--clock", choices=["wall", "cpu"], default="wall")
    args = ap.parse_args()
    use_tree(args.root)
    import pipeline
    import pyvista as pv

    clock = time.perf_counter if args.clock == "wall" else time.process_time

    def frames(pl) -> float:
        return orbit_frame_time(pl, args.frames, clock)

    print(f"steady frames ({args.clock} clock), {machine()}, tree {args.root.resolve()}")
    print(HEADER)
    for case in args.cases:
        lights = kit_lights(pv) if case == "kit" else [{"type": "directional", "direction": [-1, -1, -1]}]
        for size_text in args.sizes:
            size = tuple(int(v) for v in size_text.split("x"))
            for res in args.resolutions:
                scene = pipeline.load({
                    "render": {"size": list(size), "background": "black"},
                    "camera": {"position": [0, 0, 4], "focal_point": [0, 0, 0]},
                    "lights": lights,
                    "objects": [{"source": {"primitive": "sphere", "radius": 1, "resolution": res}, "material": MATERIAL}],
                })
                ours = scene.plotter()
                peer = vtk_peer(scene.objects[0].mesh, size, case)
                s = summary(*alternate(lambda: frames(ours), lambda: frames(peer), args.rounds))
                label = {"phong": "phong, 1 light vs VTK Phong", "kit": "5 lights vs VTK light kit"}[case]
                print(line(f"{label}, {scene.objects[0].mesh.n_cells:,} triangles, {size_text}", s, "ms", 1e3), flush=True)
                ours.close()
                peer.close()


if __name__ == "__main__":
    main()
