"""``shadepipe compare``: the GPU image against the float64 reference per object and variant,
error maps, ``report.json`` and the trade plot in ``-o DIR``; RGB against spectral and the
texture filters where the scene has them."""
from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

from pipeline.config import LoadedConfig, load_config
from pipeline.errors import EXIT_INVALID, EXIT_OK, short
from pipeline.scene.inputs import loaded_inputs
from pipeline.verbs.arguments import add_force
from pipeline.verbs.planned import Folder, Output, Plan

#: Largest ``compare --resolutions``: one variant of a sphere at 256, 1024, 2048 took 3.3, 7.8,
#: 24 s here (120×90, llvmpipe), and each --resolutions value is one more variant.
MAX_COMPARE_RESOLUTION = 1024

HELP = ("GPU image against the float64 reference: error per object, frame times; a scene with spectra or "
        "fluorescence also RGB against spectral per object (fluorescence: the naive reduction's error beside it)")
DESCRIPTION = None


def _names(text: str) -> list[str]:
    names = [t.strip() for t in text.split(",") if t.strip()]
    if not names or any(n not in ("flat", "gouraud", "phong") for n in names):
        raise argparse.ArgumentTypeError(f"expected a comma-separated list of flat, gouraud, phong; got {text!r}")
    return names


def _counts(text: str) -> list[int]:
    try:
        counts = [int(t) for t in text.split(",") if t.strip()]
    except ValueError:
        counts = []
    if not counts or len(set(counts)) > 16 or any(not 3 <= c <= MAX_COMPARE_RESOLUTION for c in counts):
        raise argparse.ArgumentTypeError(f"expected a comma-separated list of at most 16 resolutions 3..{MAX_COMPARE_RESOLUTION}, "
                                         f"e.g. 8,16,32; got {short(text)}")
    return counts


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("file")
    p.add_argument("--interpolations", type=_names, help="e.g. flat,gouraud,phong (default: as the file says)")
    p.add_argument("--resolutions", type=_counts, help="primitive resolutions to sweep, e.g. 8,16,32")
    p.add_argument("-o", "--output", default=".", help="folder for error maps, report.json and trade.png (created if missing; default: .)")
    add_force(p)


@dataclass(kw_only=True)
class ComparePlan(Plan):
    loaded: LoadedConfig
    spectra: bool
    textures: bool


def plan(args: argparse.Namespace) -> ComparePlan:
    """The folder and every file the run writes in it: an error map per variant, the reports, the plots."""
    from pipeline.analysis import compare, compare_spectral, compare_textures

    loaded = load_config(args.file)
    asked = compare.variants_asked(loaded, args.interpolations, args.resolutions)  # an argument error before any work
    folder = Path(args.output)
    spectra = compare_spectral.has_spectra(loaded)
    names = [compare.error_map_name(*v) for v in asked] + ["report.json"]
    names += ["trade.png"] * (len(asked) > 1) + ["spectral.json", "error_rgb_vs_spectral.png"] * spectra
    textures = bool(compare_textures.textured(loaded))
    names += ["textures.json"] * textures
    outputs = [Folder(args.output, f"-o {args.output}")]
    outputs += [Output(folder / name, f"-o {args.output}: {name}", suffix=Path(name).suffix, force=args.force, folder_made=True)
                for name in names]
    return ComparePlan(outputs=outputs, inputs=loaded_inputs(loaded), loaded=loaded, spectra=spectra, textures=textures)


def run(args: argparse.Namespace, plan: ComparePlan) -> int:
    from pipeline.analysis import compare, compare_spectral, compare_textures

    loaded, inputs, folder = plan.loaded, plan.inputs, Path(args.output)
    result = compare.compare_all(loaded, args.interpolations, args.resolutions)
    top = compare.error_scale(result.error_maps)
    try:
        for variant, de_map in zip(result.variants, result.error_maps):
            compare.error_map_png(folder / compare.error_map_name(variant.interpolation, variant.resolution), de_map,
                                  f"{Path(args.file).name}: {variant.name}", top, inputs)
        print(compare.table(result))
        plan.write(folder / "report.json", compare.report_json(result).encode())
        written = ["report.json", "error_*.png"]
        if len(result.variants) > 1:
            compare.trade_plot_png(folder / "trade.png", result.variants, inputs)
            written.append("trade.png")
        if plan.spectra:
            difference, de_map = compare_spectral.rgb_against_spectral(loaded)
            print(difference.table())
            plan.write(folder / "spectral.json", difference.json().encode())
            compare.error_map_png(folder / "error_rgb_vs_spectral.png", de_map,
                                  f"{Path(args.file).name}: RGB against {difference.bands} bands", inputs=inputs)
            written += ["spectral.json", "error_rgb_vs_spectral.png"]
        if plan.textures:
            trade = compare_textures.texture_trade(loaded)
            print(trade.table())
            plan.write(folder / "textures.json", trade.json().encode())
            written.append("textures.json")
    except OSError as exc:
        print(f"-o {args.output}: cannot write: {exc}", file=sys.stderr)
        return EXIT_INVALID
    print(f"wrote {', '.join(written)} in {folder}")
    return EXIT_OK
