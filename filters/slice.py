"""A plane's cut through a data set (PyVista's ``slice``), its lines drawn as tubes."""
from __future__ import annotations

import pyvista as pv

from filters.arrays import array_names, bounds_text, point_text
from filters.tube import default_radius, with_tubes


def slice(data: pv.DataSet, normal="x", origin=None, radius: float | None = None,  # noqa: A001 (the filter's name)
          n_sides: int = 20) -> pv.PolyData:
    """Return the cut of ``data`` by the plane through ``origin`` (omitted: the data's centre)
    normal to ``normal`` (PyVista's ``slice``), with the data's arrays interpolated onto it: a
    volume's cut is a flat surface; a surface's is lines, drawn as tubes of ``radius`` (omitted:
    :data:`~filters.constants.TUBE_RADIUS` of the data's bounding-box diagonal) with ``n_sides``
    sides. Raises ``ValueError`` when the plane misses the data."""
    cut = data.slice(normal=normal, origin=origin)
    if cut.n_cells == 0:
        raise ValueError(f"the plane {point_text(normal)} through {point_text(origin or data.center)} misses the data "
                         f"(bounds {bounds_text(data)}; {array_names(data)})")
    return with_tubes(cut, default_radius(data) if radius is None else radius, n_sides)
