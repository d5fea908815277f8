"""Small VTK helpers shared by the filters."""
from __future__ import annotations

import numpy as np
import pyvista as pv
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkDataSetAttributes
from vtkmodules.vtkFiltersCore import vtkTriangleFilter


def triangles(mesh: pv.PolyData) -> pv.PolyData:
    """``mesh`` itself if it holds only triangles, else a triangulated copy without lines and vertices."""
    polys = mesh.GetPolys()
    # polygons have at least three points, so three ids per polygon means all are triangles
    if mesh.n_cells == polys.GetNumberOfCells() and polys.GetNumberOfConnectivityIds() == 3 * polys.GetNumberOfCells():
        return mesh
    tri = vtkTriangleFilter()
    tri.SetInputData(mesh)
    tri.PassVertsOff()
    tri.PassLinesOff()
    tri.Update()
    return pv.wrap(tri.GetOutput())


def faces(mesh: pv.PolyData) -> np.ndarray:
    """``(n, 3) int`` triangle connectivity of an all-triangle ``mesh`` (a view, not a copy)."""
    return vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)


def check_finite(points: np.ndarray) -> None:
    """Raise ``ValueError`` naming how many of ``points`` have a NaN or infinite coordinate."""
    if np.isfinite(points).all():
        return
    bad = int(np.count_nonzero(~np.isfinite(points).all(axis=1)))
    raise ValueError(f"{bad} of {len(points)} points have non-finite (NaN or infinite) coordinates")


def copy_attributes(source: pv.DataSetAttributes, target: pv.DataSetAttributes, index: np.ndarray) -> None:
    """Copy every array of ``source`` (point or cell data) taken at ``index`` into ``target``,
    keeping which arrays are the active scalars, normals, texture coordinates and so on."""
    for name, array in source.items():
        picked = np.asarray(array)[index]
        if len(picked) == 0:  # PyVista refuses empty arrays; an empty result has no data anyway
            return
        target[name] = picked
    for kind in range(vtkDataSetAttributes.NUM_ATTRIBUTES):
        active = source.GetAttribute(kind)
        if active is not None and active.GetName():
            target.SetActiveAttribute(active.GetName(), kind)


def drop_normals(data: pv.DataSet) -> pv.DataSet:
    """``data`` without its point and cell ``Normals`` (a filter moved or added points they no
    longer fit; shading computes them anew), in place; returns it."""
    data.point_data.pop("Normals", None)
    data.cell_data.pop("Normals", None)
    return data
