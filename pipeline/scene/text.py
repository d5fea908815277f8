"""Text drawn by VTK's FreeType: text annotations and object labels in a scene's pictures, and the
labels of a sweep's contact sheet (one font, one text property)."""
from __future__ import annotations

import numpy as np
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (registers the FreeType text renderer)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkTextActor, vtkTextProperty, vtkTextRenderer

from pipeline.values.printable import printable

#: Pixels between a named position's text and the picture's edge, or a label and its object.
MARGIN = 5


def text_property(size: int, rgb: tuple[float, float, float]) -> vtkTextProperty:
    """VTK's default sans font at ``size`` pixels (points at 72 dpi), colour ``rgb`` in 0..1, no background."""
    prop = vtkTextProperty()
    prop.SetFontSize(size)
    prop.SetColor(*rgb)
    prop.SetBackgroundOpacity(0)
    return prop


def text_coverage(text: str, size: int) -> np.ndarray:
    """``(h, w)`` float coverage in 0..1 of ``text``, row 0 at the top."""
    image, dims = vtkImageData(), [0, 0]
    text = "\n".join(printable(line) for line in text.split("\n"))  # line breaks kept, other controls shown
    if not text or not vtkTextRenderer().RenderString(text_property(size, (1, 1, 1)), text, image, dims, 72):
        return np.zeros((size, 1))
    w, h, _ = image.GetDimensions()
    alpha = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, 4)[: dims[1], : dims[0], 3]
    return alpha[::-1] / 255.0  # the tight box is at VTK's origin, the bottom left


def text_actor(text: str, size: int, rgb, position, window: tuple[int, int]) -> vtkTextActor:
    """A 2D text actor: at a PyVista position name (``upper_left`` ... ``right_edge``), :data:`MARGIN`
    from the edges, or with its lower left corner at pixel ``(x, y)`` (from the lower left)."""
    actor = vtkTextActor()
    actor.SetInput(text)
    prop = text_property(size, rgb)
    actor.SetTextProperty(prop)
    if not isinstance(position, str):
        actor.SetDisplayPosition(int(position[0]), int(position[1]))
        return actor
    w, h = window
    vertical, _, horizontal = position.partition("_")
    if horizontal == "edge" and vertical in ("left", "right"):
        vertical, horizontal = "middle", vertical
    elif horizontal == "edge":
        horizontal = "middle"
    x = {"left": MARGIN, "middle": w // 2, "right": w - MARGIN}[horizontal]
    y = {"lower": MARGIN, "middle": h // 2, "upper": h - MARGIN}[vertical]
    {"left": prop.SetJustificationToLeft, "middle": prop.SetJustificationToCentered, "right": prop.SetJustificationToRight}[horizontal]()
    {"lower": prop.SetVerticalJustificationToBottom, "middle": prop.SetVerticalJustificationToCentered,
     "upper": prop.SetVerticalJustificationToTop}[vertical]()
    actor.SetDisplayPosition(x, y)
    return actor


def beside(renderer: vtkRenderer, bounds) -> tuple[int, int]:
    """The display pixel just right of the projected corners of ``bounds`` (xmin, xmax, ...), at
    their top: where an object's label starts (its lower left corner)."""
    corners = np.array(np.meshgrid(bounds[:2], bounds[2:4], bounds[4:])).reshape(3, -1).T
    shown = []
    for corner in corners:
        renderer.SetWorldPoint(*corner, 1.0)
        renderer.WorldToDisplay()
        shown.append(renderer.GetDisplayPoint()[:2])
    shown = np.array(shown)
    return int(shown[:, 0].max()) + MARGIN, int(shown[:, 1].max())
