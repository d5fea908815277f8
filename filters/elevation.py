"""A height array drawn on a surface: each point's position between two points."""
from __future__ import annotations

import numpy as np
import pyvista as pv


def elevation(mesh: pv.DataSet, low: tuple[float, float, float], high: tuple[float, float, float]) -> pv.DataSet:
    """Return a copy of ``mesh`` with point array ``elevation``: each point's position along
    ``low → high``, 0 at ``low`` and 1 at ``high``, clamped to [0, 1] (VTK's elevation filter)."""
    if np.array_equal(np.asarray(low, dtype=np.float64), np.asarray(high, dtype=np.float64)):
        raise ValueError("elevation needs low and high to be different points")
    out = mesh.elevation(low_point=low, high_point=high, scalar_range=(0.0, 1.0), preference="point", set_active=False)
    out.point_data["elevation"] = np.asarray(out.point_data.pop("Elevation"), dtype=np.float64)
    return out
