"""The mutation campaign's list: small, realistic mistakes, each a source edit with a name, and
the tests that cover each file they touch (:data:`COVERAGE`). ``benchmarks/mutations.py`` applies
them one at a time to a scratch copy of the tree and reports which test kills each.

One module an area; each holds ``MUTATIONS`` (a list of :class:`Mutation`) and ``COVERAGE``
(source path → the test files to run when that file is mutated, fastest first).
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Mutation:
    """``old`` (found exactly once in ``path``) replaced by ``new``: what a hurried edit could
    leave behind. ``name`` says what it breaks, as a user would see it."""

    name: str
    path: str
    old: str
    new: str


#: Mutations the last full campaign left alive (benchmarks/RESULTS.md): a test that kills each is
#: open work. CI's rotating share leaves them out; the full campaign still tries them.
KNOWN_SURVIVORS: frozenset[str] = frozenset({
    "extract_surface: VTK's geometry filter instead of the dataset surface filter PyVista shows",
    "G-buffer: a cell array's face id truncated, not rounded (a face takes its neighbour's colour)",
    'compare, textures: a pixel counts for an object that covers only part of it',
    'header promises held to physical memory only (RLIMIT_AS ignored)',
    "XML check: an uncompressed block's size may run one header word past the file",
    "XML check: an uncompressed file's sizes allowed the compression ratio",
    "XML check: a cell array's tuples not counted (one tuple assumed)",
    'XML check: a compression header may claim one block more than the bytes describe',
})


def _areas():
    from benchmarks.mistakes import composer, detail, filters, hostile, lighting, lights, outputs, spectral

    return (lighting, lights, composer, detail, spectral, filters, outputs, hostile)


def all_mutations() -> list[Mutation]:
    return [m for area in _areas() for m in area.MUTATIONS]


def coverage() -> dict[str, list[str]]:
    merged: dict[str, list[str]] = {}
    for area in _areas():
        for path, tests in area.COVERAGE.items():
            merged.setdefault(path, [])
            merged[path] += [t for t in tests if t not in merged[path]]
    return merged
