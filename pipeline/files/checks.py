"""Checks on files before anything reads them: regular files only, headers that match the size.

VTK's PLY, legacy and XML readers (and pymeshlab's OFF reader) trust their headers: a truncated binary PLY or a face index
far past the points segfaults, a header claiming 2e9 faces aborts (``bad_alloc``) and a legacy
``.vtk`` declaring 2e9 points allocates them (FACTS.md, "Measured 2026-12-14"). These
functions read the file themselves, bounded by its real size, and raise :class:`FileCheckError`
saying what is wrong, so that a reader only ever sees a file whose header tells the truth.
"""
from __future__ import annotations

import os
import re
import resource
import stat
from pathlib import Path

import numpy as np

#: Largest pipeline file read (a scene description; meshes live in their own files).
MAX_PIPELINE_FILE_BYTES = 4 * 2**20
#: zlib's largest compression ratio: an XML file's compressed data cannot hold more than this.
MAX_COMPRESSION_RATIO = 1032
#: A reader needs several times the bytes a header promises (its arrays, then VTK's copies).
READER_MEMORY_FACTOR = 4


class FileCheckError(ValueError):
    """A file that must not be handed to a reader; the message says why (the caller names the file)."""


class FileMissing(FileCheckError):
    """The file does not exist."""


def regular_file_size(path: Path, what: str = "file") -> int:
    """The size of ``path``, a regular file (symlinks followed); else :class:`FileCheckError`.

    Refuses directories, devices (``/dev/zero`` would be read without end), FIFOs (a read
    would block) and symlink loops.
    """
    try:
        st = os.stat(path)
    except FileNotFoundError:
        raise FileMissing(f"{what} not found") from None
    except OSError as exc:  # ELOOP (a symlink loop), EACCES, ENAMETOOLONG, ...
        raise FileCheckError(f"cannot open the {what}: {exc.strerror or exc}") from None
    except ValueError:  # the OS cannot even be asked
        raise FileCheckError(f"the {what}'s name contains a NUL byte") from None
    if stat.S_ISDIR(st.st_mode):
        raise FileCheckError(f"the {what} is a directory")
    if not stat.S_ISREG(st.st_mode):
        raise FileCheckError(f"the {what} is not a regular file (a device, FIFO or socket)")
    return st.st_size


def read_bounded(path: Path, limit: int, what: str) -> bytes:
    """The bytes of regular file ``path``, refusing one larger than ``limit``."""
    size = regular_file_size(path, what)
    if size > limit:
        raise FileCheckError(f"the {what} is {size} bytes; at most {limit} are read")
    try:
        with open(path, "rb") as f:
            return f.read(limit + 1)[:limit]
    except OSError as exc:
        raise FileCheckError(f"cannot read the {what}: {exc.strerror or exc}") from None


def check_mesh_file(path: Path) -> None:
    """Refuse a mesh file a VTK reader would crash on or allocate without bound for."""
    size = regular_file_size(path, "mesh file")
    suffix = path.suffix.lower()
    if size == 0:
        raise FileCheckError("the mesh file is empty")
    if suffix == ".ply":
        _check_ply(path.read_bytes())
    elif suffix == ".vtk":
        _check_legacy_vtk(path.read_bytes())
    elif suffix in (".vtp", ".vtu", ".vts", ".vtr", ".vti", ".vtm"):
        _check_xml(path.read_bytes())
    elif suffix == ".off":
        _check_off(path.read_bytes())


def _check_promise(values: int, bytes_each: float, size: int, what: str) -> None:
    """``values`` promised by a header, at least ``bytes_each`` bytes each, must fit in ``size``
    bytes and (as the reader's arrays) in the memory this process may use."""
    if values * bytes_each > size:
        raise FileCheckError(f"the header promises {what}, more than the file's {size} bytes can hold (truncated or corrupt)")
    if values * 8 * READER_MEMORY_FACTOR > _memory_limit():
        raise FileCheckError(f"the header promises {what}, more than this machine's memory can hold")


