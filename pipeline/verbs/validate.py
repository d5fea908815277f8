"""``shadepipe validate``: a pipeline file and the meshes it names checked, nothing rendered or written."""
from __future__ import annotations

import argparse
from dataclasses import dataclass

from pipeline.errors import EXIT_OK
from pipeline.scene.scene import Scene, load
from pipeline.verbs.planned import Plan

HELP = "check a pipeline file and the meshes it names, without rendering"
DESCRIPTION = None


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("file")


@dataclass(kw_only=True)
class ValidatePlan(Plan):
    scene: Scene


def plan(args: argparse.Namespace) -> ValidatePlan:
    """The scene, loaded; nothing to write."""
    return ValidatePlan(outputs=[], inputs=[], scene=load(args.file))


def run(args: argparse.Namespace, plan: ValidatePlan) -> int:
    plan.scene.camera()  # a camera that cannot be resolved is an input error too
    print(f"{args.file}: ok ({len(plan.scene.objects)} object(s), {len(plan.scene.config.lights)} light(s))")
    return EXIT_OK
