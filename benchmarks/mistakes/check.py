"""Check one area module of the list (cheap, no tests run): every ``old`` occurs exactly once in
its file, ``new`` differs and the mutated Python still compiles, names are unique, every path
has a COVERAGE entry and every listed test file exists.

Run: ``python3 -m benchmarks.mistakes.check [AREA ...]`` from the repository root.
"""
from __future__ import annotations

import importlib
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def problems(module) -> list[str]:
    found, names = [], set()
    for m in module.MUTATIONS:
        where = f"{m.name!r} ({m.path})"
        if m.name in names:
            found.append(f"{where}: name used twice")
        names.add(m.name)
        file = ROOT / m.path
        if not file.is_file():
            found.append(f"{where}: no such file")
            continue
        text = file.read_text()
        count = text.count(m.old)
        if count != 1:
            found.append(f"{where}: old text found {count} times (want 1)")
        if m.old == m.new:
            found.append(f"{where}: new equals old")
        if count == 1 and m.path.endswith(".py"):
            try:
                compile(text.replace(m.old, m.new), m.path, "exec")
            except SyntaxError as exc:
                found.append(f"{where}: the mutated file does not compile ({exc})")
        if m.path not in module.COVERAGE:
            found.append(f"{where}: no COVERAGE entry for {m.path}")
    for path, tests in module.COVERAGE.items():
        for t in tests:
            if not (ROOT / t).is_file():
                found.append(f"COVERAGE[{path!r}]: no test file {t}")
    return found


def main(areas: list[str]) -> int:
    bad = 0
    for area in areas:
        module = importlib.import_module(f"benchmarks.mistakes.{area}")
        for p in problems(module):
            print(f"{area}: {p}")
            bad += 1
        print(f"{area}: {len(module.MUTATIONS)} mutations, {len(module.COVERAGE)} files covered")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:] or ["lighting", "lights", "composer", "detail", "spectral", "filters", "outputs", "hostile"]))