def _memory_limit() -> int:
    """Bytes this process may allocate: physical memory, or less under ``RLIMIT_AS``."""
    physical = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    return physical if soft == resource.RLIM_INFINITY else min(physical, soft)


# -- PLY ------------------------------------------------------------------------------------

_PLY_TYPES = {
    "char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
    "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
    "float": "f4", "float32": "f4", "double": "f8", "float64": "f8",
}


def _check_ply(data: bytes) -> None:
    """Walk a PLY body against its header: every record present, face indices in range."""
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise FileCheckError("not a PLY file (no 'ply' ... 'end_header' header)")
    body_start = data.find(b"\n", end)
    if body_start < 0:
        raise FileCheckError("the PLY header is not followed by data")
    header = data[:end].decode("ascii", "replace").splitlines()
    body = data[body_start + 1:]
    fmt, elements = _ply_header(header)
    n_vertices = next((count for name, count, _ in elements if name == "vertex"), 0)
    if fmt == "ascii":
        _walk_ply_ascii(body, elements, n_vertices)
    else:
        _walk_ply_binary(body, elements, n_vertices, "<" if fmt == "binary_little_endian" else ">")


def _ply_header(lines: list[str]) -> tuple[str, list[tuple[str, int, list[tuple]]]]:
    fmt = None
    elements: list[tuple[str, int, list[tuple]]] = []
    for number, line in enumerate(lines, 1):
        words = line.split()
        if not words or words[0] in ("ply", "comment", "obj_info"):
            continue
        if words[0] == "format" and len(words) == 3 and words[1] in ("ascii", "binary_little_endian", "binary_big_endian"):
            fmt = words[1]
        elif words[0] == "element" and len(words) == 3 and words[2].isdigit():
            elements.append((words[1], int(words[2]), []))
        elif words[0] == "property" and elements and len(words) == 3 and words[1] in _PLY_TYPES:
            elements[-1][2].append((words[2], _PLY_TYPES[words[1]]))
        elif (words[0] == "property" and elements and len(words) == 5 and words[1] == "list"
              and words[2] in _PLY_TYPES and words[3] in _PLY_TYPES):
            if _PLY_TYPES[words[2]][0] == "f":
                raise FileCheckError(f"PLY header line {number}: a list's count must be an integer type "
                                     f"(uchar, int, ...), got {words[2]}")
            elements[-1][2].append((words[4], _PLY_TYPES[words[2]], _PLY_TYPES[words[3]]))
        else:
            raise FileCheckError(f"PLY header line {number} is not understood: {line[:80]!r}")
    if fmt is None:
        raise FileCheckError("the PLY header has no valid 'format' line")
    return fmt, elements


def _check_indices(name: str, prop: str, values: np.ndarray, n_vertices: int) -> None:
    if name == "face" and prop in ("vertex_indices", "vertex_index") and values.size:
        if values.min() < 0 or values.max() >= n_vertices:
            bad = int(np.count_nonzero((values < 0) | (values >= n_vertices)))
            raise FileCheckError(f"{bad} face corner(s) refer to points that do not exist (the file has {n_vertices} points)")


def _walk_ply_ascii(body: bytes, elements, n_vertices: int) -> None:
    tokens = body.split()
    at = 0
    for name, count, props in elements:
        _check_promise(count * len(props), 2, len(body) + 1, f"{count} {name} records")
        if all(len(p) == 2 for p in props):
            at += count * len(props)
        else:
            at = _ascii_lists(tokens, at, name, count, props, n_vertices)
        if at > len(tokens):
            raise FileCheckError(f"the PLY file ends inside its {name} records (truncated)")


