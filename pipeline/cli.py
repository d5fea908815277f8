"""The ``shadepipe`` command: render, validate, schema, compare, tune, batch, sweep, lobe.

Exit status: 0 ok, 2 invalid input (one line per problem: file, field path, what was
expected), 1 internal error, 130 interrupted.
"""
from __future__ import annotations

import argparse
import errno
import gc
import json
import os
import re
import sys
import time
from pathlib import Path

from pipeline.errors import EXIT_INTERNAL, EXIT_INTERRUPTED, EXIT_INVALID, EXIT_OK, short


def _names(text: str) -> list[str]:
    names = [t.strip() for t in text.split(",") if t.strip()]
    if not names or any(n not in ("flat", "gouraud", "phong") for n in names):
        raise argparse.ArgumentTypeError(f"expected a comma-separated list of flat, gouraud, phong; got {text!r}")
    return names


#: Largest ``compare --resolutions``: one variant of a sphere at 256, 1024, 2048 took 3.3, 7.8,
#: 24 s here (120×90, llvmpipe), and each --resolutions value is one more variant.
MAX_COMPARE_RESOLUTION = 1024
#: ``batch`` and ``sweep``'s default time limit of one scene, seconds: the largest scenes a file may
#: hold (10,000 objects, 128 lights) take under a minute here.
SCENE_TIMEOUT_S = 300.0


def _seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not 0 < value <= 86400:
        raise argparse.ArgumentTypeError(f"expected seconds in (0, 86400], got {short(text)}")
    return value


def _counts(text: str) -> list[int]:
    try:
        counts = [int(t) for t in text.split(",") if t.strip()]
    except ValueError:
        counts = []
    if not counts or len(set(counts)) > 16 or any(not 3 <= c <= MAX_COMPARE_RESOLUTION for c in counts):
        raise argparse.ArgumentTypeError(f"expected a comma-separated list of at most 16 resolutions 3..{MAX_COMPARE_RESOLUTION}, "
                                         f"e.g. 8,16,32; got {short(text)}")
    return counts


def _size(text: str) -> tuple[int, int]:
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not m or not (0 < int(m[1]) <= 16384 and 0 < int(m[2]) <= 16384):
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT in pixels (1..16384), e.g. 640x480; got {text!r}")
    return int(m[1]), int(m[2])


