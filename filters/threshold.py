"""Keep the cells whose values of an array lie in a range."""
from __future__ import annotations

import pyvista as pv

from filters.arrays import point_array


def threshold(data: pv.DataSet, array: str, range: tuple[float, float]) -> pv.DataSet:  # noqa: A002 (the pipeline file's name)
    """Return the cells of ``data`` whose ``array`` values lie in ``[lo, hi]`` (PyVista's
    ``threshold``: for a point array, cells whose every point does), with all arrays. The
    result is an unstructured grid; a scene takes its outer surface. Raises ``ValueError`` for
    a missing array, a bad range or a range that keeps nothing."""
    point_array(data, array)  # the array must exist (point or cell)
    lo, hi = range
    if not lo <= hi:
        raise ValueError(f"threshold range must be [lo, hi] with lo <= hi, got {list(range)}")
    kept = data.threshold(value=(lo, hi), scalars=array, all_scalars=True)
    if kept.n_cells == 0:
        raise ValueError(f"no cell of the data has {array!r} in [{lo:g}, {hi:g}]")
    return kept
