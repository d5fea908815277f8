"""Texture images as hostile files were: reproducers written on demand, each
``name -> (file name, bytes, a part of the message it must give)``, and small valid ones for the fuzzer."""
from __future__ import annotations

import io
import re
import struct
import zlib

import numpy as np
from PIL import Image

PIXELS = np.random.default_rng(1).integers(0, 256, (64, 64, 3), dtype=np.uint8)


def chunk(kind: bytes, body: bytes) -> bytes:
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))


def png(ihdr: bytes, idat: bytes, *extra: bytes) -> bytes:
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + b"".join(extra) + chunk(b"IDAT", idat) + chunk(b"IEND", b"")


def saved(image: Image.Image, fmt: str, **options) -> bytes:
    out = io.BytesIO()
    image.save(out, fmt, **options)
    return out.getvalue()


def good_png() -> bytes:
    return saved(Image.fromarray(PIXELS), "PNG")


def good_jpeg() -> bytes:
    return saved(Image.fromarray(PIXELS), "JPEG", quality=90)


def many_scans_jpeg(side: int = 512, extra: int = 3000) -> bytes:
    """A progressive JPEG with ``extra`` copies of its smallest scan (each one more pass over the image)."""
    x = np.linspace(0, 255, side)
    smooth = np.stack(np.broadcast_arrays(x[None, :], x[:, None], 128 + 0 * x[None, :]), -1).astype(np.uint8)
    data = saved(Image.fromarray(smooth), "JPEG", progressive=True, quality=80)
    starts = [m.start() for m in re.finditer(rb"\xff\xda", data)] + [len(data) - 2]
    scans = [(a, b) for a, b in zip(starts, starts[1:])]
    a, b = min(scans[1:], key=lambda s: s[1] - s[0])
    return data[:b] + data[a:b] * extra + data[b:]


def cases() -> dict[str, tuple[str, bytes, str]]:
    rgb = struct.pack(">IIBBBBB", 64, 64, 8, 2, 0, 0, 0)
    one_row = zlib.compress(b"\0" + PIXELS[0].tobytes())  # 1 of 64 rows; Pillow zero-filled the rest
    palette = struct.pack(">IIBBBBB", 64, 64, 8, 3, 0, 0, 0)
    indices = zlib.compress(b"".join(b"\0" + bytes(range(64)) for _ in range(64)))
    whole = zlib.compress(b"".join(b"\0" + row.tobytes() for row in PIXELS))
    bad_crc = bytearray(png(rgb, whole))
    bad_crc[60] ^= 0x10  # a byte of IDAT's compressed data
    jpeg = good_jpeg()
    short_comment = b"\xff\xd8\xff\xfe" + struct.pack(">H", 20) + b"x" * 17  # its length runs one byte past the end
    empty_scan = jpeg[: jpeg.index(b"\xff\xda") + 2 + struct.unpack(">H", jpeg[jpeg.index(b"\xff\xda") + 2:][:2])[0]]
    from pipeline.files.jpeg_checks import MAX_JPEG_SEGMENTS
    from pipeline.files.png_checks import MAX_PNG_CHUNKS
    return {
        "one-row-of-64": ("rows.png", png(rgb, one_row), "holds 193 bytes of rows; its header promises 12352"),
        "palette-without-plte": ("palette.png", png(palette, indices), "a palette image with no PLTE chunk"),
        "idat-crc": ("crc.png", bytes(bad_crc), "'IDAT' chunk at byte 33 fails its CRC check"),
        "zlib-stream-cut": ("cut.png", png(rgb, whole[: len(whole) // 2]), "ends before its zlib stream does"),
        "one-bit": ("bits.png", saved(Image.fromarray(PIXELS[..., 0] > 127), "PNG"), "1-bit samples of colour type 0"),
        "jpeg-cut-then-end-marker": ("cut.jpg", jpeg[: len(jpeg) // 2] + b"\xff\xd9",
                                     "compressed data is corrupt or truncated (libjpeg: Corrupt JPEG data: premature end"),
        "cmyk-jpeg": ("cmyk.jpg", saved(Image.fromarray(np.zeros((8, 8, 4), np.uint8), "CMYK"), "JPEG"),
                      "the JPEG has 4 colour components; textures are grey or RGB"),
        "jpeg-segment-one-past-end": ("comment.jpg", short_comment, "the JPEG's segment at byte 2 runs past the end"),
        "jpeg-thousands-of-scans": ("scans.jpg", many_scans_jpeg(), "the JPEG has more than 100 scans"),
        "jpeg-scan-without-data": ("empty.jpg", empty_scan + b"\xff\xd9", "holds no compressed data"),
        "jpeg-too-many-segments": ("comments.jpg", jpeg[:2] + b"\xff\xfe\x00\x02" * MAX_JPEG_SEGMENTS + jpeg[2:],
                                   f"the JPEG has more than {MAX_JPEG_SEGMENTS} segments"),
        "png-too-many-chunks": ("chunks.png", png(rgb, whole, chunk(b"prIv", b"") * MAX_PNG_CHUNKS),
                                f"the PNG has more than {MAX_PNG_CHUNKS} chunks"),
    }


def interlaced_png(pixels: np.ndarray) -> bytes:
    """An 8-bit RGB PNG of ``pixels`` ``(H, W, 3)`` in Adam7 passes (Pillow writes none)."""
    h, w = pixels.shape[:2]
    passes = ((0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2))
    raw = b"".join(b"\0" + row.tobytes() for x0, y0, dx, dy in passes if x0 < w and y0 < h
                   for row in pixels[y0::dy, x0::dx])
    return png(struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 1), zlib.compress(raw))
