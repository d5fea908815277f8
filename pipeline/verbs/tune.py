"""``shadepipe tune``: the cheapest per-object settings within an error budget, measured; the
table, the tuned file (``-o``, with the decimated meshes it reads beside it) and the trade
plots (``--report``)."""
from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

import yaml

from pipeline.analysis.file_names import unique_stems
from pipeline.config import LoadedConfig, load_config
from pipeline.errors import EXIT_INVALID, EXIT_OK, short
from pipeline.files.outputs import make_folder
from pipeline.scene.inputs import loaded_inputs
from pipeline.verbs.arguments import add_force, number
from pipeline.verbs.planned import Check, Folder, Output, Plan, refusal, yaml_suffix

HELP = "the cheapest per-object settings whose render stays within an error budget, measured"
DESCRIPTION = ("Per object, try interpolations and a ladder of primitive resolutions or mesh decimations "
               "(and, for the whole scene, the viewer model and, with spectra, RGB and band counts), measure each against the scene's truth (the float64 "
               "reference: exact primitives, the undecimated mesh's G-buffers, the finest band count), and keep the "
               "cheapest (steady frame time) within the budget. Each ladder is walked from its coarsest rung up and "
               "stops at the first rung within the budget: the finer rungs cost more.")


def _budget(text: str) -> float:
    value = number(text)
    if not 0 < value < float("inf"):
        raise argparse.ArgumentTypeError(f"expected a ΔE00 budget > 0, e.g. 1; got {short(text)}")
    return value


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", help="pipeline file (YAML or JSON)")
    p.add_argument("--max-error", type=_budget, required=True, metavar="DE", help="the ΔE00 budget per object, > 0")
    p.add_argument("--metric", choices=("p95", "mean", "max"), default="p95",
                   help="the statistic over an object's interior pixels held to the budget (default p95)")
    p.add_argument("-o", "--output", metavar="TUNED.yaml",
                   help="write the tuned pipeline file: the input's text with each changed key commented "
                   "(default: only print the table)")
    p.add_argument("--report", metavar="DIR", help="folder for a trade plot per object, trade_<object>.png (created if missing)")
    add_force(p)


@dataclass(kw_only=True)
class TunePlan(Plan):
    loaded: LoadedConfig
    plots: list[str]


def plan(args: argparse.Namespace) -> TunePlan:
    """The tuned file (beside the input, where the file names relative paths) and the trade
    plots; the decimated meshes are known only after the search (:func:`run` checks them)."""
    from pipeline.analysis import tune_report

    loaded = load_config(args.file)
    outputs = []
    if args.output is not None:
        where = f"-o {args.output}".replace("\0", "\\0")
        outputs += [Output(Path(args.output), where, suffix=yaml_suffix(args.output), force=args.force),
                    Check(where, lambda: _moved_problem(args, loaded))]
    plots = [tune_report.plot_name(s) for s in unique_stems([o.name or f"objects[{i}]" for i, o in enumerate(loaded.config.objects)])]
    if args.report is not None:
        outputs.append(Folder(args.report, f"--report {args.report}", made_first=False))
        outputs += [Output(Path(args.report) / n, f"--report {args.report}: {n}", force=args.force, folder_made=True) for n in plots]
    return TunePlan(outputs=outputs, inputs=loaded_inputs(loaded), loaded=loaded, plots=plots)


def run(args: argparse.Namespace, plan: TunePlan) -> int:
    from pipeline.analysis import tune, tune_report

    result = tune.search(plan.loaded, args.max_error, args.metric)  # an impossible budget raises: nothing written
    meshes = {}  # object index -> (the decimated mesh written beside the tuned file, the search's copy)
    if args.output:
        out = Path(args.output)
        for k, path in tune_report.decimated(result).items():
            meshes[k] = (out.with_name(f"{out.stem}-{Path(path).name}"), path)
        late = [Output(target, f"-o {args.output}: {target.name}", suffix=".vtp", force=args.force) for target, _ in meshes.values()]
        problem = refusal(late, plan.inputs)
        if problem:
            print(problem, file=sys.stderr)
            return EXIT_INVALID
    text = None
    if args.output:
        names = {k: target.name for k, (target, _) in meshes.items()}
        text = tune_report.tuned_text(Path(args.file).read_text(encoding="utf-8-sig"), result, names)
    print(result.table())
    try:
        for target, path in meshes.values():
            plan.write(target, Path(path).read_bytes())
            print(f"wrote {target}")
        if text is not None:
            plan.write(args.output, text.encode())
            print(f"wrote {args.output}")
        if args.report is not None:
            folder = make_folder(args.report)
            for o, name in zip(result.objects, plan.plots):
                tune_report.trade_plot_png(folder / name, result, o.index, plan.inputs)
            print(f"wrote {len(plan.plots)} trade plot(s) in {folder}")
    except OSError as exc:
        print(f"cannot write: {exc}", file=sys.stderr)
        return EXIT_INVALID
    return EXIT_OK


def _moved_problem(args: argparse.Namespace, loaded: LoadedConfig) -> str | None:
    """Why the tuned file cannot go to another folder than the input's: the relative paths it keeps."""
    moved = _relative_files(loaded) if Path(args.output).resolve().parent != loaded.base_dir.resolve() else []
    if moved:
        return (f"write the tuned file beside {args.file}: its relative paths ({', '.join(moved[:3])}) "
                "would not resolve from another folder")
    return None


def _relative_files(loaded: LoadedConfig) -> list[str]:
    """The relative ``file:`` paths of a pipeline file (sources, textures, maps, tables) not read from a package."""
    found = []

    def walk(node):
        if isinstance(node, dict):
            path = node.get("file")
            if isinstance(path, str) and node.get("package") is None and not Path(path).is_absolute():
                found.append(path)
            for value in node.values():
                walk(value)
        elif isinstance(node, list):
            for value in node:
                walk(value)

    walk(yaml.safe_load(Path(loaded.source).read_text(encoding="utf-8-sig")))
    return found
