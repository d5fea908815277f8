"""YAML loading that remembers the line of every key and list item, for error messages."""
from __future__ import annotations

import re
import sys
from typing import Any

import yaml

from pipeline.errors import short

Path_ = tuple[str | int, ...]


#: Deepest nesting of mappings and lists accepted (a pipeline file needs about 8 levels);
#: PyYAML's composer recurses per level and would exhaust Python's stack near 300.
MAX_DEPTH = 64
#: Most values a file may expand to through its aliases (a "billion laughs" file of 500
#: bytes expands to 10⁹); a pipeline file has a few hundred.
MAX_EXPANDED_VALUES = 100_000


class RefusedYAML(yaml.MarkedYAMLError):
    """Valid YAML that a pipeline file must not be (too deep, an alias bomb, a non-string key, a
    number too large); ``path`` is the field it is at, where it is one value."""

    path: Path_ = ()


class _TooLarge(RefusedYAML):
    """An integer no float holds, at ``node``."""

    def __init__(self, node: yaml.Node):
        digits = sum(c.isdigit() for c in node.value)
        super().__init__(None, None, f"a number too large: {short(node.value)} ({digits} digits; a number is at most "
                         f"{sys.float_info.max:.3g})", node.start_mark)
        self.node = node


class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that rejects a key given twice in one mapping (YAML allows the last to win),
    keys that are not strings, nesting deeper than :data:`MAX_DEPTH`, integers too large for a
    float; merge keys (``<<``) work."""

    def __init__(self, stream):
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent, index):
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                raise RefusedYAML(None, None, f"nested deeper than {MAX_DEPTH} levels", self.peek_event().start_mark)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def construct_mapping(self, node, deep=False):
        own = {id(key_node) for key_node, _ in node.value}
        if isinstance(node, yaml.MappingNode):
            self.flatten_mapping(node)  # merge keys: merged entries come first, so the file's own win
        seen: dict[Any, int] = {}
        for key_node, _ in node.value:
            if not isinstance(key_node, yaml.ScalarNode):
                raise RefusedYAML(None, None, f"keys must be strings, got a {key_node.id}", key_node.start_mark)
            if key_node.tag != "tag:yaml.org,2002:str":
                kind = key_node.tag.rsplit(":", 1)[-1]
                message = f"keys must be strings, got {short(key_node.value)} (read as {kind}; quote it)"
                raise RefusedYAML(None, None, message, key_node.start_mark)
            key = key_node.value
            if id(key_node) not in own:
                continue  # merged in: a key the file's own entries may override
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {short(key)} (first on line {seen[key] + 1})", key_node.start_mark
                )
            seen[key] = key_node.start_mark.line
        return super().construct_mapping(node, deep=deep)


    def construct_yaml_int(self, node):
        """An integer, refused when no float holds it (every number of a pipeline file is used as
        one): Python would refuse to read one of more than 4300 digits with a traceback."""
        try:
            value = super().construct_yaml_int(node)
            float(value)
        except (ValueError, OverflowError):
            raise _TooLarge(node) from None
        return value


_UniqueKeyLoader.add_constructor("tag:yaml.org,2002:int", _UniqueKeyLoader.construct_yaml_int)

# YAML 1.1 (PyYAML) reads 1e-3 and 5E2 as strings; YAML 1.2 and JSON read them as numbers.
_UniqueKeyLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
        |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
        |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list("-+0123456789."),
)


def load_yaml_with_lines(text: str) -> tuple[Any, dict[Path_, int]]:
    """Parse YAML (or JSON) text; return the data and a map from field path to 1-based line."""
    loader = _UniqueKeyLoader(text)
    try:  # parsed once: the node tree gives the lines, and is then constructed into the data
        node = loader.get_single_node()
        if node is not None:
            _check_expansion(node)
        lines: dict[Path_, int] = {}
        paths: dict[int, Path_] = {}
        if node is not None:
            _walk(node, (), lines, paths)
        try:
            data = loader.construct_document(node) if node is not None else None
        except _TooLarge as exc:
            exc.path = paths.get(id(exc.node), ())
            raise
    finally:
        loader.dispose()
    return data, lines


def _check_expansion(root: yaml.Node) -> None:
    """Refuse a document whose aliases expand to more than :data:`MAX_EXPANDED_VALUES` values.

    Counted per node once (memoised), so an alias bomb is measured without being expanded.
    """
    sizes: dict[int, int] = {}

    def size(node: yaml.Node) -> int:
        if id(node) not in sizes:
            sizes[id(node)] = 1  # a node met again inside itself (a recursive alias) counts once
            children = node.value if isinstance(node, yaml.SequenceNode) else (
                [n for pair in node.value for n in pair] if isinstance(node, yaml.MappingNode) else [])
            sizes[id(node)] = min(1 + sum(size(c) for c in children), MAX_EXPANDED_VALUES + 1)
        return sizes[id(node)]

    if size(root) > MAX_EXPANDED_VALUES:
        raise RefusedYAML(None, None, f"its aliases expand to more than {MAX_EXPANDED_VALUES} values", root.start_mark)


def _walk(node: yaml.Node, path: Path_, lines: dict[Path_, int], paths: dict[int, Path_]) -> None:
    """Record the line of every field path in ``lines``, and the path of every node (by id) in ``paths``."""
    if id(node) in paths:  # an alias: its lines were recorded where it was defined
        return
    paths[id(node)] = path
    lines.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        for key_node, value_node in node.value:
            if not isinstance(key_node, yaml.ScalarNode):  # refused when the data is constructed
                continue
            child = path + (key_node.value,)
            lines[child] = key_node.start_mark.line + 1
            _walk(value_node, child, lines, paths)
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            _walk(item, path + (i,), lines, paths)


def line_of(lines: dict[Path_, int], path: Path_) -> int | None:
    """The line of ``path``, or of its nearest ancestor present in the file."""
    for end in range(len(path), -1, -1):
        if path[:end] in lines:
            return lines[path[:end]]
    return None
