"""A verb from outside the package, added as a new one would be: ``count FILE -o OUT.json``
writes how many objects and lights a pipeline file has (tests/test_verbs.py registers it)."""
from __future__ import annotations

import argparse
import json
from dataclasses import dataclass
from pathlib import Path

from pipeline.config import LoadedConfig, load_config
from pipeline.errors import EXIT_OK
from pipeline.scene.inputs import loaded_inputs
from pipeline.verbs.planned import Output, Plan

HELP = "write how many objects and lights a pipeline file has, as JSON"
DESCRIPTION = None


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("file")
    p.add_argument("-o", "--output", required=True, metavar="OUT.json")


@dataclass(kw_only=True)
class CountPlan(Plan):
    loaded: LoadedConfig


def plan(args: argparse.Namespace) -> CountPlan:
    loaded = load_config(args.file)
    out = Output(Path(args.output), f"-o {args.output}", suffix=".json")
    return CountPlan(outputs=[out], inputs=loaded_inputs(loaded), loaded=loaded)


def run(args: argparse.Namespace, plan: CountPlan) -> int:
    config = plan.loaded.config
    plan.write(args.output, json.dumps({"objects": len(config.objects), "lights": len(config.lights)}).encode())
    print(f"wrote {args.output}")
    return EXIT_OK