def _ascii_lists(tokens: list[bytes], at: int, name: str, count: int, props, n_vertices: int) -> int:
    """Walk ``count`` ASCII records holding list properties; returns the token after them.

    Fast path: records whose lists all have the first record's lengths are one 2D array of
    tokens; otherwise record by record.
    """
    truncated = FileCheckError(f"the PLY file ends inside its {name} records (truncated)")
    columns, pos = [], at  # (first column, list length) of each list property, in the first record
    for prop in props:
        if len(prop) == 3:
            if pos >= len(tokens) or not tokens[pos].isdigit():
                raise truncated if pos >= len(tokens) else FileCheckError(f"a {name} list length in the PLY file is not a count")
            columns.append((pos - at, int(tokens[pos])))
            pos += 1 + columns[-1][1]
        else:
            pos += 1
    width = pos - at
    if count and at + count * width <= len(tokens):
        table = np.array(tokens[at:at + count * width]).reshape(count, width)
        if all((table[:, c] == str(n).encode()).all() for c, n in columns):
            for (c, n), prop in zip(columns, (p for p in props if len(p) == 3)):
                _check_indices(name, prop[0], _ints(table[:, c + 1:c + 1 + n], name), n_vertices)
            return at + count * width
    for _ in range(count):
        for prop in props:
            if len(prop) == 2:
                at += 1
                continue
            if at >= len(tokens):
                raise truncated
            n = int(_ints(np.array(tokens[at:at + 1]), name)[0])
            values = _ints(np.array(tokens[at + 1:at + 1 + n]), name) if n > 0 else np.empty(0, dtype=np.int64)
            if n < 0 or values.size != n:
                raise truncated
            _check_indices(name, prop[0], values, n_vertices)
            at += 1 + n
    return at


def _ints(tokens: np.ndarray, name: str) -> np.ndarray:
    try:
        return tokens.astype(np.int64).ravel()
    except (ValueError, OverflowError):
        raise FileCheckError(f"a {name} list in the PLY file is not made of integers") from None


def _walk_ply_binary(body: bytes, elements, n_vertices: int, order: str) -> None:
    at = 0
    for name, count, props in elements:
        if all(len(p) == 2 for p in props):
            record = sum(np.dtype(p[1]).itemsize for p in props)
            _check_promise(count * max(record, 1), 1, len(body) - at, f"{count} {name} records of {record} bytes")
            at += count * record
            continue
        _check_promise(count, 1, len(body) - at, f"{count} {name} records")
        at = _walk_binary_lists(body, at, name, count, props, n_vertices, order)
    if at > len(body):
        raise FileCheckError("the PLY file is shorter than its header says (truncated)")


def _walk_binary_lists(body: bytes, at: int, name: str, count: int, props, n_vertices: int, order: str) -> int:
    """Walk ``count`` records holding list properties; returns the offset after them.

    Fast path: records whose lists all have the first record's lengths are read as one
    structured array; otherwise record by record.
    """
    lengths, offset = [], at
    for prop in props:  # the first record's list lengths
        if len(prop) == 3:
            if offset + np.dtype(prop[1]).itemsize > len(body):
                raise FileCheckError(f"the PLY file ends inside its {name} records (truncated)")
            lengths.append(int(np.frombuffer(body, order + prop[1], 1, offset)[0]))
            if not 0 <= lengths[-1] <= len(body):  # a count of 2³¹ and more cannot be in the file
                raise FileCheckError(f"the PLY file ends inside its {name} records (a list of {lengths[-1]} items)")
            offset += np.dtype(prop[1]).itemsize + lengths[-1] * np.dtype(prop[2]).itemsize
        else:
            offset += np.dtype(prop[1]).itemsize
    fields = []
    for i, prop in enumerate(props):
        if len(prop) == 2:
            fields.append((f"s{i}", order + prop[1]))
        else:
            n = lengths[sum(len(p) == 3 for p in props[:i])]
            fields += [(f"n{i}", order + prop[1]), (f"v{i}", order + prop[2], (n,))]
    dtype = np.dtype(fields)
    if dtype.itemsize and at + count * dtype.itemsize <= len(body):
        records = np.frombuffer(body, dtype, count, at)
        if all((records[f"n{i}"] == n).all() for i, n in zip((i for i, p in enumerate(props) if len(p) == 3), lengths)):
            for i, prop in enumerate(props):
                if len(prop) == 3:
                    _check_indices(name, prop[0], records[f"v{i}"].astype(np.int64).ravel(), n_vertices)
            return at + count * dtype.itemsize
    for _ in range(count):
        for prop in props:
            size = np.dtype(prop[1]).itemsize
            if at + size > len(body):
                raise FileCheckError(f"the PLY file ends inside its {name} records (truncated)")
            if len(prop) == 2:
                at += size
                continue
            n = int(np.frombuffer(body, order + prop[1], 1, at)[0])
            at += size
            item = np.dtype(prop[2]).itemsize
            if n < 0 or at + n * item > len(body):
                raise FileCheckError(f"the PLY file ends inside its {name} records (truncated)")
            _check_indices(name, prop[0], np.frombuffer(body, order + prop[2], n, at).astype(np.int64), n_vertices)
            at += n * item
    return at


