"""File names made from labels a user chose (object names, ``objects[3]``)."""
from __future__ import annotations

#: Longest stem taken from a label, so a long name still leaves room for the rest of the file name.
MAX_STEM = 100


def file_stem(label: str) -> str:
    """``label`` with only letters, digits, ``-`` and ``_`` (anything else becomes ``_``), cut
    to :data:`MAX_STEM` characters: safe in a file name on every platform."""
    return "".join(ch if ch.isalnum() or ch in "-_" else "_" for ch in label)[:MAX_STEM]
