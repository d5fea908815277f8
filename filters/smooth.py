"""Windowed-sinc smoothing of surfaces (Taubin et al. 1996), through VTK."""
from __future__ import annotations

import pyvista as pv


def smooth(mesh: pv.PolyData, iterations: int = 20, pass_band: float = 0.1) -> pv.PolyData:
    """Return ``mesh`` smoothed by VTK's windowed-sinc filter (PyVista's ``smooth_taubin``):
    ``iterations`` passes, ``pass_band`` in (0, 2] (smaller smooths more). Points move, the
    topology and arrays stay; normals the mesh carried are dropped (they no longer fit), so a
    later ``normals`` step or the scene recomputes them."""
    out = mesh.smooth_taubin(n_iter=iterations, pass_band=pass_band, normalize_coordinates=True)
    out.point_data.pop("Normals", None)
    return out
