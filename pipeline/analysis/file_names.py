"""File names made from labels a user chose (object names, ``objects[3]``)."""
from __future__ import annotations

from collections import Counter

#: Longest stem taken from a label, so a long name still leaves room for the rest of the file name.
MAX_STEM = 100


def file_stem(label: str) -> str:
    """``label`` with only letters, digits, ``-`` and ``_`` (anything else becomes ``_``), cut
    to :data:`MAX_STEM` characters: safe in a file name on every platform."""
    return "".join(ch if ch.isalnum() or ch in "-_" else "_" for ch in label)[:MAX_STEM]


def unique_stems(labels: list[str]) -> list[str]:
    """A :func:`file_stem` per label, none two alike even on a case-blind file system: a stem
    that several labels share (``a b`` and ``a/b``) gets its object's index, ``a_b-0``, ``a_b-1``."""
    stems = [file_stem(label) for label in labels]
    shared = Counter(s.casefold() for s in stems)
    used: set[str] = set()
    out = []
    for i, stem in enumerate(stems):
        name = stem if shared[stem.casefold()] == 1 else f"{stem}-{i}"
        while name.casefold() in used:  # a label that already reads like another's indexed stem
            name += "_"
        used.add(name.casefold())
        out.append(name)
    return out
