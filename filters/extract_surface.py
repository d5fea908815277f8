"""The outer surface of a grid or volume, as PyVista's ``add_mesh`` shows it."""
from __future__ import annotations

import pyvista as pv


def extract_surface(data: pv.DataSet) -> pv.PolyData:
    """Return the outer surface of ``data`` (VTK's dataset surface filter, as PyVista's
    ``add_mesh`` shows a grid), with its point and cell arrays."""
    return data.extract_surface(pass_pointid=False, pass_cellid=False, algorithm="dataset_surface")
