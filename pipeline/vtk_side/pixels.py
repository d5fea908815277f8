"""A render window's pixels, read back as a user's screenshot would be, and how many of them were drawn on."""
from __future__ import annotations

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter


def window_pixels(ren_win, alpha: bool = False) -> np.ndarray:
    """The ``(H, W, 3)`` uint8 image a render window last drew (row 0 at the top; ``(H, W, 4)``
    with ``alpha``), read as ``Plotter.screenshot`` reads it (front buffer) but without drawing
    the frame again."""
    grab = vtkWindowToImageFilter()
    grab.SetInput(ren_win)
    grab.ShouldRerenderOff()
    grab.ReadFrontBufferOn()
    if alpha:
        grab.SetInputBufferTypeToRGBA()
    else:
        grab.SetInputBufferTypeToRGB()
    grab.Update()
    image = grab.GetOutput()
    w, h, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, 4 if alpha else 3)
    return np.ascontiguousarray(pixels[::-1])


def covered_pixels(ren_win) -> int:
    """How many pixels of the last frame something was drawn on (depth below the far plane)."""
    w, h = ren_win.GetSize()
    depth = vtkFloatArray()
    ren_win.GetZbufferData(0, 0, w - 1, h - 1, depth)
    return int(np.count_nonzero(vtk_to_numpy(depth) < 1.0))
