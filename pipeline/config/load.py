"""Reading a pipeline file (or a mapping) into a validated :class:`PipelineConfig`.

Every problem is reported at once, as ``file:line field.path: what was expected``.
"""
from __future__ import annotations

import os
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pydantic
import yaml

from pipeline.config.notices import ambient_without_light, warn
from pipeline.config.lines import MAX_DEPTH, RefusedYAML, line_of, load_yaml_with_lines
from pipeline.config.registered import Registered
from pipeline.config.schema import PipelineConfig, light_link_problems
from pipeline.config.sources import SOURCE_TAGS
from pipeline.config.work import work_problems
from pipeline.errors import PipelineError, Problem, short
from pipeline.files.checks import MAX_PIPELINE_FILE_BYTES, FileCheckError, read_bounded
from pipeline.lighting import MODELS, get_model
from pipeline.lights import LIGHT_TYPES
from pipeline.values.scalar_bar import BAR_TAGS

#: Keys whose value is a union tagged by one of its own keys; pydantic puts the tag in the
#: error location, which the user never wrote, so it is dropped from reported paths.
_TAGGED = {"material", "source", "color", "scalar_bar"}
#: Tags of a material colour's union: a plain colour, or a colormap of an array.
_DIFFUSE_TAGS = ("color", "map")


@dataclass(frozen=True)
class LoadedConfig:
    """A validated pipeline file and where it came from."""

    config: PipelineConfig
    source: str  # file name as given, or "<dict>"
    base_dir: Path  # relative paths in the file are resolved against this
    lines: dict = field(default_factory=dict)  # field path -> line, empty for a mapping

    def problem(self, path: tuple, message: str) -> Problem:
        """A :class:`Problem` at field ``path`` of this file, with its line."""
        return Problem(self.source, format_path(path), message, line_of(self.lines, path))


def load_config(spec: str | os.PathLike | dict) -> LoadedConfig:
    """Validate a pipeline file path or an already-parsed mapping; raise :class:`PipelineError`."""
    if isinstance(spec, dict):
        return _validate(plain_data(spec, "<dict>"), {}, "<dict>", Path.cwd())
    if not isinstance(spec, (str, os.PathLike)):
        message = f"expected a pipeline file's path or a mapping, got {type(spec).__name__}"
        raise PipelineError([Problem("pipeline.load", "", message)])
    path = Path(spec)
    source = str(spec).replace("\0", "\\0")  # a NUL byte would reach the terminal in every message
    try:
        text = read_bounded(path, MAX_PIPELINE_FILE_BYTES, "pipeline file").decode("utf-8-sig")
    except FileCheckError as exc:
        raise PipelineError([Problem(source, "", str(exc))]) from None
    except UnicodeDecodeError as exc:
        raise PipelineError([Problem(source, "", f"cannot read pipeline file: not UTF-8 text ({exc.reason} at byte {exc.start})")]) from None
    kind = "JSON" if path.suffix.lower() == ".json" else "YAML"  # JSON is read as the YAML it also is
    try:
        data, lines = load_yaml_with_lines(text)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else None
        what = exc.problem if isinstance(exc, RefusedYAML) else f"not valid {kind}: {_yaml_reason(exc)}"
        raise PipelineError([Problem(source, format_path(getattr(exc, "path", ())), what, line)]) from None
    except yaml.reader.ReaderError as exc:  # a character YAML does not allow, e.g. a control character
        line = text.count("\n", 0, exc.position) + 1
        code = exc.character if isinstance(exc.character, int) else ord(exc.character)
        what = f"not valid {kind}: character U+{code:04X} is not allowed ({exc.reason})"
        raise PipelineError([Problem(source, "", what, line)]) from None
    except yaml.YAMLError as exc:
        raise PipelineError([Problem(source, "", f"not valid {kind}: {str(exc).splitlines()[0]}")]) from None
    return _validate(data, lines, source, Path(os.path.realpath(path)).parent)


def _yaml_reason(exc: yaml.MarkedYAMLError) -> str:
    """PyYAML's problem, with its context (and the context's line) when it has one."""
    if exc.context and exc.context_mark and exc.problem:
        return f"{exc.context} (line {exc.context_mark.line + 1}), {exc.problem}"
    return str(exc.problem or exc.context or exc)


