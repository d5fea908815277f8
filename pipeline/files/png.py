"""Images as PNG: encoding, writing (through :func:`pipeline.files.outputs.write_bytes`, so
atomically and under the one output policy) and reading back."""
from __future__ import annotations

from pathlib import Path

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

from pipeline.files.marks import marked
from pipeline.files.outputs import write_bytes


def png_bytes(image: np.ndarray) -> bytes:
    """An ``(H, W, 3)`` or ``(H, W, 4)`` uint8 image (row 0 at the top) encoded as PNG, with
    shadepipe's mark (:mod:`pipeline.files.marks`)."""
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
    return marked(vtk_to_numpy(result).tobytes(), ".png")


def write_png(path: str | Path, image: np.ndarray, inputs=()) -> Path:
    """Write ``image`` (see :func:`png_bytes`) to ``path`` (never over one of ``inputs``); returns the path."""
    return write_bytes(path, png_bytes(image), inputs)


def read_png(path: str | Path) -> np.ndarray:
    """Read a PNG written by :func:`write_png` back as ``(H, W, 3)`` uint8 (``(H, W, 4)`` when it has
    alpha), row 0 at the top."""
    reader = vtkPNGReader()
    reader.SetFileName(str(path))
    reader.Update()
    out = reader.GetOutput()
    w, h, _ = out.GetDimensions()
    pixels = vtk_to_numpy(out.GetPointData().GetScalars()).reshape(h, w, -1)
    return np.ascontiguousarray(pixels[::-1, :, :4] if pixels.shape[2] == 4 else pixels[::-1, :, :3])
