"""Holes in a surface closed with new faces (PyVista's ``fill_holes``)."""
from __future__ import annotations

import pyvista as pv

from filters import _vtk


def fill_holes(mesh: pv.PolyData, hole_size: float) -> pv.PolyData:
    """Return ``mesh`` with every hole whose boundary fits in a sphere of radius ``hole_size``
    (world units) closed by new faces (VTK's fill-holes filter, as PyVista's ``fill_holes``).
    When faces were added, the normals it carried are dropped (a new face would take its rim's
    normals); shading computes them anew."""
    out = _vtk.triangles(mesh).fill_holes(hole_size)
    return _vtk.drop_normals(out) if out.n_cells > mesh.n_cells else out
