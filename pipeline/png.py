"""Writing images as PNG files, atomically (a failed write leaves no half-written file)."""
from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter


def write_png(path: str | Path, image: np.ndarray) -> Path:
    """Write an ``(H, W, 3)`` uint8 image (row 0 at the top) to ``path``; returns the path."""
    path = Path(path)
    h, w, c = image.shape
    data = vtkImageData()
    data.SetDimensions(w, h, 1)
    scalars = numpy_to_vtk(np.ascontiguousarray(image[::-1]).reshape(-1, c), deep=True)
    data.GetPointData().SetScalars(scalars)
    fd, tmp = tempfile.mkstemp(suffix=".png", prefix=f".{path.stem}-", dir=path.parent)
    os.close(fd)
    try:
        writer = vtkPNGWriter()
        writer.SetFileName(tmp)
        writer.SetInputData(data)
        writer.Write()
        if writer.GetErrorCode() or os.path.getsize(tmp) == 0:
            raise OSError(f"cannot write PNG {path}")
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path


def read_png(path: str | Path) -> np.ndarray:
    """Read a PNG written by :func:`write_png` back as ``(H, W, 3)`` uint8 (``(H, W, 4)`` when it has
    alpha), row 0 at the top."""
    reader = vtkPNGReader()
    reader.SetFileName(str(path))
    reader.Update()
    out = reader.GetOutput()
    w, h, _ = out.GetDimensions()
    from vtkmodules.util.numpy_support import vtk_to_numpy

    pixels = vtk_to_numpy(out.GetPointData().GetScalars()).reshape(h, w, -1)
    return np.ascontiguousarray(pixels[::-1, :, :4] if pixels.shape[2] == 4 else pixels[::-1, :, :3])
