"""What a verb will write, checked in one place before any work, and the writer it writes with.

A verb's ``plan(args)`` returns a :class:`Plan`: the scene's inputs and, in the order the check
reads them, every :class:`Output` (a file, its suffix, what it may replace), every
:class:`Folder` (``-o DIR``) and every :class:`Check` of its own. :func:`prepare` runs the one
output policy of :mod:`pipeline.files.outputs` over them, stops at the first refusal (one line,
``WHERE: WHY``) and then makes the folders; only then does the verb's ``run`` start.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Union

from pipeline.files.outputs import OutputError, make_folder, output_folder_problem, output_problem, write_bytes


class Refused(Exception):
    """A command line that cannot run (clashing outputs, a bad option): its one line, exit 2."""


@dataclass(frozen=True)
class Output:
    """One file a verb will write. ``where`` names it in messages (``-o out.png``); ``suffix`` is
    the only extension it may have; an existing regular file of another content is replaced only
    with ``force`` (the verb's ``--force``); ``folder_made``: the verb makes its missing folder;
    ``replaces_own`` False: any existing file only with ``force``."""

    path: Path
    where: str
    suffix: str = ".png"
    force: bool = False
    folder_made: bool = False
    replaces_own: bool = True

    def problem(self, inputs: list[Path]) -> str | None:
        return output_problem(self.path, inputs, self.force, self.suffix, self.folder_made, self.replaces_own)


@dataclass(frozen=True)
class Folder:
    """An output folder (``-o DIR``), made if missing: before any work, or, with ``made_first``
    False, by the verb as it writes (so a run that fails leaves no folder)."""

    text: str
    where: str
    made_first: bool = True

    def problem(self, inputs: list[Path]) -> str | None:
        return output_folder_problem(self.text)


@dataclass(frozen=True)
class Check:
    """A refusal of the verb's own (``lobe --csv`` onto one of its plots), asked in its place
    among the outputs: ``problem_of()`` gives the reason, or None."""

    where: str
    problem_of: Callable[[], str | None]

    def problem(self, inputs: list[Path]) -> str | None:
        return self.problem_of()


Planned = Union[Output, Folder, Check]


@dataclass(kw_only=True)
class Plan:
    """Everything a verb will write (``outputs``, in the order they are checked) and the inputs
    none of them may be. A verb's own plan adds what it found while planning (the loaded file)."""

    outputs: list[Planned]
    inputs: list[Path]
    created: list[Path] = field(default_factory=list)  # files this run made that were not there before

    def write(self, path: str | os.PathLike, data: bytes) -> Path:
        """Write ``data`` to ``path`` atomically, never over one of the inputs."""
        new = not os.path.lexists(path)
        written = write_bytes(path, data, self.inputs)
        if new:
            self.created.append(Path(path))
        return written

    def remove_created(self) -> int:
        """Remove the files this run created (an interrupted verb leaves none of its new files
        behind; a file it replaced is the new one); how many were removed."""
        removed = 0
        for path in self.created:
            try:
                os.unlink(path)
                removed += 1
            except OSError:
                pass
        self.created.clear()
        return removed


def yaml_suffix(path: str) -> str:
    """The suffix a pipeline file written to ``path`` must have: its own when .yaml or .yml, else .yaml."""
    suffix = Path(path).suffix.lower()
    return suffix if suffix in (".yaml", ".yml") else ".yaml"


def refusal(outputs: list[Planned], inputs: list[Path]) -> str | None:
    """The first of ``outputs`` the policy refuses, as its one line; None when all may be written."""
    for item in outputs:
        problem = item.problem(inputs)
        if problem:
            return f"{item.where}: {problem}"
    return None


def prepare(plan: Plan) -> str | None:
    """Check everything the plan will write, then make the folders it writes into; the first
    refusal as one line, or None when the verb may start."""
    problem = refusal(plan.outputs, plan.inputs)
    if problem:
        return problem
    for folder in plan.outputs:
        if isinstance(folder, Folder) and folder.made_first:
            try:
                make_folder(folder.text)
            except OutputError as exc:
                return f"{folder.where}: {exc}"
    return None
