"""Windowed-sinc smoothing of surfaces (Taubin et al. 1996), through VTK."""
from __future__ import annotations

import numpy as np
import pyvista as pv

#: Most point-iterations one smooth may take: VTK's windowed sinc ran 20 iterations of a
#: 998,002-point sphere in 0.78 s (2026-12-17, 2 cores), 3.9e-8 s each, so 1e9 is about 40 s.
MAX_WORK = 10**9
#: Seconds per point-iteration on 2 cores shared with other work: 50 iterations of that sphere
#: took 3.76 s (benchmarks/RESULTS.md, scene work).
SECONDS_PER_POINT_ITERATION = 7.5e-8


def smooth_seconds(points: int, iterations: int) -> float:
    """Estimated seconds of ``iterations`` passes over ``points`` points; ``ValueError`` past :data:`MAX_WORK`."""
    if iterations * points > MAX_WORK:
        raise ValueError(f"{iterations} iterations of {points} points are more than {MAX_WORK:.0e} "
                         "point-iterations (about 40 s); use fewer iterations or a coarser mesh")
    return iterations * points * SECONDS_PER_POINT_ITERATION


def smooth(mesh: pv.PolyData, iterations: int = 20, pass_band: float = 0.1) -> pv.PolyData:
    """Return ``mesh`` smoothed by VTK's windowed-sinc filter (PyVista's ``smooth_taubin``):
    ``iterations`` passes, ``pass_band`` in (0, 2] (smaller smooths more). Points move, the
    topology and arrays stay; normals the mesh carried are dropped (they no longer fit), so a
    later ``normals`` step or the scene recomputes them.

    Raises ValueError for more than :data:`MAX_WORK` point-iterations (:func:`smooth_seconds`), and when the filter
    makes points non-finite (pass bands below about 1e-15 do, measured on a sphere, cube and torus).
    """
    smooth_seconds(mesh.n_points, iterations)
    out = mesh.smooth_taubin(n_iter=iterations, pass_band=pass_band, normalize_coordinates=True)
    bad = int(np.count_nonzero(~np.isfinite(np.asarray(out.points)).all(axis=1)))
    if bad:
        raise ValueError(f"smoothing made {bad} of {out.n_points} points non-finite (NaN); "
                         f"pass_band {pass_band:g} is too small")
    out.point_data.pop("Normals", None)
    return out
