"""Lines drawn as tubes (VTK's tube filter, as PyVista's ``tube``): shadepipe shades surfaces only."""
from __future__ import annotations

import pyvista as pv

from filters import _vtk
from filters.arrays import array_names
from filters.constants import TUBE_RADIUS


def default_radius(data: pv.DataSet) -> float:
    """The tube radius when none is given: :data:`~filters.constants.TUBE_RADIUS` of ``data``'s diagonal."""
    return TUBE_RADIUS * data.length


def tubes(lines: pv.PolyData, radius: float, n_sides: int = 20, capping: bool = True) -> pv.PolyData:
    """Triangles of tubes of ``radius`` around the lines of ``lines``, their segments first joined
    into polylines (PyVista's ``strip``), so a tube runs on without a cap at every point. The
    tubes' own exact normals become ``point_data["Normals"]``; the lines' point arrays follow."""
    joined = lines.strip(join=True, max_length=lines.n_cells + 1)
    out = joined.tube(radius=radius, n_sides=n_sides, capping=capping).triangulate()
    out.point_data["Normals"] = out.point_data.pop("TubeNormals")
    out.point_data.active_normals_name = "Normals"
    return out


def with_tubes(surface: pv.PolyData, radius: float, n_sides: int) -> pv.PolyData:
    """``surface`` with its lines (none: ``surface`` itself) replaced by :func:`tubes` around them,
    its faces (as triangles) kept."""
    if surface.n_lines == 0:
        return surface
    drawn = tubes(_lines(surface), radius, n_sides)
    return drawn if surface.n_lines == surface.n_cells else _vtk.triangles(surface).append_polydata(drawn)


def _lines(data: pv.DataSet) -> pv.PolyData:
    """The line cells of ``data`` as a surface (``data`` itself when it is one of lines only)."""
    if isinstance(data, pv.PolyData) and data.n_lines == data.n_cells:
        return data
    lines = data.extract_cells_by_type([pv.CellType.LINE, pv.CellType.POLY_LINE])
    return lines.extract_surface(pass_pointid=False, pass_cellid=False, algorithm="dataset_surface")


def tube(data: pv.DataSet, radius: float | None = None, n_sides: int = 20, capping: bool = True) -> pv.PolyData:
    """Return tubes of ``radius`` (omitted: :data:`~filters.constants.TUBE_RADIUS` of the data's
    bounding-box diagonal) with ``n_sides`` sides around the lines of ``data`` (a grid's line cells
    too), capped at their ends with ``capping`` (PyVista's ``tube``); its faces are dropped.
    Raises ``ValueError`` when the data has no lines."""
    lines = _lines(data)
    if lines.n_lines == 0:
        raise ValueError(f"the data has no lines to draw as tubes ({data.n_cells} cells, none a line); "
                         f"it has {array_names(data)}")
    return tubes(lines, default_radius(data) if radius is None else radius, n_sides, capping)