# -- legacy VTK -----------------------------------------------------------------------------

_VTK_TYPE_BYTES = {
    "bit": 1 / 8, "char": 1, "unsigned_char": 1, "short": 2, "unsigned_short": 2, "int": 4, "unsigned_int": 4,
    "long": 8, "unsigned_long": 8, "vtktypeint64": 8, "vtktypeuint64": 8, "float": 4, "double": 8,
}
#: A line that starts with a letter: only those can be keyword lines (data lines are numbers
#: or binary), and finding them is fast where a multi-line ``^`` pattern tries every byte.
_VTK_WORD_LINE = re.compile(rb"\n([A-Za-z_][^\n]*)")
#: Keywords of a legacy file that announce ``count`` items.
_VTK_SECTION = re.compile(
    rb"(POINTS|POLYGONS|CELLS|VERTICES|LINES|TRIANGLE_STRIPS|CELL_TYPES|POINT_DATA|CELL_DATA|OFFSETS|CONNECTIVITY)"
    rb"[ \t]+(\S+)(?:[ \t]+(\S+))?"
)
_VTK_TYPES = b"|".join(k.encode() for k in _VTK_TYPE_BYTES)
#: A lookup table given in the file (``LOOKUP_TABLE name size``: size RGBA values).
_VTK_TABLE = re.compile(rb"LOOKUP_TABLE[ \t]+\S+[ \t]+(\d+)[ \t]*\r?$")
#: An array of a FIELD: ``name ncomp ntuples type``, a name not being a keyword.
_VTK_FIELD_ARRAY = re.compile(
    rb"(?!(?:POINTS|POLYGONS|CELLS|VERTICES|LINES|TRIANGLE_STRIPS|CELL_TYPES|POINT_DATA|CELL_DATA|OFFSETS|CONNECTIVITY"
    rb"|FIELD|SCALARS|VECTORS|NORMALS|TENSORS|TEXTURE_COORDINATES|COLOR_SCALARS|LOOKUP_TABLE|METADATA)\b)"
    rb"\S+[ \t]+(\d+)[ \t]+(\d+)[ \t]+(" + _VTK_TYPES + rb")[ \t]*\r?$"
)


