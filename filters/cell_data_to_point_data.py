"""Cell arrays averaged onto the points (PyVista's ``cell_data_to_point_data``)."""
from __future__ import annotations

import pyvista as pv

from filters.arrays import array_names


def cell_data_to_point_data(data: pv.DataSet, pass_cell_data: bool = False) -> pv.DataSet:
    """Return ``data`` whose cell arrays became point arrays, each point the mean of its cells'
    values (VTK's cell-data-to-point-data filter), so they vary smoothly across faces; the cell
    arrays stay too with ``pass_cell_data``. Cell normals are not averaged (that would blur
    creases): shading computes point normals anew. Raises ``ValueError`` when there is no cell
    array."""
    if not data.cell_data.keys():
        raise ValueError(f"the data has no cell array to convert ({array_names(data)})")
    out = data.cell_data_to_point_data(pass_cell_data=pass_cell_data)
    if "Normals" in data.cell_data:
        out.point_data.pop("Normals", None)
    return out
