"""``shadepipe lobe``: an object's reflectance lobe as a polar plot, a 3D lobe and a CSV
(:mod:`pipeline.analysis.lobe_plots` draws them, :mod:`pipeline.analysis.lobe` computes the values)."""
from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pipeline.config import LoadedConfig, load_config
from pipeline.errors import EXIT_INVALID, EXIT_OK, PipelineError, Problem
from pipeline.files.outputs import is_input
from pipeline.scene.inputs import loaded_inputs
from pipeline.verbs.arguments import add_force, number
from pipeline.verbs.planned import Check, Output, Plan

HELP = "plot an object's reflectance lobe: polar plot, 3D lobe, CSV"
DESCRIPTION = ("The float64 R of an object's material for one light of E = 1 in the plane of incidence "
               "(n = z, l = (sin θi, 0, cos θi), v = (-sin θo, 0, cos θo), θo in -90..90; the mirror direction is θo = θi). "
               "Ambient light is left out. A colour by data uses its colormap's mid-range colour as C_d; a tangent or axis "
               "from the mesh (u, v, curvature) is taken as x, the plane of incidence's axis.")


def _incident(text: str) -> float:
    value = number(text)
    if not 0 <= value < 90:
        raise argparse.ArgumentTypeError(f"expected degrees from the normal in [0, 90), got {text!r}")
    return value


def _step(text: str) -> float:
    value = number(text)
    if not (0.01 <= value <= 90 and abs(90 / value - round(90 / value)) < 1e-9):
        raise argparse.ArgumentTypeError(f"expected degrees that divide 90 (e.g. 0.5, 1, 5), at least 0.01; got {text!r}")
    return value


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", help="pipeline file (YAML or JSON)")
    p.add_argument("--object", metavar="NAME", help="the object's name, or objects[i] (default: the first object)")
    p.add_argument("--incident", type=_incident, default=30.0, metavar="DEG",
                   help="θi, the light's angle from the normal, in [0, 90) (default 30)")
    p.add_argument("-o", "--output", required=True, metavar="PNG",
                   help="the polar plot; the 3D lobe goes beside it with _3d added (lobe.png: lobe_3d.png)")
    p.add_argument("--csv", metavar="CSV", help="also write theta_out_deg,r,g,b (linear), one row per θo")
    p.add_argument("--step", type=_step, default=1.0, metavar="DEG", help="θo step of the plot and CSV; divides 90 (default 1)")
    p.add_argument("--log", action="store_true", help="polar plot's radius in decades (4 below the peak; zeros at the centre)")
    add_force(p)


@dataclass(kw_only=True)
class LobePlan(Plan):
    material: object  # the object's material config
    label: str
    polar: Path
    lobe3d: Path


def plan(args: argparse.Namespace) -> LobePlan:
    """The polar plot, the 3D lobe beside it and the CSV (never one of the plots)."""
    loaded = load_config(args.file)
    material, label = _pick_object(loaded, args.object)
    polar = Path(args.output)
    lobe3d = polar.with_name(polar.stem + "_3d.png")
    outputs = [Output(polar, f"-o {args.output}", force=args.force),
               Output(lobe3d, f"-o {args.output} (its 3D lobe {lobe3d})", force=args.force)]
    if args.csv:
        where = f"--csv {args.csv}"
        plots = "the output is one of the plots; choose another name"
        outputs += [Check(where, lambda: plots if is_input(args.csv, [polar, lobe3d]) else None),
                    Output(Path(args.csv), where, suffix=".csv", force=args.force)]
    return LobePlan(outputs=outputs, inputs=loaded_inputs(loaded), material=material, label=label, polar=polar, lobe3d=lobe3d)


def run(args: argparse.Namespace, plan: LobePlan) -> int:
    """Compute and draw everything, then write it all."""
    from pipeline.analysis.lobe import assumptions, lobe
    from pipeline.analysis.lobe_plots import csv_text, lobe3d_image, polar_png, theta_grid
    from pipeline.files.png import png_bytes

    material, label = plan.material, plan.label
    theta = theta_grid(args.step)
    values = lobe(material, args.incident, theta)
    title = f"{Path(args.file).name}: {label} ({material.model}), θi = {args.incident:g}°"
    outputs = {plan.polar: polar_png(theta, values, args.incident, title, args.log),
               plan.lobe3d: png_bytes(lobe3d_image(material, args.incident))}
    if args.csv:
        outputs[Path(args.csv)] = csv_text(theta, values).encode()
    try:
        for path, data in outputs.items():
            plan.write(path, data)
    except OSError as exc:
        print(f"{path}: cannot write: {exc}", file=sys.stderr)
        return EXIT_INVALID
    for note in assumptions(material):
        print(f"note: {note}")
    k = int(np.argmax(values.max(axis=1)))
    peak = ", ".join(f"{c:.4g}" for c in values[k])
    where = "for every θo" if np.all(values == values[0]) else f"at θo = {theta[k]:g}°"
    print(f"{label} ({material.model}), θi = {args.incident:g}°: peak R = ({peak}) {where}")
    print(f"wrote {', '.join(map(str, outputs))}")
    return EXIT_OK


def _pick_object(loaded: LoadedConfig, name: str | None):
    """The material of the object ``--object`` names (its name, or ``objects[i]``; the first when
    None) and the object's label."""
    objects = loaded.config.objects
    labels = [obj.name or f"objects[{i}]" for i, obj in enumerate(objects)]
    if name is None:
        return objects[0].material, labels[0]
    matches = [i for i, (obj, label) in enumerate(zip(objects, labels)) if name in (obj.name, label)]
    if not matches:
        message = f"no object named {name!r}; the file's objects: {', '.join(labels)}"
        raise PipelineError([Problem(loaded.source, "--object", message)])
    return objects[matches[0]].material, labels[matches[0]]