def _incident(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not 0 <= value < 90:
        raise argparse.ArgumentTypeError(f"expected degrees from the normal in [0, 90), got {text!r}")
    return value


def _budget(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not 0 < value < float("inf"):
        raise argparse.ArgumentTypeError(f"expected a ΔE00 budget > 0, e.g. 1; got {short(text)}")
    return value


def _step(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not (0.01 <= value <= 90 and abs(90 / value - round(90 / value)) < 1e-9):
        raise argparse.ArgumentTypeError(f"expected degrees that divide 90 (e.g. 0.5, 1, 5), at least 0.01; got {text!r}")
    return value


def parser() -> argparse.ArgumentParser:
    """The command line: one subcommand per verb (docs/cli.md is written from its help)."""
    p = argparse.ArgumentParser(prog="shadepipe", description="Render pipeline files with classic local illumination.")
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("render", help="render a pipeline file to a PNG, off-screen")
    r.add_argument("file", help="pipeline file (YAML or JSON)")
    r.add_argument("-o", "--output", help="PNG to write, '-' for stdout (default: render.output, else FILE's name with .png)")
    r.add_argument("--force", action="store_true",
                   help="replace an existing regular .png file that is not a PNG (never an input, a link to one, or a special file)")
    r.add_argument("--size", type=_size, help="WIDTHxHEIGHT, overrides render.size")
    r.add_argument("-v", "--verbose", action="store_true", help="also print what the filters did")
    v = sub.add_parser("validate", help="check a pipeline file and the meshes it names, without rendering")
    v.add_argument("file")
    sub.add_parser("schema", help="print the JSON Schema of the pipeline file")
    c = sub.add_parser("compare", help="GPU image against the float64 reference: error per object, frame times; a scene with spectra or "
                       "fluorescence also RGB against spectral per object (fluorescence: the naive reduction's error beside it)")
    c.add_argument("file")
    c.add_argument("--interpolations", type=_names, help="e.g. flat,gouraud,phong (default: as the file says)")
    c.add_argument("--resolutions", type=_counts, help="primitive resolutions to sweep, e.g. 8,16,32")
    c.add_argument("-o", "--output", default=".", help="folder for error maps, report.json and trade.png (created if missing; default: .)")
    t = sub.add_parser(
        "tune", help="the cheapest per-object settings whose render stays within an error budget, measured",
        description="Per object, try interpolations and a ladder of primitive resolutions or mesh decimations "
        "(and, for the whole scene, the viewer model and, with spectra, RGB and band counts), measure each against the scene's truth (the float64 "
        "reference: exact primitives, the undecimated mesh's G-buffers, the finest band count), and keep the "
        "cheapest (steady frame time) within the budget. Each ladder is walked from its coarsest rung up and "
        "stops at the first rung within the budget: the finer rungs cost more.")
    t.add_argument("file", help="pipeline file (YAML or JSON)")
    t.add_argument("--max-error", type=_budget, required=True, metavar="DE", help="the ΔE00 budget per object, > 0")
    t.add_argument("--metric", choices=("p95", "mean", "max"), default="p95",
                   help="the statistic over an object's interior pixels held to the budget (default p95)")
    t.add_argument("-o", "--output", metavar="TUNED.yaml",
                   help="write the tuned pipeline file: the input's text with each changed key commented "
                   "(default: only print the table)")
    t.add_argument("--report", metavar="DIR", help="folder for a trade plot per object, trade_<object>.png (created if missing)")
    b = sub.add_parser("batch", help="render many pipeline files to DIR/<stem>.png, with a summary")
    b.add_argument("files", nargs="+", metavar="FILE")
    _many_options(b)
    s = sub.add_parser("sweep", help="render a file's variants over a grid of field values, and a contact sheet")
    s.add_argument("file", help="pipeline file (YAML or JSON)")
    s.add_argument("--set", action="append", required=True, metavar="PATH=V1,V2,...",
                   help="a field path as in error messages and its values (YAML), e.g. objects[0].material.shininess=8,32,128")
    _many_options(s)
    lobe = sub.add_parser(
        "lobe", help="plot an object's reflectance lobe: polar plot, 3D lobe, CSV",
        description="The float64 R of an object's material for one light of E = 1 in the plane of incidence "
        "(n = z, l = (sin θi, 0, cos θi), v = (-sin θo, 0, cos θo), θo in -90..90; the mirror direction is θo = θi). "
        "Ambient light is left out. A colour by data uses its colormap's mid-range colour as C_d; a tangent or axis "
        "from the mesh (u, v, curvature) is taken as x, the plane of incidence's axis.")
    lobe.add_argument("file", help="pipeline file (YAML or JSON)")
    lobe.add_argument("--object", metavar="NAME", help="the object's name, or objects[i] (default: the first object)")
    lobe.add_argument("--incident", type=_incident, default=30.0, metavar="DEG",
                      help="θi, the light's angle from the normal, in [0, 90) (default 30)")
    lobe.add_argument("-o", "--output", required=True, metavar="PNG",
                      help="the polar plot; the 3D lobe goes beside it with _3d added (lobe.png: lobe_3d.png)")
    lobe.add_argument("--csv", metavar="CSV", help="also write theta_out_deg,r,g,b (linear), one row per θo")
    lobe.add_argument("--step", type=_step, default=1.0, metavar="DEG", help="θo step of the plot and CSV; divides 90 (default 1)")
    lobe.add_argument("--log", action="store_true", help="polar plot's radius in decades (4 below the peak; zeros at the centre)")
    lobe.add_argument("--force", action="store_true",
                      help="replace existing regular .png and .csv outputs that hold something else (never an input or a special file)")
    return p


def _many_options(p: argparse.ArgumentParser) -> None:
    """The options ``batch`` and ``sweep`` share."""
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="folder for the PNGs (created if missing)")
    p.add_argument("--jobs", type=int, default=1, metavar="N", help="worker processes (default 1; not with --dask)")
    p.add_argument("--dask", metavar="local:N|tcp://HOST:PORT", help="render on Dask: N local worker processes, or a running scheduler")
    p.add_argument("--shared-output", action="store_true", help="with --dask: workers write into DIR themselves (a folder they all see)")
    p.add_argument("--size", type=_size, help="WIDTHxHEIGHT, overrides render.size")
    p.add_argument("--timeout", type=_seconds, default=SCENE_TIMEOUT_S, metavar="S",
                   help=f"seconds one scene may take before its worker is stopped and the scene reported "
                   f"(default {SCENE_TIMEOUT_S:g}; not with --dask)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")


def _output_path(args, scene) -> Path:
    if args.output:
        return Path(args.output)
    if scene.config.render.output:
        return scene.loaded.base_dir / scene.config.render.output
    return Path(Path(args.file).stem + ".png")


def _output_where(args, scene) -> str:
    """Where the output path was given, for messages: ``-o OUT``, or the file's ``render.output`` line."""
    if args.output:
        return f"-o {args.output}".replace("\0", "\\0")  # a NUL byte must not reach the terminal
    if scene.config.render.output:
        return str(scene.loaded.problem(("render", "output"), "")).rstrip(": ")
    return f"{args.file}: the default output"


def _report_filters(scene) -> None:
    """What the filters reported in the meshes' field data (counts of removed items, fallbacks)."""
    for obj in scene.objects:
        data = obj.mesh.field_data
        counts = [f"{name.replace('_', ' ')}: {int(data[name][0])}" for name in data.keys() if data[name].size == 1]
        print(f"{obj.label}: {obj.mesh.n_points} points, {obj.mesh.n_cells} faces" + "".join(f"; {c}" for c in counts))


def _render(args) -> int:
    import pipeline
    from pipeline.files.outputs import output_problem
    from pipeline.files.png import png_bytes, write_png
    from pipeline.scene.inputs import loaded_inputs

    start = time.perf_counter()
    scene = pipeline.load(args.file)
    to_stdout = args.output == "-"
    out = None if to_stdout else _output_path(args, scene)
    inputs = loaded_inputs(scene.loaded)
    if out is not None:
        problem = output_problem(out, inputs, args.force)
        if problem:
            print(f"{_output_where(args, scene)}: {problem}", file=sys.stderr)
            return EXIT_INVALID
    image = scene.render(args.size)
    if to_stdout:  # a full or closed stdout is main's to report
        if sys.stdout is not None:
            sys.stdout.buffer.write(png_bytes(image))
        return EXIT_OK
    try:
        write_png(out, image, inputs)
    except OSError as exc:
        print(f"{out}: cannot write the image: {exc}", file=sys.stderr)
        return EXIT_INVALID
    if args.verbose:
        _report_filters(scene)
    h, w = image.shape[:2]
    print(f"wrote {out} ({w}x{h}) in {time.perf_counter() - start:.2f} s")
    return EXIT_OK


def _validate(args) -> int:
    import pipeline

    scene = pipeline.load(args.file)
    scene.camera()  # a camera that cannot be resolved is an input error too
    print(f"{args.file}: ok ({len(scene.objects)} object(s), {len(scene.config.lights)} light(s))")
    return EXIT_OK


def _schema(args) -> int:
    from pipeline.config.schema import json_schema

    print(json.dumps(json_schema(), indent=2))
    return EXIT_OK


def _compare(args) -> int:
    from pipeline.analysis import compare, compare_spectral, compare_textures
    from pipeline.config import load_config
    from pipeline.files.outputs import OutputError, make_folder, output_folder_problem, output_problem, write_bytes
    from pipeline.scene.inputs import loaded_inputs

    loaded = load_config(args.file)
    asked = compare.variants_asked(loaded, args.interpolations, args.resolutions)  # an argument error before any work
    problem = output_folder_problem(args.output)
    if problem:
        print(f"-o {args.output}: {problem}", file=sys.stderr)
        return EXIT_INVALID
    folder = Path(args.output)
    spectra = compare_spectral.has_spectra(loaded)
    names = [f"error_{compare.variant_name(*v).replace(' ', '_')}.png" for v in asked] + ["report.json"]
    names += ["trade.png"] * (len(asked) > 1) + ["spectral.json", "error_rgb_vs_spectral.png"] * spectra
    textures = bool(compare_textures.textured(loaded))
    names += ["textures.json"] * textures
    inputs = loaded_inputs(loaded)
    for name in names:  # every output checked before any rendering
        problem = output_problem(folder / name, inputs, suffix=Path(name).suffix, force_option=None, folder_made=True)
        if problem:
            print(f"-o {args.output}: {name}: {problem}", file=sys.stderr)
            return EXIT_INVALID
    try:
        make_folder(args.output)
    except OutputError as exc:
        print(f"-o {args.output}: {exc}", file=sys.stderr)
        return EXIT_INVALID
    run = compare.compare_all(loaded, args.interpolations, args.resolutions)
    top = compare.error_scale(run.error_maps)
    try:
        for variant, de_map in zip(run.variants, run.error_maps):
            name = variant.name.replace(" ", "_")
            compare.error_map_png(folder / f"error_{name}.png", de_map, f"{Path(args.file).name}: {variant.name}", top, inputs)
        print(compare.table(run))
        write_bytes(folder / "report.json", compare.report_json(run).encode(), inputs)
        written = ["report.json", "error_*.png"]
        if len(run.variants) > 1:
            compare.trade_plot_png(folder / "trade.png", run.variants, inputs)
            written.append("trade.png")
        if spectra:
            difference, de_map = compare_spectral.rgb_against_spectral(loaded)
            print(difference.table())
            write_bytes(folder / "spectral.json", difference.json().encode(), inputs)
            compare.error_map_png(folder / "error_rgb_vs_spectral.png", de_map,
                                  f"{Path(args.file).name}: RGB against {difference.bands} bands", inputs=inputs)
            written += ["spectral.json", "error_rgb_vs_spectral.png"]
        if textures:
            trade = compare_textures.texture_trade(loaded)
            print(trade.table())
            write_bytes(folder / "textures.json", trade.json().encode(), inputs)
            written.append("textures.json")
    except OSError as exc:
        print(f"-o {args.output}: cannot write: {exc}", file=sys.stderr)
        return EXIT_INVALID
    print(f"wrote {', '.join(written)} in {folder}")
    return EXIT_OK


def _tune(args) -> int:
    from pipeline.analysis.tune_command import tune_command

    return tune_command(args)


def _batch(args) -> int:
    from pipeline.batch.commands import batch_command

    return batch_command(args)


def _sweep(args) -> int:
    from pipeline.batch.commands import sweep_command

    return sweep_command(args)


def _lobe(args) -> int:
    from pipeline.analysis.lobe_plots import lobe_command

    return lobe_command(args)


def _stdout_gone() -> None:
    """Point the process's stdout at /dev/null, so that nothing fails again as Python exits."""
    if sys.stdout is sys.__stdout__ and sys.stdout is not None:
        try:
            null = os.open(os.devnull, os.O_WRONLY)
            os.dup2(null, sys.stdout.fileno())
            os.close(null)
        except (OSError, ValueError):
            pass


def main(argv: list[str] | None = None) -> int:
    """Run one command; its exit status. ``argv`` None means the process's own arguments."""
    args = parser().parse_args(argv)
    import pipeline  # sets up the off-screen window before VTK loads

    try:
        status = {"render": _render, "validate": _validate, "schema": _schema, "compare": _compare, "tune": _tune, "batch": _batch,
                  "sweep": _sweep, "lobe": _lobe}[args.command](args)
        if sys.stdout is not None:
            sys.stdout.flush()  # a full or closed stdout fails here, not at exit
        return status
    except OSError as exc:
        if exc.filename is not None or exc.errno not in (errno.EPIPE, errno.ENOSPC, errno.EIO, errno.EFBIG, errno.EDQUOT):
            raise
        _stdout_gone()
        if exc.errno != errno.EPIPE:  # a closed pipe (`| head -c1`) is what the reader wanted: quietly
            print(f"stdout: cannot write: {exc.strerror}", file=sys.stderr)
        return EXIT_INVALID
    except pipeline.PipelineError as exc:
        for problem in exc.problems:
            print(problem, file=sys.stderr)
        return EXIT_INVALID
    except pipeline.ShaderCompileError as exc:
        print(f"internal error: {exc}", file=sys.stderr)
        return EXIT_INTERNAL
    except KeyboardInterrupt:
        print("interrupted; nothing written", file=sys.stderr)
        return EXIT_INTERRUPTED
    finally:
        if argv is None:
            # Run as the command, the process ends next. Interpreter shutdown would otherwise
            # spend ~0.2 s in garbage collections walking every object the imports made
            # (VTK, PyVista, matplotlib, pydantic); frozen objects are skipped. Nothing of
            # ours is left to finalise: the image is written and closed.
            gc.freeze()


if __name__ == "__main__":
    sys.exit(main())
