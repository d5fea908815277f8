"""The mark shadepipe leaves in every file it writes, so that the output policy
(:mod:`pipeline.files.outputs`) replaces without ``--force`` only a file shadepipe wrote:

- PNG: a ``tEXt`` chunk (the PNG standard's textual data) ``Software`` = ``shadepipe``, right after IHDR;
- JSON: the object's first key, ``"generator": "shadepipe"``;
- VTK XML (``.vtp``): a field array named ``shadepipe`` (:func:`mark_mesh`, before saving);
- the pipeline files tune and init write: their first line, ``# shadepipe tune`` / ``# shadepipe init``;
- the lobe's CSV: its header, ``theta_out_deg,...``.

A file of the right format without the mark (a user's own PNG, a JSON of another tool) is
someone else's.
"""
from __future__ import annotations

import json
import struct
import zlib

GENERATOR = "shadepipe"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_PNG_TEXT = b"Software\x00" + GENERATOR.encode()
#: The most bytes read to find a mark: a PNG's chunks before its image data, a mesh's XML header.
HEAD_BYTES = 1 << 16
#: The largest JSON file read whole to look for its ``generator`` key (a report is far smaller).
JSON_BYTES = 1 << 24
VTK_FIELD = GENERATOR  # the field array's name


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def marked(data: bytes, suffix: str) -> bytes:
    """``data``, a file of ``suffix`` that shadepipe is about to write, with its mark (PNG and
    JSON; the other formats carry it as they are made)."""
    if suffix == ".png" and data.startswith(PNG_SIGNATURE) and not _png_marked(data):
        end_of_ihdr = len(PNG_SIGNATURE) + 8 + struct.unpack(">I", data[8:12])[0] + 4
        return data[:end_of_ihdr] + _chunk(b"tEXt", _PNG_TEXT) + data[end_of_ihdr:]
    if suffix == ".json":
        value = json.loads(data)
        if isinstance(value, dict) and value.get("generator") != GENERATOR:
            return (json.dumps({"generator": GENERATOR, **value}, indent=2) + "\n").encode()
    return data


def mark_mesh(mesh):
    """``mesh`` (a PyVista dataset) with the field array that marks a VTK XML file as
    shadepipe's, set in place."""
    mesh.field_data[VTK_FIELD] = [1]
    return mesh


def _png_marked(data: bytes) -> bool:
    """Whether the chunks before a PNG's image data hold shadepipe's ``Software`` text."""
    at = len(PNG_SIGNATURE)
    while at + 8 <= len(data):
        length, kind = struct.unpack(">I", data[at:at + 4])[0], data[at + 4:at + 8]
        if kind in (b"IDAT", b"IEND"):
            return False
        if kind == b"tEXt" and data[at + 8:at + 8 + length] == _PNG_TEXT:
            return True
        at += 12 + length
    return False


def _json_marked(data: bytes) -> bool:
    try:
        value = json.loads(data)
    except (ValueError, RecursionError):
        return False
    return isinstance(value, dict) and value.get("generator") == GENERATOR


def _vtk_marked(head: bytes) -> bool:
    fields, piece = head.find(b"<FieldData>"), head.find(b"<Piece")
    header = head[fields:piece if piece >= 0 else len(head)]
    return head.startswith((b"<?xml", b"<VTKFile")) and fields >= 0 and f'Name="{VTK_FIELD}"'.encode() in header


#: How to recognise, from its first bytes (a JSON file: all of it), a file shadepipe wrote.
RECOGNISE = {
    ".png": _png_marked,
    ".json": _json_marked,
    ".vtp": _vtk_marked,
    ".yaml": lambda head: head.startswith((b"# shadepipe tune", b"# shadepipe init")),
    ".yml": lambda head: head.startswith((b"# shadepipe tune", b"# shadepipe init")),
    ".csv": lambda head: head.startswith(b"theta_out_deg,"),
}


def is_ours(path, suffix: str) -> bool:
    """Whether the regular file at ``path`` carries shadepipe's mark for ``suffix``
    (:class:`OSError` when it cannot be read)."""
    with open(path, "rb") as f:
        if suffix == ".json":
            data = f.read(JSON_BYTES + 1)
            return len(data) <= JSON_BYTES and _json_marked(data)
        return RECOGNISE[suffix](f.read(HEAD_BYTES))
