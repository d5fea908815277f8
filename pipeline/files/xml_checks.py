"""VTK XML files (``.vtp .vtu .vts .vtr .vti .vtm``): every size they declare bounded by the file.

VTK's XML readers allocate what the tags say before reading a byte of data: a DataArray of 10⁸
components or an extent of 10⁹ aborts (``std::bad_alloc``), 2³² components wraps and hangs, a
zlib header claiming 3·10⁹ blocks aborts, a negative appended offset or one past the end reads
outside the data, a ``.vtm`` index of 10⁹ allocates 10⁹ blocks (measured
2026-12-17, VTK 9.7.2). The tags are read with regular expressions (no XML parser sees raw appended
bytes), every size is held against the file's own size (times :data:`MAX_COMPRESSION_RATIO`
where the file is compressed), and each data block's header against the bytes after it.
"""
from __future__ import annotations

import base64
import binascii
import re
import struct

from pipeline.files.checks import MAX_COMPRESSION_RATIO, FileCheckError, check_promise

XML_SUFFIXES = (".vtp", ".vtu", ".vts", ".vtr", ".vti", ".vtm")
#: Largest component count of one array (VTK's is an int; beyond 2³¹ it wraps).
MAX_COMPONENTS = 2**31 - 1
#: Largest block index in a ``.vtm`` (VTK makes a list of index + 1 blocks).
MAX_BLOCK_INDEX = 100_000

_TAG = re.compile(rb"<([A-Za-z]\w*)((?:\s+[\w:.-]+\s*=\s*\"[^\"]*\")*)\s*/?>")
_ATTR = re.compile(rb'([\w:.-]+)\s*=\s*"([^"]*)"')
_COUNTS = (b"NumberOfPoints", b"NumberOfVerts", b"NumberOfLines", b"NumberOfStrips", b"NumberOfPolys", b"NumberOfCells")


def _int(value: bytes, what: str, low: int = 0, high: int | None = None) -> int:
    try:
        number = int(value)
    except ValueError:
        raise FileCheckError(f"{what}={value.decode('ascii', 'replace')[:40]!r} is not a whole number") from None
    if number < low or (high is not None and number > high):
        bound = f"between {low} and {high}" if high is not None else f"at least {low}"
        raise FileCheckError(f"{what}={number} must be {bound}")
    return number


def _extent_points(value: bytes, what: str) -> tuple[int, int]:
    """The points and cells of an ``Extent``/``WholeExtent`` of six int32 values, lo <= hi per axis."""
    parts = value.split()
    if len(parts) != 6:
        raise FileCheckError(f"{what} must be six whole numbers (x0 x1 y0 y1 z0 z1)")
    bounds = [_int(p, what, -(2**31), 2**31 - 1) for p in parts]
    points = cells = 1
    for axis, lo, hi in zip("xyz", bounds[::2], bounds[1::2]):
        if hi < lo:
            raise FileCheckError(f"{what}'s {axis} range {lo}..{hi} is empty (each axis needs low <= high)")
        points *= hi - lo + 1
        cells *= max(hi - lo, 1)
    return points, cells


