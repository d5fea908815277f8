"""A copy of a small shape at every point, turned and sized by arrays (PyVista's ``glyph``)."""
from __future__ import annotations

from collections.abc import Callable

import pyvista as pv

from filters import _vtk
from filters.arrays import checked_array

#: The shapes a glyph may be, each about one unit long along +x (VTK's glyph filter turns +x
#: along the orienting vector): PyVista's arrow, a sphere of diameter 1, a cone of height 1.
GEOMETRY: dict[str, Callable[[], pv.PolyData]] = {
    "arrow": pv.Arrow,
    "sphere": lambda: pv.Sphere(theta_resolution=16, phi_resolution=16),
    "cone": lambda: pv.Cone(resolution=16),
}


def glyph(data: pv.DataSet, geom: str = "arrow", orient: str | None = None, scale: str | None = None,
          factor: float = 1.0, tolerance: float | None = None) -> pv.PolyData:
    """Return a ``geom`` (an arrow, a sphere or a cone, about one unit long) at every point of
    ``data`` (PyVista's ``glyph``), turned along the vector array ``orient`` (omitted: not
    turned), sized ``factor`` times the array ``scale`` (a vector's length; omitted: all
    ``factor``), carrying the data's point arrays at its point. ``tolerance`` (a fraction of the data's diagonal) first merges points closer
    than it, for fewer glyphs. The shape's normals are dropped; shading computes them. Raises
    ``ValueError`` for a missing array, an ``orient`` that is not a vector, or no points.
    """
    if orient is not None:
        checked_array(data, orient, (3,))
    if scale is not None:
        checked_array(data, scale, (1, 3))
    if data.n_points == 0:
        raise ValueError("the data has no points to put glyphs at")
    work = data.copy(deep=False)  # PyVista's glyph sets the active arrays of its input
    out = work.glyph(geom=GEOMETRY[geom](), orient=orient or False, scale=scale or False, factor=factor,
                     tolerance=tolerance)
    return _vtk.drop_normals(out)
