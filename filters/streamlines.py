"""Streamlines of a vector field from seed points (PyVista's ``streamlines``), drawn as tubes."""
from __future__ import annotations

import pyvista as pv

from filters.arrays import array_names, bounds_text, checked_array
from filters.tube import default_radius, tubes


def streamlines(data: pv.DataSet, vectors: str, points=None, pointa=None, pointb=None, n_points: int = 100,
                integration_direction: str = "both", max_length: float | None = None,
                radius: float | None = None, n_sides: int = 20) -> pv.PolyData:
    """Return the streamlines of the point array ``vectors`` (VTK's stream tracer, Runge-Kutta 4-5,
    as PyVista's ``streamlines``) from starting points, either ``points`` or ``n_points`` + 1 evenly spaced
    on the line ``pointa → pointb``, traced ``integration_direction`` (``both``, ``forward``,
    ``backward``) up to ``max_length`` each (omitted: 4 times the data's diagonal, PyVista's), as
    tubes of ``radius`` (omitted: :data:`~filters.constants.TUBE_RADIUS` of the data's diagonal)
    with ``n_sides`` sides, carrying the data's point arrays and ``IntegrationTime``.
    Raises ``ValueError`` for a missing or non-vector array and when no seed lies in the data.
    """
    checked_array(data, vectors, (3,), points=True)
    if (points is None) == (pointa is None or pointb is None):
        raise ValueError("streamlines take starting points: either points or pointa and pointb")
    starts = pv.PolyData(points) if points is not None else pv.Line(pointa, pointb, resolution=n_points)
    work = data.copy(deep=False)  # PyVista's streamlines set the active arrays of its input
    lines = work.streamlines_from_source(starts, vectors, integration_direction=integration_direction,
                                         max_length=max_length)
    if lines.n_lines == 0:
        raise ValueError(f"no streamline: no seed lies in the data where {vectors!r} is not zero "
                         f"(bounds {bounds_text(data)}; {array_names(data)})")
    return tubes(lines, default_radius(data) if radius is None else radius, n_sides)
