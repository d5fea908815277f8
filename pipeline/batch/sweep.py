"""Variants of one pipeline file over a grid of field values (``shadepipe sweep``, docs/cli.md#sweep).

``--set objects[0].material.shininess=8,32,128`` names a field as error messages do and lists
its values as YAML (``[1, 0, 0]``, ``tan``, ``"#ff8800"`` and ``1e-3`` read as in a pipeline
file). Several ``--set`` options give their product, the last varying fastest. Each variant is
validated like a file of its own, with the base file's name and lines in its messages.
"""
from __future__ import annotations

import copy
import itertools
import json
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from pipeline.config.lines import RefusedYAML, load_yaml_with_lines
from pipeline.config.load import format_path, load_config, load_data
from pipeline.errors import PipelineError, cut

FieldPath = tuple[str | int, ...]
#: Most variants one sweep renders. Each is a deep copy of the file's data and a cell of the
#: contact sheet at its full size: 1,000 cells of 640×480 make a sheet of about 0.9 GB.
MAX_VARIANTS = 1000
_PATH = re.compile(r"[A-Za-z_]\w*(?:\.[A-Za-z_]\w*|\[\d+\])*")
_STEP = re.compile(r"([A-Za-z_]\w*)|\[(\d+)\]")


class SweepError(ValueError):
    """A ``--set`` option that cannot apply to the file; its message starts with the option."""


@dataclass(frozen=True)
class Setting:
    """One ``--set PATH=V1,V2,...``: the field and its values."""

    text: str  # the option as given, for messages
    path: FieldPath
    values: tuple[Any, ...]


@dataclass(frozen=True)
class Variant:
    """One point of the grid: the file's data with the values set, loadable like the file."""

    data: dict
    source: str  # the base file as given: messages name it and its lines
    base_dir: Path
    lines: dict
    name: str  # output stem, e.g. ``spheres-03``
    values: tuple[str, ...]  # the varied values, e.g. ``("shininess=32", "intensity=2")``

    @property
    def label(self) -> str:
        return " ".join(self.values)

    def load(self):
        from pipeline.scene.scene import load

        return load(load_data(self.data, self.source, self.base_dir, self.lines))


def parse_setting(text: str) -> Setting:
    """``PATH=V1,V2,...`` → :class:`Setting`; raise :class:`SweepError`."""
    text, (path_text, sep, values_text) = cut(text), text.partition("=")  # messages quote the option cut short
    if not sep or not path_text.strip():
        raise SweepError(f"--set {text}: expected PATH=V1,V2,..., e.g. objects[0].material.shininess=8,32,128")
    path = parse_path(path_text.strip(), text)
    try:
        values, _ = load_yaml_with_lines(f"[{values_text}]")
    except yaml.YAMLError as exc:
        if isinstance(exc, RefusedYAML) and exc.path:  # one of the values, e.g. a number too large
            raise SweepError(f"--set {text}: value {exc.path[0] + 1}: {exc.problem}") from None
        raise SweepError(f"--set {text}: the values are not a YAML list: {getattr(exc, 'problem', None) or exc}") from None
    if not values:
        raise SweepError(f"--set {text}: no values given")
    try:
        json.dumps(values)
    except ValueError:  # json refuses what refers to itself, as YAML's `&a [*a]` does
        raise SweepError(f"--set {text}: a value contains itself (a YAML alias inside its own anchor)") from None
    return Setting(text, path, tuple(values))


def parse_path(text: str, option: str) -> FieldPath:
    """``objects[0].material.shininess`` → ``('objects', 0, 'material', 'shininess')``."""
    if not _PATH.fullmatch(text):
        raise SweepError(f"--set {option}: {text!r} is not a field path like objects[0].material.shininess")
    return tuple(name if name else int(index) for name, index in _STEP.findall(text))


def set_field(data: Any, path: FieldPath, value: Any, option: str) -> None:
    """Set ``path`` in ``data`` (mappings on the way are created; list items must exist)."""
    node = data
    for depth, step in enumerate(path):
        last = depth == len(path) - 1
        where = format_path(path[:depth]) or "the file"
        if isinstance(step, int):
            if not isinstance(node, list):
                raise SweepError(f"--set {option}: {where} is not a list")
            if step >= len(node):
                raise SweepError(f"--set {option}: {where} has {len(node)} item(s), no [{step}]")
        elif not isinstance(node, dict):
            raise SweepError(f"--set {option}: {where} is not a mapping")
        elif not last and step not in node:
            node[step] = {}
        if last:
            node[step] = copy.deepcopy(value)
        else:
            node = node[step]


def _show(value: Any) -> str:
    return value if isinstance(value, str) else json.dumps(value)


def _labels(settings: list[Setting]) -> list[str]:
    """The last key of each path, or the whole path where two settings share it."""
    short = [next((s for s in reversed(st.path) if isinstance(s, str)), format_path(st.path)) for st in settings]
    return [k if short.count(k) == 1 else format_path(st.path) for k, st in zip(short, settings)]


def variants(file: str | Path, settings: list[Setting]) -> list[Variant]:
    """Every combination of the settings' values applied to ``file``; raise :class:`PipelineError`
    when the file cannot be read as a mapping, :class:`SweepError` for a setting that cannot apply."""
    try:
        load_config(file)
    except PipelineError as exc:  # a base that fails validation is fine: the variants may fix it
        if any(not p.path for p in exc.problems):
            raise
    data, lines = load_yaml_with_lines(Path(file).read_text(encoding="utf-8-sig"))
    for st in settings:
        set_field(copy.deepcopy(data), st.path, st.values[0], st.text)  # check the path once, up front
    count = math.prod(len(st.values) for st in settings)
    if count > MAX_VARIANTS:
        sizes = "×".join(str(len(st.values)) for st in settings)
        raise SweepError(f"--set: the grid has {sizes} = {count} variants; at most {MAX_VARIANTS} (split the sweep)")
    keys = _labels(settings)
    grid = list(itertools.product(*(st.values for st in settings)))
    width = len(str(len(grid) - 1))
    stem = Path(file).stem
    out = []
    for k, values in enumerate(grid):
        variant = copy.deepcopy(data)
        for st, value in zip(settings, values):
            set_field(variant, st.path, value, st.text)
        shown = tuple(f"{key}={_show(v)}" for key, v in zip(keys, values))
        out.append(Variant(variant, str(file), Path(file).resolve().parent, lines, f"{stem}-{k:0{width}d}", shown))
    return out