def plain_data(value: Any, source: str, depth: int = 0, memo: dict | None = None) -> Any:
    """``value`` with NumPy scalars and arrays made Python numbers and lists, as a PyVista user
    passes them; shared parts stay shared (an alias bomb is not expanded), a mapping that
    contains itself is an error."""
    memo = {} if memo is None else memo
    if isinstance(value, np.generic):
        return value.item()
    if not isinstance(value, (dict, list, tuple, np.ndarray)):
        return value
    if depth > MAX_DEPTH:
        raise PipelineError([Problem(source, "", f"nested deeper than {MAX_DEPTH} levels (or contains itself)")])
    if id(value) not in memo:
        if isinstance(value, np.ndarray):
            memo[id(value)] = value.tolist()
        elif isinstance(value, dict):
            memo[id(value)] = {k: plain_data(v, source, depth + 1, memo) for k, v in value.items()}
        else:
            memo[id(value)] = type(value)(plain_data(v, source, depth + 1, memo) for v in value)
    return memo[id(value)]


def load_data(data: Any, source: str, base_dir: Path, lines: dict | None = None) -> LoadedConfig:
    """Validate already-parsed data as if read from ``source`` (e.g. a sweep's variant of a file,
    with that file's ``lines``); raise :class:`PipelineError`."""
    return _validate(data, lines or {}, source, base_dir)


def _validate(data: Any, lines: dict, source: str, base_dir: Path) -> LoadedConfig:
    if not isinstance(data, dict):
        raise PipelineError([Problem(source, "", "a pipeline file is a mapping with at least 'objects'", 1)])
    links = [Problem(source, format_path(path), message, line_of(lines, path)) for path, message in light_link_problems(data)]
    try:
        config = PipelineConfig.model_validate(data, context={"base_dir": base_dir})
    except pydantic.ValidationError as exc:
        raise PipelineError(problems_of(exc, data, source, lines) + links) from None
    work = [Problem(source, format_path(path), message, line_of(lines, path)) for path, message in work_problems(config)]
    if links or work:
        raise PipelineError(links + work)
    loaded = LoadedConfig(config, source, base_dir, lines)
    notice = ambient_without_light(config, loaded.problem)
    if notice is not None:
        warn(notice)
    return loaded


def problems_of(exc: pydantic.ValidationError, data: Any, source: str, lines: dict | None = None,
                root: Any = PipelineConfig, at: tuple = ()) -> list[Problem]:
    """``exc``'s errors of ``data`` validated as ``root`` (a model or a union of models), each at
    the field path ``at`` + its own, with the union tags the user never wrote dropped."""
    problems = []
    for err in exc.errors():
        loc = _user_loc(at + tuple(err["loc"]))
        problems.append(Problem(source, format_path(loc), _message(err, loc, data, root, len(at)), line_of(lines or {}, loc)))
    return problems


def _user_loc(loc: tuple) -> tuple:
    """Drop the union tags pydantic inserts after tagged keys and list items of lights."""
    out: list = []
    skip = False
    for i, part in enumerate(loc):
        if skip:
            skip = False
            if isinstance(part, str) and (
                part in MODELS or part in LIGHT_TYPES or _is_source_tag(part) or (out[-1] == "color" and part in _DIFFUSE_TAGS)
                or (out[-1] == "scalar_bar" and part in BAR_TAGS)
            ):
                continue
        out.append(part)
        if part in _TAGGED or (isinstance(part, int) and i > 0 and loc[i - 1] == "lights" and len(out) == 2):
            skip = True
    return tuple(out)


def _is_source_tag(part: str) -> bool:
    return part in SOURCE_TAGS


#: Longest key quoted in a field path (a key as long as the file must not make the message so).
MAX_KEY = 40


def format_path(loc: tuple) -> str:
    """``('objects', 0, 'material')`` → ``objects[0].material``."""
    text = ""
    for part in loc:
        if isinstance(part, int):
            text += f"[{part}]"
            continue
        part = str(part) if len(str(part)) <= MAX_KEY else str(part)[: MAX_KEY - 3] + "..."
        text += f".{part}" if text else part
    return text


