"""A contact sheet: images in a grid, each labelled underneath (text drawn by VTK's FreeType)."""
from __future__ import annotations

import numpy as np
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (registers the FreeType text renderer)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkRenderingCore import vtkTextProperty, vtkTextRenderer

from pipeline.values.printable import printable

_PAD = 8  # pixels around and between cells
_FONT = 13  # points at 72 dpi, i.e. pixels
_MISSING = 200  # grey of a cell whose scene failed


def text_coverage(text: str, size: int = _FONT) -> np.ndarray:
    """``(h, w)`` float coverage in 0..1 of ``text`` in VTK's default sans font, row 0 at the top."""
    prop = vtkTextProperty()
    prop.SetFontSize(size)
    prop.SetColor(1, 1, 1)
    prop.SetBackgroundOpacity(0)
    image, dims = vtkImageData(), [0, 0]
    text = "\n".join(printable(line) for line in text.split("\n"))  # line breaks kept, other controls shown
    if not text or not vtkTextRenderer().RenderString(prop, text, image, dims, 72):
        return np.zeros((size, 1))
    w, h, _ = image.GetDimensions()
    alpha = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, 4)[: dims[1], : dims[0], 3]
    return alpha[::-1] / 255.0  # the tight box is at VTK's origin, the bottom left


def contact_sheet(cells: list[tuple[np.ndarray | None, str]], columns: int) -> np.ndarray:
    """``(H, W, 3)`` uint8: the images (``None`` = a grey cell) in rows of ``columns``, each with
    its label (may hold line breaks) in black on white below it. Cells take the largest image's
    or label's size; smaller ones are centred."""
    shown = [image for image, _ in cells if image is not None]
    labels = [text_coverage(label) for _, label in cells]
    ch = max((i.shape[0] for i in shown), default=64)
    cw = max([i.shape[1] for i in shown] + [a.shape[1] for a in labels])
    lh = max(a.shape[0] for a in labels) + _PAD
    rows = -(-len(cells) // columns)
    sheet = np.full((_PAD + rows * (ch + lh + _PAD), _PAD + columns * (cw + _PAD), 3), 255, np.uint8)
    for k, ((image, _), label) in enumerate(zip(cells, labels)):
        top = _PAD + (k // columns) * (ch + lh + _PAD)
        left = _PAD + (k % columns) * (cw + _PAD)
        if image is None:
            sheet[top:top + ch, left:left + cw] = _MISSING
        else:
            h, w = image.shape[:2]
            y, x = top + (ch - h) // 2, left + (cw - w) // 2
            sheet[y:y + h, x:x + w] = image[..., :3]
        y, x = top + ch + _PAD // 2, left + (cw - label.shape[1]) // 2
        region = sheet[y:y + label.shape[0], x:x + label.shape[1]]
        region[:] = np.rint(region * (1.0 - label[..., None])).astype(np.uint8)  # black text
    return sheet