def check_xml(data: bytes) -> None:
    """Refuse an XML file whose declared sizes, offsets or block headers do not fit in it."""
    at = data.find(b"<AppendedData")
    head = data if at < 0 else data[:at]
    appended, encoding = memoryview(b""), b"raw"
    if at >= 0:
        encoding = dict(_ATTR.findall(data[at:data.find(b">", at)])).get(b"encoding", b"raw")
        start = data.find(b"_", data.find(b">", at)) + 1
        end = data.rfind(b"</AppendedData>")
        appended = memoryview(data)[start:end if end >= start else len(data)]  # not copied: it may be most of the file
    root = re.search(rb"<VTKFile\b([^>]*)>", head)
    root_attrs = dict(_ATTR.findall(root[1])) if root else {}
    compressed = b"compressor" in root_attrs
    ratio = MAX_COMPRESSION_RATIO if compressed else 1
    word = 8 if root_attrs.get(b"header_type") == b"UInt64" else 4
    order = ">" if root_attrs.get(b"byte_order") == b"BigEndian" else "<"
    size, n_points, n_cells, section = len(data), 0, 0, None
    for tag in _TAG.finditer(head):
        name, attrs = tag[1], dict(_ATTR.findall(tag[2]))
        what = name.decode()
        for key in (b"WholeExtent", b"Extent"):
            if key in attrs:
                points, cells = _extent_points(attrs[key], f"{what} {key.decode()}")
                check_promise(points, 0, size, f"{points} points ({what} {key.decode()})")
                if name == b"Piece":
                    n_points, n_cells = points, cells
        if name == b"Piece" and any(k in attrs for k in _COUNTS):
            counts = {k: _int(attrs.get(k, b"0"), f"Piece {k.decode()}") for k in _COUNTS}
            for key, count in counts.items():
                check_promise(count, 1 / ratio, size, f"{count} {key.decode()[8:].lower()} (Piece {key.decode()})")
            n_points, n_cells = counts[b"NumberOfPoints"], sum(counts.values()) - counts[b"NumberOfPoints"]
        elif name in (b"PointData", b"Points", b"CellData", b"Cells", b"Verts", b"Lines", b"Strips", b"Polys", b"Coordinates"):
            section = name
        elif name in (b"DataSet", b"Block", b"Piece") and b"index" in attrs:
            _int(attrs[b"index"], f"{what} index", 0, MAX_BLOCK_INDEX)
        if name == b"DataArray":
            _check_array(attrs, section, n_points, n_cells, ratio, size)
            if attrs.get(b"format") == b"appended":
                _check_appended(attrs, appended, compressed, word, order, encoding)
            elif attrs.get(b"format") == b"binary":
                text = head[tag.end():head.find(b"<", tag.end())].strip()
                _check_block_header(_b64_prefix(text, "inline"), len(text) * 3 // 4, compressed, word, order, attrs)


def _check_array(attrs: dict, section: bytes | None, n_points: int, n_cells: int, ratio: int, size: int) -> None:
    """Components times the tuples its section holds (points or cells) must fit in the file."""
    label = f"DataArray {attrs.get(b'Name', b'').decode('ascii', 'replace')[:40]!r}"
    components = _int(attrs.get(b"NumberOfComponents", b"1"), f"{label} NumberOfComponents", 1, MAX_COMPONENTS)
    tuples = {b"PointData": n_points, b"Points": n_points, b"CellData": n_cells}.get(section, 1)
    if b"NumberOfTuples" in attrs:
        tuples = _int(attrs[b"NumberOfTuples"], f"{label} NumberOfTuples")
    per_value = 1 / 8 if attrs.get(b"type") == b"Bit" else 1
    check_promise(components * tuples, per_value / ratio, size, f"{components}x{tuples} values ({label})")


def _check_appended(attrs: dict, appended: memoryview, compressed: bool, word: int, order: str, encoding: bytes) -> None:
    """An appended array's offset inside the appended data, and its block header within it."""
    label = f"DataArray {attrs.get(b'Name', b'').decode('ascii', 'replace')[:40]!r} offset"
    offset = _int(attrs.get(b"offset", b""), label)
    if offset >= len(appended):
        raise FileCheckError(f"{label}={offset} is past the end of the appended data ({len(appended)} bytes)")
    rest = appended[offset:]
    if encoding == b"base64":
        _check_block_header(_b64_prefix(bytes(rest[:16]), "appended"), len(rest) * 3 // 4, compressed, word, order, attrs)
    else:
        _check_block_header(bytes(rest[:3 * word]), len(rest), compressed, word, order, attrs)


def _b64_prefix(text: bytes, where: str) -> bytes:
    try:
        return base64.b64decode(text[:16] + b"=" * (-len(text[:16]) % 4))
    except (binascii.Error, ValueError):
        raise FileCheckError(f"an {where} binary DataArray is not base64") from None


def _check_block_header(header: bytes, available: int, compressed: bool, word: int, order: str, attrs: dict) -> None:
    """VTK's block header: uncompressed, one size word; compressed (zlib, lz4, lzma), the block
    count, block size, last block size and one compressed size per block. ``available``: the
    bytes after the header's start."""
    label = f"DataArray {attrs.get(b'Name', b'').decode('ascii', 'replace')[:40]!r}"
    if len(header) < word:
        raise FileCheckError(f"{label}: its data ends before its size header (truncated)")
    first = struct.unpack(order + ("Q" if word == 8 else "I"), header[:word])[0]
    if not compressed:
        if first > available - word:
            raise FileCheckError(f"{label}: its header says {first} bytes, more than the {available - word} after it (truncated)")
        return
    if (3 + first) * word > available:
        raise FileCheckError(f"{label}: its compression header claims {first} blocks, more than the {available} bytes "
                             "after it can describe (corrupt)")


def block_files(data: bytes) -> list[str]:
    """The files a ``.vtm`` names (its ``DataSet`` tags' ``file`` attributes)."""
    return [attrs[b"file"].decode("utf-8", "replace") for tag in _TAG.finditer(data)
            if tag[1] == b"DataSet" and b"file" in (attrs := dict(_ATTR.findall(tag[2])))]
