"""Writing images as PNG files, atomically (a failed or interrupted write leaves no file behind),
and the checks an output path passes before anything is rendered."""
from __future__ import annotations

import os
import secrets
import stat
from pathlib import Path

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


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


def output_problem(path: Path, inputs: list[Path], force: bool) -> str | None:
    """Why ``path`` must not receive a PNG, or None: not ``.png``, one of the ``inputs``, an
    existing file that is not a PNG (unless ``force``), a folder that is missing or read-only."""
    if path.suffix.lower() != ".png":
        return f"the output must be a .png file, got {path.name!r}"
    target = Path(os.path.realpath(path))
    if any(os.path.exists(i) and os.path.exists(target) and os.path.samefile(i, target) for i in inputs):
        return "the output is an input file; choose another name"
    if target.is_dir():
        return "the output is a folder"
    if os.path.lexists(target) and not force:
        if not target.is_file():
            return "the output exists and is not a regular file (use --force to replace it)"
        with open(target, "rb") as f:
            if f.read(len(PNG_SIGNATURE)) != PNG_SIGNATURE:
                return "the output exists and is not a PNG; not replaced (use --force to replace it)"
    folder = target.parent
    if not folder.is_dir():
        return f"the output folder {folder} does not exist"
    if not os.access(folder, os.W_OK | os.X_OK):
        return f"the output folder {folder} is not writable"
    return None


def write_png(path: str | Path, image: np.ndarray) -> Path:
    """Write ``image`` (see :func:`png_bytes`) to ``path``; returns the path."""
    return write_bytes(path, png_bytes(image))


def write_bytes(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path``, atomically: to a temporary file beside the target, then
    renamed over it, so a reader never sees half a file and an interrupted write leaves none.
    Through a symlink the link's target is replaced. A new file gets the umask's permissions,
    a replaced one keeps its mode."""
    target = Path(os.path.realpath(path))
    try:
        mode = stat.S_IMODE(os.stat(target).st_mode)
    except FileNotFoundError:
        mode = None
    tmp = target.parent / f".{target.name}.{secrets.token_hex(4)}.tmp"
    try:
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)  # the umask applies
        with os.fdopen(fd, "wb") as f:
            if mode is not None:
                os.fchmod(f.fileno(), mode)
            f.write(data)
        os.replace(tmp, target)
    finally:
        if os.path.lexists(tmp):
            os.unlink(tmp)
    return Path(path)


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
