"""Points moved along their normals by a scalar array (PyVista's ``warp_by_scalar``)."""
from __future__ import annotations

import pyvista as pv

from filters.arrays import checked_array


def warp_by_scalar(data: pv.DataSet, scalars: str, factor: float = 1.0, normal=None) -> pv.DataSet:
    """Return ``data`` with each point moved by ``factor × scalars`` along its normal, or along
    ``normal`` when given (VTK's warp-scalar filter; a data set without point normals moves
    along +z). VTK's filter drops the point normals (they no longer fit), so shading
    computes them anew. Raises ``ValueError`` unless ``scalars`` is a point array of one component."""
    checked_array(data, scalars, (1,), points=True)
    return data.warp_by_scalar(scalars=scalars, factor=factor, normal=normal)
