"""Spectral against RGB shading: how far RGB is off (three channels are not a spectrum, as a
number), and what each band costs.

    python benchmarks/spectral_bench.py colorchecker [--bands 31] [--sheet benchmarks/colorchecker_rgb_vs_spectral.png]
    python benchmarks/spectral_bench.py frames [--rounds 7] [--frames 10] [--band-counts 3 6 9 16 31 64 96]

``colorchecker`` renders configs/colorchecker.yaml's 24 ColorChecker N Ohta patches (lambert),
lit head-on by a directional light of A, D65 and FL2 on the GPU, in RGB and in ``--bands``
bands, and prints per patch ΔE00 between the two renders and between each and colour-science's own 1 nm integral
of the patch under the illuminant (the truth); it writes a contact sheet of the six charts.

``frames`` times steady frames of a 32,256-triangle sphere filling a 1920×1080 view (phong,
one directional light; fragment-bound) in RGB and per band count, alternating RGB and spectral in each round, and the same
with the band-group loop unrolled in the GLSL (to see whether the compiler's own handling of
the loop costs anything).
"""
from __future__ import annotations

import sys
import time
import warnings
from pathlib import Path

import numpy as np

from _compare import ROOT, alternate, machine, orbit_frame_time, parser, summary, use_tree

ILLUMINANTS = ("A", "D65", "FL2")


def chart(config: dict, illuminant: str, bands: int | None) -> dict:
    spec = dict(config, lights=[{"type": "directional", "direction": [0, 0, -1], "color": {"illuminant": illuminant}}])
    render = {k: v for k, v in config["render"].items() if k != "spectral"}
    spec["render"] = render | ({"spectral": {"bands": bands}} if bands else {})
    return spec


def patch_centres(scene) -> list[tuple[int, int]]:
    """Pixel (row, column) of each patch's centre."""
    from pipeline.reference.rays import project_points

    cam = scene.camera()
    w, h = scene.size()
    centres = np.array([obj.matrix[:3, 3] for obj in scene.objects])
    cols, rows = project_points(cam, w, h, centres).T
    return [(int(round(r)), int(round(c))) for r, c in zip(rows, cols)]


def truth(patch: str, illuminant: str) -> np.ndarray:
    """The patch under the illuminant: colour-science's 1 nm integral, 8-bit sRGB."""
    import colour

    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    sd = colour.SDS_COLOURCHECKERS["ColorChecker N Ohta"][patch]
    xyz = colour.sd_to_XYZ(sd, cmfs, colour.SDS_ILLUMINANTS[illuminant], method="Integration") / 100
    rgb = colour.XYZ_to_sRGB(xyz, apply_cctf_encoding=False, chromatic_adaptation_transform=None)
    return np.rint(colour.cctf_encoding(np.clip(rgb, 0, 1)) * 255).astype(np.uint8)


def colorchecker(args) -> None:
    import yaml

    import pipeline
    from pipeline.batch.contact_sheet import contact_sheet
    from pipeline.files.png import write_png
    from pipeline.reference import delta_e

    config = yaml.safe_load((ROOT / "configs" / "colorchecker.yaml").read_text())
    names = [o["material"]["color"]["colorchecker"] for o in config["objects"]]
    cells, rows = [], []
    for illuminant in ILLUMINANTS:
        images = {}
        for bands in (None, args.bands):
            scene = pipeline.load(chart(config, illuminant, bands))
            images[bands] = scene.render()
            cells.append((images[bands], f"{illuminant}, {'RGB' if bands is None else f'{bands} bands'}"))
        at = patch_centres(scene)
        rgb = np.array([images[None][r, c] for r, c in at])
        spectral = np.array([images[args.bands][r, c] for r, c in at])
        true = np.array([truth(name, illuminant) for name in names])
        rows.append((illuminant, delta_e(rgb, spectral), delta_e(rgb, true), delta_e(spectral, true)))
    print(f"ColorChecker N Ohta, lambert lit head-on, RGB vs {args.bands} bands; {machine()}")
    print(f"| patch | {' | '.join(f'{i}: RGB–spectral | {i}: RGB–truth | {i}: spectral–truth' for i in ILLUMINANTS)} |")
    print("|---|" + "---:|" * (3 * len(ILLUMINANTS)))
    for k, name in enumerate(names):
        cols = " | ".join(f"{a[k]:.2f} | {b[k]:.2f} | {c[k]:.2f}" for _, a, b, c in rows)
        print(f"| {name} | {cols} |")
    for stat, f in (("mean", np.mean), ("max", np.max)):
        cols = " | ".join(f"{f(a):.2f} | {f(b):.2f} | {f(c):.2f}" for _, a, b, c in rows)
        print(f"| **{stat}** | {cols} |")
    # RGB in the top row, spectral below, one column per illuminant
    order = [cells[2 * i] for i in range(len(ILLUMINANTS))] + [cells[2 * i + 1] for i in range(len(ILLUMINANTS))]
    write_png(Path(args.sheet), contact_sheet(order, columns=len(ILLUMINANTS)))
    print(f"wrote {args.sheet}")


