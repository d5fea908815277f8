"""``shadepipe schema``: the JSON Schema of the pipeline file, on stdout."""
from __future__ import annotations

import argparse
import json

from pipeline.errors import EXIT_OK
from pipeline.verbs.planned import Plan

HELP = "print the JSON Schema of the pipeline file"
DESCRIPTION = None


def add_arguments(p: argparse.ArgumentParser) -> None:
    """No arguments."""


def plan(args: argparse.Namespace) -> Plan:
    """Nothing to write but stdout."""
    return Plan(outputs=[], inputs=[])


def run(args: argparse.Namespace, plan: Plan) -> int:
    from pipeline.config.schema import json_schema

    print(json.dumps(json_schema(), indent=2))
    return EXIT_OK
