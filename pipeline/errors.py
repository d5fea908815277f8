"""Errors that shadepipe reports to users, as opposed to internal failures."""
from __future__ import annotations

import reprlib
from dataclasses import dataclass

import numpy as np

#: The command line's exit statuses: 0 ok, 1 internal error, 2 invalid input (one line per
#: problem: file, field path, what was expected), 130 interrupted.
EXIT_OK, EXIT_INTERNAL, EXIT_INVALID, EXIT_INTERRUPTED = 0, 1, 2, 130

#: Longest quoted value in a message: a value as long as the file must not make the message so.
MAX_QUOTED = 80

class _Repr(reprlib.Repr):
    """reprlib with NumPy values written as the Python values they hold (``1.0``, not ``np.float64(1.0)``),
    and huge integers by their size."""

    def repr1(self, x, level):
        if isinstance(x, np.generic):
            x = x.item()
        elif isinstance(x, np.ndarray):
            x = x.tolist() if x.size <= 64 else x
        return super().repr1(x, level)

    def repr_int(self, x, level):
        """An integer of more digits than Python writes (4300) as its size: repr() would raise."""
        if x.bit_length() > 4 * MAX_QUOTED:  # more than about 96 digits: cut anyway
            return f"{'a negative' if x < 0 else 'an'} integer of about {int(x.bit_length() * 0.30103) + 1} digits"
        return super().repr_int(x, level)


_repr = _Repr()
_repr.maxlevel, _repr.maxdict, _repr.maxlist, _repr.maxtuple = 3, 4, 6, 6
_repr.maxstring = _repr.maxother = MAX_QUOTED


def short(value: object) -> str:
    """``repr(value)`` cut to about :data:`MAX_QUOTED` characters, for quoting in a message.

    Built by :mod:`reprlib`, so a huge or deeply shared value (a YAML alias bomb) is never
    expanded to be cut.
    """
    return cut(_repr.repr(value))


def cut(text: str) -> str:
    """``text`` cut to :data:`MAX_QUOTED` characters (its end made ``...``) when longer."""
    return text if len(text) <= MAX_QUOTED else text[: MAX_QUOTED - 3] + "..."


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a pipeline file: where it is and what was expected."""

    source: str  # the pipeline file's name, or "<dict>" for a mapping passed from Python
    path: str  # field path, e.g. "objects[0].material.shininess"; "" for the whole file
    message: str
    line: int | None = None

    def __str__(self) -> str:
        """One line, ``file:line field.path: message`` (a message of several lines is joined)."""
        where = self.source if self.line is None else f"{self.source}:{self.line}"
        message = "; ".join(line.strip() for line in self.message.splitlines() if line.strip())
        return f"{where} {self.path}: {message}" if self.path else f"{where}: {message}"


class FileWarning(UserWarning):
    """A located remark about a valid pipeline file (its text is a :class:`Problem`'s line)."""


class PipelineError(ValueError):
    """Invalid user input: a pipeline file, a mesh it names, or a value given from Python.

    Carries every problem found, so a user fixes them all in one pass. The CLI prints one
    line per problem and exits with status 2.
    """

    def __init__(self, problems: list[Problem]):
        self.problems = list(problems)
        super().__init__("\n".join(str(p) for p in self.problems))


class ShaderCompileError(RuntimeError):
    """A composed shader failed to compile or link; carries VTK's compile log."""

    def __init__(self, log: str):
        self.log = log
        super().__init__(f"shader failed to compile:\n{log}")
