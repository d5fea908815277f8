"""Points moved by a vector array (PyVista's ``warp_by_vector``): a deformed shape."""
from __future__ import annotations

import pyvista as pv

from filters.arrays import checked_array


def warp_by_vector(data: pv.DataSet, vectors: str, factor: float = 1.0) -> pv.DataSet:
    """Return ``data`` with each point moved by ``factor × vectors`` (a displacement field:
    VTK's warp-vector filter). VTK's filter drops the point normals (they no longer fit), so shading
    computes them anew. Raises ``ValueError`` unless ``vectors`` is a point array of three
    components."""
    checked_array(data, vectors, (3,), points=True)
    return data.warp_by_vector(vectors=vectors, factor=factor)
