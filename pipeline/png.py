"""Writing images as PNG files, atomically (a failed write leaves no half-written file)."""
from __future__ import annotations

import os
import secrets
import stat
from pathlib import Path

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter


def png_bytes(image: np.ndarray) -> bytes:
    """An ``(H, W, 3)`` or ``(H, W, 4)`` uint8 image (row 0 at the top) encoded as PNG."""
    h, w, c = image.shape
    data = vtkImageData()
    data.SetDimensions(w, h, 1)
    scalars = numpy_to_vtk(np.ascontiguousarray(image[::-1]).reshape(-1, c), deep=True)
    data.GetPointData().SetScalars(scalars)
    writer = vtkPNGWriter()
    writer.WriteToMemoryOn()
    writer.SetInputData(data)
    writer.Write()
    result = writer.GetResult()
    if writer.GetErrorCode() or result is None or result.GetNumberOfTuples() == 0:
        raise OSError("PNG encoding failed")
    return vtk_to_numpy(result).tobytes()


def write_png(path: str | Path, image: np.ndarray) -> Path:
    """Write an ``(H, W, 3)`` uint8 image (row 0 at the top) to ``path``; returns the path."""
    return write_bytes(path, png_bytes(image))


def write_bytes(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically: to a temporary file beside it, then renamed over
    it, so a reader never sees half a file and a failed write leaves none. A new file gets the
    umask's permissions, a replaced one keeps its mode."""
    path = Path(path)
    try:
        mode = stat.S_IMODE(os.stat(path).st_mode)
    except FileNotFoundError:
        mode = None
    tmp = path.parent / f".{path.name}.{secrets.token_hex(4)}.tmp"
    try:
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)  # the umask applies
        with os.fdopen(fd, "wb") as f:
            if mode is not None:
                os.fchmod(f.fileno(), mode)
            f.write(data)
        os.replace(tmp, path)
    finally:
        if os.path.lexists(tmp):
            os.unlink(tmp)
    return path


def read_png(path: str | Path) -> np.ndarray:
    """Read a PNG written by :func:`write_png` back as ``(H, W, 3)`` uint8, row 0 at the top."""
    reader = vtkPNGReader()
    reader.SetFileName(str(path))
    reader.Update()
    out = reader.GetOutput()
    w, h, _ = out.GetDimensions()
    pixels = vtk_to_numpy(out.GetPointData().GetScalars()).reshape(h, w, -1)
    return np.ascontiguousarray(pixels[::-1, :, :3])
