"""OBJ files: every face and line corner names a vertex, texture coordinate and normal that
exist. VTK's OBJ reader indexes its lists with them unchecked: a ``vt`` or ``vn`` index past
the end reads past the array (a segfault, or garbage where the heap allows; measured
2026-12-17), so the file is checked before it reads it."""
from __future__ import annotations

import re

import numpy as np

from pipeline.errors import cut
from pipeline.files.checks import FileCheckError

_KINDS = ((b"v", "vertex", "vertices"), (b"vt", "texture coordinate", "texture coordinates"), (b"vn", "normal", "normals"))
#: Most digits of an index read as a number (int64 holds 18 of any value); longer ones name no vertex.
_MAX_DIGITS = 18
#: A corner ``v``, ``v/vt``, ``v//vn`` or ``v/vt/vn``.
_CORNER = re.compile(rb"(-?\d+)(?:/(-?\d*))?(?:/(-?\d*))?")


def check_obj(data: bytes) -> None:
    """Refuse corner indices of 0 or beyond the lists they index (negative ones count from the end)."""
    counts = [len(re.findall(rb"^[ \t]*%s[ \t]" % kind, data, re.M)) for kind, _, _ in _KINDS]
    elements = b" ".join(re.findall(rb"^[ \t]*[fl][ \t]+([^\n#]*)", data, re.M))
    corners = _CORNER.findall(elements)
    if not corners:
        return
    columns = np.array(corners, dtype=np.bytes_)
    for column, (count, (_, what, plural)) in zip(columns.T, zip(counts, _KINDS)):
        given = column[column != b""]
        if not given.size:
            continue
        huge = np.char.str_len(np.char.lstrip(given, b"-")) > _MAX_DIGITS  # past int64: exists nowhere
        indices = np.where(huge, b"0", given).astype(np.int64)
        bad = huge | (indices == 0) | (indices > count) | (indices < -count)
        if bad.any():
            first = cut(given[bad][0].decode())
            raise FileCheckError(f"{int(bad.sum())} face corner(s) name a {what} that does not exist, the first "
                                 f"{first} (the file has {count} {plural}: indices 1..{count})")