def _message(err: dict, loc: tuple, data: Any, root: Any = PipelineConfig, depth: int = 0) -> str:
    kind, ctx, value = err["type"], err.get("ctx", {}), err.get("input")
    if kind == "missing":
        return "required field is missing"
    if kind == "extra_forbidden":
        allowed = _allowed_keys(loc[depth:-1], data, root)  # ``data`` sits at loc[:depth]
        return f"unknown key {short(loc[-1])}" + (f"; expected one of: {', '.join(allowed)}" if allowed else "")
    if kind in ("greater_than_equal", "greater_than", "less_than_equal", "less_than"):
        op = {"greater_than_equal": ">=", "greater_than": ">", "less_than_equal": "<=", "less_than": "<"}[kind]
        bound = next(iter(ctx.values()))
        return f"must be {op} {bound}, got {short(value)}"
    if kind == "literal_error":
        return f"expected {ctx['expected']}, got {short(value)}"
    if kind in ("union_tag_invalid", "union_tag_not_found"):
        return _tag_message(kind, ctx, loc)
    if kind == "too_short" and loc == ("objects",):
        return "a scene needs at least one object"
    if kind == "value_error":
        return str(ctx.get("error", err["msg"]))
    if kind == "finite_number":
        return f"must be a finite number, got {short(value)}"
    if kind == "model_type":  # pydantic names the class; a user wrote a mapping's place
        allowed = _allowed_keys(loc[depth:], data, root)
        return "must be a mapping" + (f" of {', '.join(allowed)}" if allowed else "") + f", got {short(value)}"
    message = err["msg"].replace("Input should be", "must be")
    if value is not None and not isinstance(value, (dict, list)):
        message += f", got {short(value)}"
    return message


def _tag_message(kind: str, ctx: dict, loc: tuple) -> str:
    tag = ctx.get("tag")
    if loc and loc[-1] == "material":
        if kind == "union_tag_not_found":
            return f"a material needs 'model', one of: {', '.join(MODELS)}"
        try:
            get_model(str(tag))
        except ValueError as exc:
            return str(exc)
    if "lights" in loc:
        if kind == "union_tag_not_found":
            return f"a light needs 'type', one of: {', '.join(LIGHT_TYPES)}"
        return f"unknown light type {short(tag)}; choose from {', '.join(LIGHT_TYPES)}"
    return f"expected one of {ctx.get('expected_tags')}"


def _allowed_keys(loc: tuple, data: Any, root: Any = PipelineConfig) -> list[str]:
    """The keys ``root`` accepts at ``loc`` of ``data``, following its own union tags."""
    value = data
    node: Any = _resolve_union(root, value)
    for part in loc:
        value = value[part] if isinstance(value, (dict, list)) and _has(value, part) else None
        node = _field_type(node, part) if isinstance(part, str) else _item_type(node)
        node = _resolve_union(node, value)
        if node is None:
            return []
    if isinstance(node, type) and issubclass(node, pydantic.BaseModel):
        return list(node.model_fields)
    return []


def _has(container, key) -> bool:
    return key in container if isinstance(container, dict) else isinstance(key, int) and 0 <= key < len(container)


def _strip(tp):
    while typing.get_origin(tp) is typing.Annotated:
        registered = next((m for m in tp.__metadata__ if isinstance(m, Registered)), None)
        tp = registered.union() if registered is not None else typing.get_args(tp)[0]
    return tp


def _field_type(model, name: str):
    if isinstance(model, type) and issubclass(model, pydantic.BaseModel) and name in model.model_fields:
        return model.model_fields[name].annotation
    return None


def _item_type(tp):
    tp = _strip(tp)
    args = [a for a in typing.get_args(tp) if a is not type(None)]
    if typing.get_origin(tp) is list:
        return args[0]
    if typing.get_origin(tp) in (typing.Union, getattr(__import__("types"), "UnionType", None)):
        for arg in args:
            if typing.get_origin(_strip(arg)) is list:
                return typing.get_args(_strip(arg))[0]
    return None


def _resolve_union(tp, value):
    tp = _strip(tp)
    if tp is None:
        return None
    args = [_strip(a) for a in typing.get_args(tp) if a is not type(None)]
    if not args or typing.get_origin(tp) in (list, tuple):
        return tp
    models = [a for a in args if isinstance(a, type) and issubclass(a, pydantic.BaseModel)]
    if len(models) == 1:
        return models[0]
    if isinstance(value, dict):
        if "file" in value:  # as the source discriminator decides: a file wins over a primitive
            return next((m for m in models if "file" in m.model_fields), None)
        for model in models:
            for key in ("model", "type", "primitive"):
                field = model.model_fields.get(key)
                if field is not None and value.get(key) in typing.get_args(field.annotation):
                    return model
    return None