def unrolled(code: str, groups: int) -> str:
    """The composer's band loop written out group by group (constant indices)."""
    head, body = code.split("  for (sp_g = 0; ", 1)
    body = body.split("{\n", 1)[1].rsplit("  }\n", 1)[0]
    steps = "".join(f"  sp_g = {g};\n" + body.replace("    ", "  ") for g in range(groups))
    return head + steps + "  return rgb;\n}\n"


def frames(args) -> None:
    import pipeline
    from pipeline.shaders import compose

    def scene_for(bands):
        return pipeline.load({
            "render": {"size": [1920, 1080], "background": "black", **({"spectral": {"bands": bands}} if bands else {})},
            "camera": {"position": [0, 0, 3], "focal_point": [0, 0, 0]},
            "lights": [{"type": "directional", "direction": [-1, -1, -1], "color": {"illuminant": "FL2"}}],
            "objects": [{"source": {"primitive": "sphere", "radius": 1, "resolution": 128},
                         "material": {"model": "phong", "color": {"colorchecker": "orange"}, "specular": 0.5}}],
        })

    def timed(pl) -> float:
        return orbit_frame_time(pl, args.frames)

    def first_frame(bands) -> float:
        t = time.perf_counter()
        pl = scene_for(bands).plotter()
        elapsed = time.perf_counter() - t
        pl.close()
        return elapsed

    print(f"steady frames, phong, 1 light, 32,256 triangles filling 1920x1080; {machine()}")
    print("| bands | layout | RGB ms | spectral ms | ratio (middle half) | first frame RGB s | spectral s |")
    print("|---:|---|---:|---:|---:|---:|---:|")
    loop = compose._shade_bands

    def unrolled_bands(bands, reads_color: bool, mapped: bool) -> str:
        return unrolled(loop(bands, reads_color, mapped), len(bands.groups))

    for bands in args.band_counts:
        for layout in ("loop", "unrolled"):
            compose._shade_bands = loop if layout == "loop" else unrolled_bands
            rgb, spectral = scene_for(None).plotter(), scene_for(bands).plotter()
            s = summary(*alternate(lambda: timed(spectral), lambda: timed(rgb), args.rounds))
            f = summary(*alternate(lambda: first_frame(bands), lambda: first_frame(None), 3))
            print(f"| {bands} | {layout} | {s['b'] * 1e3:.1f} | {s['a'] * 1e3:.1f} | {s['ratio']:.2f} "
                  f"({s['q1']:.2f}–{s['q3']:.2f}) | {f['b']:.2f} | {f['a']:.2f} |", flush=True)
            rgb.close()
            spectral.close()
    compose._shade_bands = loop


def main() -> None:
    ap = parser(__doc__)
    ap.add_argument("part", choices=["colorchecker", "frames"])
    ap.add_argument("--bands", type=int, default=31)
    ap.add_argument("--sheet", default=str(ROOT / "benchmarks" / "colorchecker_rgb_vs_spectral.png"))
    ap.add_argument("--frames", type=int, default=10)
    ap.add_argument("--band-counts", type=int, nargs="+", default=[3, 6, 9, 16, 31, 64, 96])
    args = ap.parse_args()
    use_tree(args.root)
    warnings.filterwarnings("ignore")
    (colorchecker if args.part == "colorchecker" else frames)(args)


if __name__ == "__main__":
    sys.exit(main())
