"""Isosurfaces of a point array, their faces turned towards increasing values."""
from __future__ import annotations

import numpy as np
import pyvista as pv

from filters.arrays import point_array


def contour(data: pv.DataSet, array: str, values: list[float]) -> pv.PolyData:
    """Return the isosurfaces ``array = v`` for each of ``values`` (VTK's contour filter), as
    triangles carrying the data's point arrays interpolated onto them.

    Every triangle is wound so that its right-handed normal points towards increasing
    ``array`` (the gradient, from VTK's gradient filter): a distance field's isosurface faces
    outward, whatever order the contour filter emitted its corners in. Raises ``ValueError``
    for a missing array or values that cut nothing.
    """
    field = point_array(data, array)
    if field.ndim != 1:
        raise ValueError(f"contour needs a scalar array; {array!r} has {field.shape[1]} components")
    work = data.copy(deep=False)
    work.point_data[array] = field
    work = work.compute_derivative(scalars=array, gradient="_gradient")
    surface = work.contour(isosurfaces=list(values), scalars=array, compute_normals=False, method="contour")
    surface = surface.triangulate() if surface.n_cells else surface
    if surface.n_cells == 0:
        lo, hi = np.nanmin(field), np.nanmax(field)
        raise ValueError(f"no isosurface of {array!r} at {list(values)}: its values span [{lo:g}, {hi:g}]")
    faces = surface.regular_faces.copy()
    points = np.asarray(surface.points, dtype=np.float64)
    gradient = np.asarray(surface.point_data["_gradient"], dtype=np.float64)[faces].mean(axis=1)
    normal = np.cross(points[faces[:, 1]] - points[faces[:, 0]], points[faces[:, 2]] - points[faces[:, 0]])
    backwards = np.einsum("ij,ij->i", normal, gradient) < 0
    faces[backwards] = faces[backwards][:, [0, 2, 1]]
    out = pv.PolyData(points, pv.CellArray.from_regular_cells(faces))
    for name in surface.point_data.keys():
        if name not in ("_gradient", "Normals"):
            out.point_data[name] = surface.point_data[name]
    return out
