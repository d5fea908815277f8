"""A colormap's scalar bar (docs/pipeline-file.md#scalarbar): PyVista's ``add_scalar_bar`` of the
unlit colormap, with the file's options, its title kept clear of the tick labels."""
from __future__ import annotations

import pyvista as pv
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import vtkMapper

from pipeline.values.colormap import ColorMap
from pipeline.values.scalar_bar import ScalarBar

#: Ink of the bar's title, labels and annotations.
BAR_COLOR = "black"


def add_scalar_bar(pl: pv.Plotter, cmap: ColorMap, mapper: vtkMapper) -> vtkScalarBarActor:
    """Draw ``cmap``'s bar (``cmap.scalar_bar`` true or its options) for ``mapper`` on ``pl``.

    VTK lays out the title and the tick labels in one box and lets the labels run into the
    title's line (PyVista's default bar shows it); a blank line under the title keeps them apart.
    """
    bar = cmap.scalar_bar if isinstance(cmap.scalar_bar, ScalarBar) else ScalarBar()
    x, y = bar.position if bar.position is not None else (None, None)
    actor = pl.add_scalar_bar(title=f"{bar.title or cmap.array}\n ", mapper=mapper, color=BAR_COLOR,
                              n_labels=bar.n_labels, fmt=bar.fmt, vertical=bar.vertical, position_x=x,
                              position_y=y, width=bar.width, height=bar.height)
    return actor
