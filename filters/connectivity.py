"""Connected regions of a data set (PyVista's ``connectivity``)."""
from __future__ import annotations

import pyvista as pv


def connectivity(data: pv.DataSet, extraction_mode: str = "all") -> pv.DataSet:
    """Return ``data`` with point and cell arrays ``RegionId`` (0 for the region of most cells,
    then in descending size: VTK's connectivity filter, as PyVista's ``connectivity``), all its
    regions (``extraction_mode: all``) or only the largest (``largest``)."""
    return data.connectivity(extraction_mode=extraction_mode)
