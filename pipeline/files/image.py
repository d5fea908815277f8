"""Texture images (PNG, JPEG) read through checks: every byte is treated as hostile.

The file is read once, bounded by :data:`MAX_IMAGE_BYTES`; its header must say what the bytes
hold (8-bit grey, RGB, palette or RGBA PNG; grey or RGB JPEG) and promise at most
:data:`MAX_IMAGE_SIDE` texels a side; then the whole file is checked
(:mod:`~pipeline.files.png_checks`, :mod:`~pipeline.files.jpeg_checks`) before it is decoded
from memory (no second open of the file). A PNG is decoded by Pillow (``vtkPNGReader``
segfaults on corrupt compressed data, measured). A JPEG is decoded by ``vtkJPEGReader``, whose
libjpeg warnings (a scan that ends early: "premature end of data segment") arrive as VTK
warning events and are errors here; Pillow's decoder drops them and fills the picture with grey.
"""
from __future__ import annotations

import io
import warnings
from pathlib import Path

import numpy as np
from PIL import Image

from pipeline.files import jpeg_checks, png_checks
from pipeline.files.checks import FileCheckError, read_bounded

#: Largest texture file read.
MAX_IMAGE_BYTES = 64 * 2**20
#: Largest width or height of a texture, texels (its mip pyramid must fit one GL table, 16384 wide).
MAX_IMAGE_SIDE = 4096


def _check_side(width: int, height: int, what: str) -> None:
    if not (1 <= width <= MAX_IMAGE_SIDE and 1 <= height <= MAX_IMAGE_SIDE):
        raise FileCheckError(f"the {what} claims {width} x {height} texels; each side must be 1 to {MAX_IMAGE_SIDE}")


def _check_png(data: bytes) -> None:
    width, height, depth, color, interlace = png_checks.header(data)
    _check_side(width, height, "PNG")
    if depth != 8 or color not in png_checks.COLOR_TYPES:
        raise FileCheckError(f"the PNG has {depth}-bit samples of colour type {color}; textures are 8-bit grey, RGB, "
                             "palette or RGBA")
    png_checks.check_chunks(data, png_checks.row_bytes(width, height, color, interlace), color)


def _png_pixels(data: bytes) -> np.ndarray:
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            with Image.open(io.BytesIO(data), formats=("PNG",)) as image:
                return np.asarray(image.convert("RGB"), dtype=np.uint8)
    except Exception as exc:  # whatever a corrupt stream makes the decoder raise
        raise FileCheckError(f"the image data is corrupt ({type(exc).__name__}: {exc})") from None


def _check_jpeg(data: bytes) -> None:
    width, height, components = jpeg_checks.check_jpeg(data)
    _check_side(width, height, "JPEG")
    if components not in (1, 3):
        raise FileCheckError(f"the JPEG has {components} colour components; textures are grey or RGB")


def _jpeg_pixels(data: bytes) -> np.ndarray:
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.util.vtkConstants import VTK_STRING
    from vtkmodules.vtkIOCore import vtkMemoryResourceStream
    from vtkmodules.vtkIOImage import vtkJPEGReader

    problems: list[str] = []

    @calldata_type(VTK_STRING)
    def note(_reader, _event, text):
        problems.append(text.rsplit("libjpeg error: ", 1)[-1].strip())

    stream = vtkMemoryResourceStream()
    stream.SetBuffer(data, len(data), False)  # ``data`` outlives the reader
    reader = vtkJPEGReader()
    for source in (reader, reader.GetExecutive()):  # the executive reports the failed request
        for event in ("WarningEvent", "ErrorEvent"):
            source.AddObserver(event, note)
    reader.SetStream(stream)
    reader.Update()
    scalars = reader.GetOutput().GetPointData().GetScalars()
    if problems or scalars is None:
        raise FileCheckError(f"the JPEG's compressed data is corrupt or truncated (libjpeg: {problems[0] if problems else 'no pixels'})")
    w, h, _ = reader.GetOutput().GetDimensions()
    pixels = vtk_to_numpy(scalars).reshape(h, w, -1)[::-1]
    return np.repeat(pixels, 3, axis=2) if pixels.shape[2] == 1 else pixels


def read_image(path: str | Path) -> np.ndarray:
    """The texels of a PNG or JPEG file as ``(H, W, 3)`` uint8, row 0 at the top of the image
    (grey is repeated into RGB, a palette expanded; alpha is dropped). Raises :class:`FileCheckError` saying what
    is wrong (the caller names the file)."""
    data = read_bounded(Path(path), MAX_IMAGE_BYTES, "texture image")
    if data.startswith(png_checks.SIGNATURE):
        _check_png(data)
        pixels = _png_pixels(data)
    elif data.startswith(b"\xff\xd8\xff"):
        _check_jpeg(data)
        pixels = _jpeg_pixels(data)
    else:
        raise FileCheckError("not a PNG or JPEG image (its first bytes are neither signature)")
    return np.ascontiguousarray(pixels)
