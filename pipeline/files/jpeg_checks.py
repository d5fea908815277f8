"""A JPEG's markers walked before it is decoded (ITU-T T.81, 1992, annex B: markers, frame and
scan headers; byte stuffing in annex F), bounding the decoder's work.

Each scan makes the decoder pass over every block of its components: a progressive JPEG of
thousands of tiny scans kept ``validate`` busy 80 s. So scans are at most :data:`MAX_JPEG_SCANS`
(libjpeg's standard progressive scripts use 6 to 10) and segments at most
:data:`MAX_JPEG_SEGMENTS`; each scan must hold compressed data, and the walk must reach the
end-of-image marker. Entropy-coded data is skipped up to the next marker (``FF`` followed by
neither a stuffed ``00``, a restart marker nor a fill byte).
"""
from __future__ import annotations

import re
import struct

from pipeline.files.checks import FileCheckError

#: Most scans (SOS segments) a JPEG may have: decoding costs a pass over the image each.
MAX_JPEG_SCANS = 100
#: Most marker segments a JPEG may have (tables, comments, application data, scans).
MAX_JPEG_SEGMENTS = 4096
# Frame markers (SOF0..SOF15 less DHT C4, JPG C8 and DAC CC): they carry the image's size.
_SOF = {0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA, 0xCB, 0xCD, 0xCE, 0xCF}
_SOS, _EOI = 0xDA, 0xD9
_STANDALONE = {0x01, *range(0xD0, 0xD8)}  # TEM and RST0..7 carry no length
_MARKER_AFTER_SCAN = re.compile(rb"\xff(?![\x00\xd0-\xd7\xff])")


def check_jpeg(data: bytes) -> tuple[int, int, int]:
    """``(width, height, components)`` of the frame header, once every marker up to the
    end-of-image marker is whole (``FileCheckError`` otherwise)."""
    at, segments, scans, frame = 2, 0, 0, None
    while True:
        if at + 2 > len(data):
            raise FileCheckError("the JPEG is truncated (no end-of-image marker)")
        if data[at] != 0xFF:
            raise FileCheckError(f"the JPEG's markers are corrupt at byte {at}")
        marker = data[at + 1]
        if marker == 0xFF:  # fill byte
            at += 1
            continue
        if marker == _EOI:
            break
        if marker in _STANDALONE:
            at += 2
            continue
        segments += 1
        if segments > MAX_JPEG_SEGMENTS:
            raise FileCheckError(f"the JPEG has more than {MAX_JPEG_SEGMENTS} segments")
        if at + 4 > len(data):
            raise FileCheckError("the JPEG is truncated (no end-of-image marker)")
        (length,) = struct.unpack(">H", data[at + 2:at + 4])
        if length < 2 or at + 2 + length > len(data):
            raise FileCheckError(f"the JPEG's segment at byte {at} runs past the end of the file")
        if marker in _SOF:
            frame = _frame(data[at + 4:at + 2 + length])
        at += 2 + length
        if marker == _SOS:
            scans += 1
            if frame is None:
                raise FileCheckError("the JPEG has a scan before its frame header")
            if scans > MAX_JPEG_SCANS:
                raise FileCheckError(f"the JPEG has more than {MAX_JPEG_SCANS} scans (each costs a pass over the image)")
            found = _MARKER_AFTER_SCAN.search(data, at)
            if found is None:
                raise FileCheckError("the JPEG is truncated (its last scan has no end-of-image marker after it)")
            if found.start() == at:
                raise FileCheckError(f"the JPEG's scan at byte {at} holds no compressed data (truncated)")
            at = found.start()
    if frame is None:
        raise FileCheckError("the JPEG has no frame header")
    return frame


def _frame(body: bytes) -> tuple[int, int, int]:
    if len(body) < 6:
        raise FileCheckError("the JPEG's frame header is too short")
    height, width = struct.unpack(">HH", body[1:5])
    return width, height, body[5]
