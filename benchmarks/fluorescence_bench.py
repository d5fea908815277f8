"""Fluorescence: band count against error, the RGB reductions against the spectral truth per
illuminant, and what re-radiation costs per frame.

    python benchmarks/fluorescence_bench.py bands [--band-counts 3 6 9 15 31 48 64 96]
    python benchmarks/fluorescence_bench.py reductions
    python benchmarks/fluorescence_bench.py frames [--rounds 5] [--frames 8] [--band-counts 9 31]

``bands``: a plane lit head-on by D65 (lambert, reflectance 0.15, absorption 380–460 nm peak 0.8
at 420, emission 470–570 nm peak 520, q 0.9), against colour-science's 1 nm integral of the
re-radiation written out here (the truth): ΔE00 of the GPU pixel against the truth's own 8-bit
pixel (both clamped to sRGB: the dye's green lies outside it), and of the band path in float64
(what the shader computes, from the same band values and matrices; negative channels clamped).

``reductions``: the same dye absorbing 340–460 nm (so that a UV lamp excites it), lit head-on by
D65, A, FL2 and a 365 nm UV lamp: ΔE00 of the RGB render with each reduction against the truth
over 380–730 nm (the reduction's own error) and over 300–730 nm (what an RGB light, which has no
UV, also misses), and of the 31-band render over 300–730 nm against the latter (GPU pixels
against the truth's 8-bit pixel).

``frames``: steady frames of a 32,256-triangle sphere filling 1920×1080 (lambert, one
directional D65 light), with and without fluorescence, at each band count and in RGB,
alternated round by round in one process.
"""
from __future__ import annotations

import sys
import time
import warnings

import numpy as np

from _compare import alternate, machine, orbit_frame_time, parser, summary, use_tree

GREY = {"reflectance": {"wavelengths": [380, 730], "values": [0.15, 0.15]}}
DYE_420 = {"absorption": {"wavelengths": [380, 420, 460], "values": [0, 0.8, 0]},
           "emission": {"wavelengths": [470, 520, 570], "values": [0, 1, 0]}, "quantum_yield": 0.9}
DYE_UV = DYE_420 | {"absorption": {"wavelengths": [340, 420, 460], "values": [0, 0.8, 0]}}
UV_LAMP = {"spectrum": {"wavelengths": [340, 365, 390], "values": [0, 1, 0]}}


def plane(light, dye: dict, bands: int | None, span=(380, 730)) -> dict:
    spectral = {"spectral": {"bands": bands, "range": list(span)}} if bands else {}
    return {"render": {"size": [8, 8], "background": "black"} | spectral,
            "camera": {"position": [0, 0, 3], "focal_point": [0, 0, 0], "projection": "parallel", "parallel_scale": 0.5},
            "lights": [{"type": "directional", "direction": [0, 0, -1], "color": light}],
            "objects": [{"source": {"primitive": "plane", "size": 4},
                         "material": {"model": "lambert", "ambient": 0, "color": GREY, "fluorescence": dye}}]}


def truth(light_1nm: np.ndarray, dye: dict, lo: int, hi: int) -> np.ndarray:
    """Linear sRGB of the patch: colour-science's CMFs, the double sum written out, Y = 1 for white
    (a dark lamp: D65's radiant power over 300–780 nm, as the docs say)."""
    import colour

    wl = np.arange(lo, hi + 1)
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].copy().align(colour.SpectralShape(300, 780, 1))
    cmf = np.where((np.arange(300, 781) >= 360)[:, None], cmfs.values, 0.0)
    d65 = colour.SDS_ILLUMINANTS["D65"].copy().align(colour.SpectralShape(300, 780, 1)).values
    e = light_1nm
    take = slice(lo - 300, hi - 300 + 1)
    if e @ cmf[:, 1] < 0.01 * e.sum() * (d65 @ cmf[:, 1]) / d65.sum():
        e = e * d65.sum() / e.sum() / (d65[take] @ cmf[take, 1])
    else:
        e = e / (e[take] @ cmf[take, 1])
    e = e[take]
    a = np.interp(wl, dye["absorption"]["wavelengths"], dye["absorption"]["values"], left=0, right=0)
    em = np.interp(wl, dye["emission"]["wavelengths"], dye["emission"]["values"], left=0, right=0)
    d = np.tril(dye["quantum_yield"] * np.outer(em / em.sum(), a), k=-1)
    radiance = 0.15 * e + d @ e
    xyz = radiance @ cmf[take]
    return colour.XYZ_to_sRGB(xyz, apply_cctf_encoding=False, chromatic_adaptation_transform=None)


def light_1nm(light: dict) -> np.ndarray:
    import colour

    if "spectrum" in light:
        s = light["spectrum"]
        return np.interp(np.arange(300, 781), s["wavelengths"], s["values"], left=0, right=0)
    sd = colour.SDS_ILLUMINANTS[light["illuminant"]]
    values = sd.copy().align(colour.SpectralShape(300, 780, 1)).values
    return np.where((np.arange(300, 781) >= sd.shape.start) | (np.arange(300, 781) >= 380), values, 0.0)


def de(a, b) -> float:
    import colour

    lab = lambda x: colour.XYZ_to_Lab(colour.sRGB_to_XYZ(np.asarray(x, dtype=float), apply_cctf_decoding=False,  # noqa: E731
                                                          chromatic_adaptation_transform=None))
    return float(colour.delta_E(lab(a), lab(b), method="CIE 2000"))


def decoded(pixel) -> np.ndarray:
    import colour

    return colour.cctf_decoding(np.asarray(pixel, dtype=float) / 255)