def _check_legacy_vtk(data: bytes) -> None:
    """Every count a legacy ``.vtk`` header announces must fit in the file."""
    lines = data.split(b"\n", 4)
    if not lines[0].startswith(b"# vtk DataFile") or len(lines) < 4:
        raise FileCheckError("not a legacy VTK file (no '# vtk DataFile Version' line)")
    binary = lines[2].strip().upper() == b"BINARY"
    if not binary and lines[2].strip().upper() != b"ASCII":
        raise FileCheckError("line 3 of a legacy VTK file must say ASCII or BINARY")
    size = len(data)
    total = 0.0
    for line in _VTK_WORD_LINE.findall(data, len(lines[0]) + len(lines[1]) + 1):  # after the title
        if m := _VTK_SECTION.match(line):
            keyword = m[1].decode()
            values, bytes_each = _vtk_section_values(keyword, m[2].decode("ascii", "replace"), (m[3] or b"").decode("ascii", "replace"))
            what = f"{values} values in its {keyword} section"
        elif m := _VTK_TABLE.match(line):
            values, bytes_each, what = 4 * int(m[1]), 1, f"a lookup table of {int(m[1])} colours"
        elif m := _VTK_FIELD_ARRAY.match(line):
            values, bytes_each = int(m[1]) * int(m[2]), _VTK_TYPE_BYTES[m[3].decode()]
            what = f"a field array of {int(m[1])}×{int(m[2])} values"
        else:
            continue
        bytes_each = bytes_each if binary else 2  # ASCII: a digit and a separator at least
        _check_promise(values, bytes_each, size, what)
        if not what.endswith(("POINT_DATA section", "CELL_DATA section")):  # those hold nothing themselves
            total += values * bytes_each
    if total > size:
        raise FileCheckError(f"the header's sections need more than the file's {size} bytes (truncated or corrupt)")


def _vtk_section_values(keyword: str, first: str, second: str) -> tuple[int, float]:
    """How many values a section line promises, and the fewest bytes each takes in binary."""
    try:
        count = int(first) if keyword not in ("OFFSETS", "CONNECTIVITY") else 0
        if keyword in ("POLYGONS", "CELLS", "VERTICES", "LINES", "TRIANGLE_STRIPS"):
            count = int(second)  # v4: total ints; v5: connectivity size (OFFSETS/CONNECTIVITY follow)
    except ValueError:
        raise FileCheckError(f"the {keyword} line of the legacy VTK file has a count that is not a number") from None
    if count < 0:
        raise FileCheckError(f"the {keyword} line of the legacy VTK file has a negative count")
    per_item = 3 if keyword == "POINTS" else 1
    dtype = first if keyword in ("OFFSETS", "CONNECTIVITY") else (second if keyword == "POINTS" else "int")
    return count * per_item, _VTK_TYPE_BYTES.get(dtype, 1)


# -- OFF --------------------------------------------------------------------------------------

def _check_off(data: bytes) -> None:
    """An OFF file's vertex and face counts must fit in it (pymeshlab allocates them first)."""
    words = re.sub(rb"#[^\n]*", b"", data[:4096]).split()
    if not words or not words[0].endswith(b"OFF"):
        raise FileCheckError("not an OFF file (no 'OFF' line)")
    try:
        n_vertices, n_faces = int(words[1]), int(words[2])
    except (IndexError, ValueError):
        raise FileCheckError("the OFF header has no vertex and face counts") from None
    if n_vertices < 0 or n_faces < 0:
        raise FileCheckError("the OFF header has a negative count")
    # ASCII: at least "0 " per coordinate and "3 0 0 0 " per face
    _check_promise(3 * n_vertices + 4 * n_faces, 2, len(data), f"{n_vertices} vertices and {n_faces} faces")


# -- VTK XML --------------------------------------------------------------------------------

_XML_COUNT = re.compile(rb'Number(?:OfPoints|OfVerts|OfLines|OfStrips|OfPolys|OfCells)\s*=\s*"([^"]*)"')


def _check_xml(data: bytes) -> None:
    """The counts of a VTK XML file's pieces must fit in the file (allowing for compression)."""
    ratio = MAX_COMPRESSION_RATIO if re.search(rb"<VTKFile[^>]*compressor\s*=", data[:4096]) else 1
    for match in _XML_COUNT.finditer(data):
        try:
            count = int(match[1])
        except ValueError:
            raise FileCheckError(f"{match[0].decode('ascii', 'replace')[:60]} is not a count") from None
        if count < 0:
            raise FileCheckError(f"{match[0].decode('ascii', 'replace')[:60]} is negative")
        _check_promise(count, 1 / ratio, len(data), f"{count} points or cells")
