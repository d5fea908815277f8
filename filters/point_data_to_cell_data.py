"""Point arrays averaged onto the cells (PyVista's ``point_data_to_cell_data``)."""
from __future__ import annotations

import pyvista as pv

from filters.arrays import array_names


def point_data_to_cell_data(data: pv.DataSet, pass_point_data: bool = False, categorical: bool = False) -> pv.DataSet:
    """Return ``data`` whose point arrays became cell arrays, each cell the mean of its points'
    values (with ``categorical``, the value most of its points hold), so a colour by one is one
    colour a face (VTK's point-data-to-cell-data filter); the point arrays stay too with
    ``pass_point_data``. Point normals are not averaged (the means are not unit): shading
    computes normals anew. Raises ``ValueError`` when there is no point array."""
    if not data.point_data.keys():
        raise ValueError(f"the data has no point array to convert ({array_names(data)})")
    out = data.point_data_to_cell_data(pass_point_data=pass_point_data, categorical=categorical)
    if "Normals" in data.point_data:
        out.cell_data.pop("Normals", None)
    return out