def as_pixel(linear) -> np.ndarray:
    """The truth as the 8-bit pixel it would be (clamped, encoded, rounded), decoded again: a
    renderer's pixels are compared with what they can show (the dye's green is outside sRGB)."""
    import colour

    return decoded(np.rint(colour.cctf_encoding(np.clip(linear, 0, 1)) * 255))


def band_path(light: dict, dye: dict, bands: int) -> np.ndarray:
    """What the shader computes, in float64: reflected band values plus the band matrix times
    the light's band values, through the bands' sRGB matrix."""
    import pipeline
    from pipeline.lighting.fluorescence import band_matrix
    from pipeline.values.spectra import Bands

    scene = pipeline.load(plane(light, dye, bands))
    b: Bands = scene.bands
    light_color = scene.config.lights[0].color
    e = b.normalised(light_color.spectrum.values) / b.daylight
    material = scene.config.objects[0].material
    reflected = b.average(b.take(material.color.spectrum.values)) * e
    return b.to_srgb @ (reflected + band_matrix(material.fluorescence, b) @ e)


def bands_table(args) -> None:
    import pipeline

    d65 = {"illuminant": "D65"}
    exact = truth(light_1nm(d65), DYE_420, 380, 730)
    true = as_pixel(exact)
    print(f"fluorescent plane under D65 against the 1 nm double integral; {machine()}")
    print("| bands | GPU ΔE00 (8 bits) | band path ΔE00 (float64) |\n|---:|---:|---:|")
    for n in args.band_counts:
        gpu = pipeline.load(plane(d65, DYE_420, n)).render()[4, 4]
        print(f"| {n} | {de(decoded(gpu), true):.2f} | {de(np.clip(band_path(d65, DYE_420, n), 0, None), np.clip(exact, 0, None)):.3f} |", flush=True)


def reductions(args) -> None:
    import pipeline

    print(f"RGB reductions against the 1 nm truth (visible: 380–730 nm; with UV: 300–730 nm) and 31 bands over "
          f"300–730 nm against the latter, ΔE00 of GPU pixels; {machine()}")
    print("| light | non_orthogonal, visible | naive, visible | non_orthogonal, with UV | naive, with UV | 31 bands, with UV |")
    print("|---|---:|---:|---:|---:|---:|")
    for label, light in (("D65", {"illuminant": "D65"}), ("A", {"illuminant": "A"}), ("FL2", {"illuminant": "FL2"}),
                         ("UV lamp, 365 nm", UV_LAMP)):
        rgb = [decoded(pipeline.load(plane(light, DYE_UV | {"reduction": r}, None)).render()[4, 4]) for r in ("non_orthogonal", "naive")]
        visible, with_uv = (as_pixel(truth(light_1nm(light), DYE_UV, lo, 730)) for lo in (380, 300))
        spectral = decoded(pipeline.load(plane(light, DYE_UV, 31, (300, 730))).render()[4, 4])
        row = [de(rgb[0], visible), de(rgb[1], visible), de(rgb[0], with_uv), de(rgb[1], with_uv), de(spectral, with_uv)]
        print(f"| {label} | " + " | ".join(f"{x:.2f}" for x in row) + " |", flush=True)


def frames(args) -> None:
    import pipeline

    def scene_for(bands, fluorescent: bool):
        material = {"model": "lambert", "ambient": 0, "color": GREY} | ({"fluorescence": DYE_420} if fluorescent else {})
        return pipeline.load({
            "render": {"size": [1920, 1080], "background": "black", **({"spectral": {"bands": bands}} if bands else {})},
            "camera": {"position": [0, 0, 3], "focal_point": [0, 0, 0]},
            "lights": [{"type": "directional", "direction": [-1, -1, -1], "color": {"illuminant": "D65"}}],
            "objects": [{"source": {"primitive": "sphere", "radius": 1, "resolution": 128}, "material": material}],
        })

    def first_frame(bands, fluorescent) -> float:
        t = time.perf_counter()
        pl = scene_for(bands, fluorescent).plotter()
        elapsed = time.perf_counter() - t
        pl.close()
        return elapsed

    print(f"steady frames, lambert + fluorescence, 1 light, 32,256 triangles filling 1920x1080; {machine()}")
    print("| bands | plain ms | fluorescent ms | ratio (middle half) | first frame plain s | fluorescent s |")
    print("|---|---:|---:|---:|---:|---:|")
    for bands in [None, *args.band_counts]:
        plain, fluorescent = scene_for(bands, False).plotter(), scene_for(bands, True).plotter()
        s = summary(*alternate(lambda: orbit_frame_time(fluorescent, args.frames), lambda: orbit_frame_time(plain, args.frames),
                               args.rounds))
        f = summary(*alternate(lambda: first_frame(bands, True), lambda: first_frame(bands, False), 3))
        print(f"| {bands or 'RGB'} | {s['b'] * 1e3:.1f} | {s['a'] * 1e3:.1f} | {s['ratio']:.2f} ({s['q1']:.2f}–{s['q3']:.2f}) "
              f"| {f['b']:.2f} | {f['a']:.2f} |", flush=True)
        plain.close()
        fluorescent.close()


def main() -> None:
    ap = parser(__doc__)
    ap.add_argument("part", choices=["bands", "reductions", "frames"])
    ap.add_argument("--frames", type=int, default=8)
    ap.add_argument("--band-counts", type=int, nargs="+")
    args = ap.parse_args()
    args.band_counts = args.band_counts or ([3, 6, 9, 15, 31, 48, 64, 96] if args.part == "bands" else [9, 31])
    use_tree(args.root)
    warnings.filterwarnings("ignore")
    {"bands": bands_table, "reductions": reductions, "frames": frames}[args.part](args)


if __name__ == "__main__":
    sys.exit(main())
