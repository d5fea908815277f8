"""A PNG's chunks and compressed rows checked before Pillow decodes them (the PNG specification,
W3C 2003: its chunk layout, IHDR, PLTE, Adam7 passes and filter bytes).

Pillow zero-fills rows its zlib stream does not hold and reads a palette image without PLTE as
black, silently; ``vtkPNGReader`` segfaults on corrupt compressed data (measured). So every
chunk's CRC is checked (:func:`zlib.crc32`), the IDAT stream is inflated here once, in pieces
and discarded, and it must end and hold exactly the rows IHDR promises: ``1 + width × channels``
bytes a row (one filter byte), per Adam7 pass when interlaced.
"""
from __future__ import annotations

import struct
import zlib

from pipeline.files.checks import FileCheckError

#: Most chunks a PNG may have (a 64 MiB file of 512-byte IDAT chunks), bounding the walk.
MAX_PNG_CHUNKS = 131072
SIGNATURE = b"\x89PNG\r\n\x1a\n"
COLOR_TYPES = {0: "grey", 2: "RGB", 3: "palette", 4: "grey + alpha", 6: "RGBA"}
_CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}
# Adam7: (first column, first row, column step, row step) of each pass
_ADAM7 = ((0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2))
_PIECE = 1 << 20  # inflated bytes looked at a time


def header(data: bytes) -> tuple[int, int, int, int, int]:
    """``(width, height, bit depth, colour type, interlace)`` of IHDR, which must come first."""
    if len(data) < 33 or data[12:16] != b"IHDR" or struct.unpack(">I", data[8:12])[0] != 13:
        raise FileCheckError("the PNG has no IHDR header chunk")
    width, height, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", data[16:29])
    return width, height, depth, color, interlace


def row_bytes(width: int, height: int, color: int, interlace: int) -> int:
    """The bytes the inflated IDAT stream of an 8-bit image must hold."""
    channels = _CHANNELS[color]
    if not interlace:
        return height * (1 + width * channels)
    total = 0
    for x0, y0, dx, dy in _ADAM7:
        columns, rows = -(-(width - x0) // dx), -(-(height - y0) // dy)
        if columns > 0 and rows > 0:
            total += rows * (1 + columns * channels)
    return total


def check_chunks(data: bytes, expected: int, color: int) -> None:
    """Every chunk whole with its CRC, up to IEND; PLTE before IDAT when ``color`` is a palette;
    the IDAT stream complete and inflating to ``expected`` bytes."""
    at, chunks, palette, stream = 8, 0, False, []
    while True:
        if at + 12 > len(data):
            raise FileCheckError("the PNG is truncated (no IEND chunk at its end)")
        chunks += 1
        if chunks > MAX_PNG_CHUNKS:
            raise FileCheckError(f"the PNG has more than {MAX_PNG_CHUNKS} chunks")
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        end = at + 12 + length
        if end > len(data):
            raise FileCheckError(f"the PNG's {kind!r} chunk at byte {at} runs past the end of the file (truncated)")
        if zlib.crc32(data[at + 4:end - 4]) != struct.unpack(">I", data[end - 4:end])[0]:
            raise FileCheckError(f"the PNG's {kind!r} chunk at byte {at} fails its CRC check (corrupt)")
        if kind == b"PLTE":
            palette = True
        elif kind == b"IDAT":
            if color == 3 and not palette:
                raise FileCheckError("the PNG is a palette image with no PLTE chunk (palette) before its image data")
            stream.append(data[at + 8:end - 4])
        elif kind == b"IEND":
            break
        at = end
    if not stream:
        raise FileCheckError("the PNG has no image data (IDAT chunk)")
    _check_stream(stream, expected)


def _check_stream(pieces: list[bytes], expected: int) -> None:
    inflate, total = zlib.decompressobj(), 0
    try:
        for piece in pieces:
            while piece and not inflate.eof:
                total += len(inflate.decompress(piece, _PIECE))
                piece = inflate.unconsumed_tail
                if total > expected:
                    raise FileCheckError(f"the PNG's compressed data holds more than the {expected} bytes of rows its "
                                         "header promises (corrupt)")
    except zlib.error as exc:
        raise FileCheckError(f"the PNG's compressed data is corrupt (zlib: {exc})") from None
    if not inflate.eof:
        raise FileCheckError("the PNG's compressed data ends before its zlib stream does (truncated)")
    if total != expected:
        raise FileCheckError(f"the PNG's compressed data holds {total} bytes of rows; its header promises {expected} "
                             "(rows missing)")
