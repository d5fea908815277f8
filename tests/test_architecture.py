"""The package layout as the README's architecture section draws it, checked on the source.

Each subpackage's ``__init__`` docstring ends with a ``May import:`` line naming the packages
below it; every import in the package (function-level ones included) must stay inside the
package or go to one of those. Within a package the modules import without cycles, no private
name crosses a module boundary, and no module grows past :data:`MAX_LINES`.
"""
from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
OURS = ("pipeline", "filters")
#: A module longer than this holds more than one job (README, "Architecture").
MAX_LINES = 400


def _module_name(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for top in OURS for p in sorted((ROOT / top).rglob("*.py"))}
#: The layers: pipeline's subpackages and the filters package beside it.
PACKAGES = sorted(name for name, path in MODULES.items() if path.name == "__init__.py" and name.count(".") == 1) + ["filters"]


def _imports(path: Path) -> list[tuple[str, list[str], int]]:
    """(module imported, names taken from it, line) for every import of ours in the file."""
    name = _module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found += [(a.name, [], node.lineno) for a in node.names if a.name.split(".")[0] in OURS]
        elif isinstance(node, ast.ImportFrom):
            module = node.module or ""
            if node.level:  # relative: resolve against this module's package
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                module = ".".join(base + ([module] if module else []))
            if module.split(".")[0] not in OURS:
                continue
            names = [a.name for a in node.names]
            submodules = [f"{module}.{n}" for n in names if f"{module}.{n}" in MODULES]
            found += [(m, [], node.lineno) for m in submodules]
            rest = [n for n in names if f"{module}.{n}" not in MODULES]
            if rest:  # ``from package import submodule`` imports the submodule, not the package's names
                found.append((module, rest, node.lineno))
    return found


def _owner(module: str) -> str:
    """The subpackage (or top-level module) a module belongs to: ``pipeline.scene``, ``pipeline.cli``, ``filters``."""
    parts = module.split(".")
    return ".".join(parts[:2]) if parts[0] == "pipeline" else parts[0]


def _allowed(package: str) -> list[str]:
    doc = ast.get_docstring(ast.parse(MODULES[package].read_text())) or ""
    match = re.search(r"May import:\s*(.*)", doc, re.S)
    assert match, f"{package}'s docstring has no 'May import:' line"
    return [] if match.group(1).strip().rstrip(".") == "nothing of ours" else re.findall(r"[a-z_.]+[a-z_]", match.group(1))


@pytest.mark.parametrize("package", PACKAGES)
def test_a_package_imports_only_what_its_docstring_allows(package):
    allowed = set(_allowed(package))
    wrong = []
    for name, path in MODULES.items():
        if _owner(name) != package:
            continue
        for module, _names, line in _imports(path):
            if _owner(module) != package and _owner(module) not in allowed and module not in allowed:
                wrong.append(f"{path.relative_to(ROOT)}:{line} imports {module}")
    assert not wrong, "\n".join(wrong)


def test_the_packages_form_layers():
    """The allowed imports have no cycle: every package sits above all it may import."""
    graph = {p: set(_allowed(p)) for p in PACKAGES}
    order, state = [], {}

    def visit(p, trail):
        if state.get(p) == "done":
            return
        assert state.get(p) != "open", f"packages import in a cycle: {' -> '.join(trail + [p])}"
        state[p] = "open"
        for q in graph.get(p, ()):
            visit(_owner(q), trail + [p])
        state[p] = "done"
        order.append(p)

    for p in PACKAGES:
        visit(p, [])


def test_no_module_imports_in_a_cycle():
    """Module by module, function-level imports included (the facade ``pipeline`` aside)."""
    graph = {name: {m for m, _, _ in _imports(path) if m in MODULES and m != "pipeline"} for name, path in MODULES.items()}
    index, low, stack, cycles, counter = {}, {}, [], [], [0]

    def strongconnect(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        for w in graph[v]:
            if w not in index:
                strongconnect(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                cycles.append(sorted(component))

    for v in graph:
        if v not in index:
            strongconnect(v)
    # a package's __init__ re-exporting its modules is not a cycle with them unless they import it back
    assert not cycles, cycles


def test_errors_import_nothing_of_ours():
    assert _imports(MODULES["pipeline.errors"]) == []


def test_only_the_command_line_imports_the_facade():
    users = [f"{path.relative_to(ROOT)}:{line}" for name, path in MODULES.items() if name not in ("pipeline", "pipeline.cli")
             for module, _, line in _imports(path) if module == "pipeline"]
    assert not users, users


def test_only_the_command_line_imports_the_verbs():
    """The verbs sit above every other package and below cli.py: nothing else reaches up to them."""
    users = [f"{path.relative_to(ROOT)}:{line}" for name, path in MODULES.items() if _owner(name) not in ("pipeline.verbs", "pipeline.cli")
             for module, _, line in _imports(path) if _owner(module) == "pipeline.verbs"]
    assert not users, users


def test_the_command_line_only_dispatches():
    """cli.py builds the parser from the registry and runs a verb; every verb's body is in pipeline/verbs."""
    imported = {_owner(module) for module, _, _ in _imports(MODULES["pipeline.cli"])}
    assert imported <= {"pipeline", "pipeline.errors", "pipeline.verbs"}, imported


def test_every_verb_module_is_registered():
    """A module of pipeline/verbs with ``add_arguments``, ``plan`` and ``run`` is in VERBS (else no
    command reaches it), and every registered verb has the whole protocol."""
    from pipeline.verbs import VERBS

    protocol = {"add_arguments", "plan", "run"}
    for name, path in MODULES.items():
        if name.startswith("pipeline.verbs."):
            defined = {node.name for node in ast.parse(path.read_text()).body if isinstance(node, ast.FunctionDef)}
            if protocol <= defined:
                assert name in {verb.__name__ for verb in VERBS.values()}, f"{name} is a verb missing from VERBS"
    for verb in VERBS.values():
        missing = [a for a in sorted(protocol | {"HELP", "DESCRIPTION"}) if not hasattr(verb, a)]
        assert not missing, f"{verb.__name__} lacks {missing}"


def test_no_private_name_crosses_a_module_boundary():
    wrong = []
    for name, path in MODULES.items():
        tree = ast.parse(path.read_text())
        imported = set()
        for module, names, line in _imports(path):
            for n in names:
                if n.startswith("_"):
                    wrong.append(f"{path.relative_to(ROOT)}:{line} imports {module}.{n}")
                imported.add(n)
        for node in ast.walk(tree):
            if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in imported:
                if node.attr.startswith("_") and not node.attr.startswith("__"):
                    wrong.append(f"{path.relative_to(ROOT)}:{node.lineno} reads {node.value.id}.{node.attr}")
    assert not wrong, "\n".join(wrong)


@pytest.mark.parametrize("name", sorted(MODULES))
def test_a_module_holds_one_job(name):
    lines = len(MODULES[name].read_text().splitlines())
    assert lines <= MAX_LINES, f"{name} has {lines} lines: split it by job"
