"""Rigid and affine transforms of meshes, with normals carried by the inverse transpose."""
from __future__ import annotations

import numpy as np
import pyvista as pv

from filters.constants import SINGULAR_DETERMINANT, TANGENT_ARRAYS


def transform(mesh: pv.PolyData, matrix: np.ndarray) -> pv.PolyData:
    """Return a copy of ``mesh`` with points mapped by the 4x4 affine ``matrix``.

    Point normals (``point_data["Normals"]``) and cell normals are mapped by the inverse
    transpose of the upper-left 3x3 block and renormalised
    (``n_new = T^-T n``); tangent arrays (:data:`~filters.constants.TANGENT_ARRAYS`)
    lie in the surface and are mapped by the block itself, then renormalised. A mirroring matrix (negative determinant) also reverses
    the face winding so that the right-handed face normals keep pointing outwards.

    Raises ``ValueError`` for a singular or non-finite matrix.
    """
    m = np.asarray(matrix, dtype=np.float64)
    if m.shape != (4, 4) or not np.all(np.isfinite(m)):
        raise ValueError("transform matrix must be a finite 4x4 array")
    linear = m[:3, :3]
    det = float(np.linalg.det(linear))
    scale = float(np.abs(linear).max()) or 1.0
    if abs(det) <= SINGULAR_DETERMINANT * scale**3:
        raise ValueError(f"transform matrix is singular (determinant {det:.3g}); a scale of 0 flattens the mesh")
    # Arrays the transform leaves as they are are shared with the input, as VTK's filters
    # share them; the face list too, unless it is reversed below.
    out = mesh.copy(deep=det < 0)
    points = np.asarray(mesh.points, dtype=np.float64)
    out.SetPoints(pv.vtk_points(points @ linear.T + m[:3, 3], deep=True))
    normal_matrix = np.linalg.inv(linear).T
    for data in (out.point_data, out.cell_data):
        if "Normals" in data:
            data["Normals"] = _mapped_directions(data["Normals"], normal_matrix)
            data.active_normals_name = "Normals"
        for name in TANGENT_ARRAYS:
            if name in data:
                data[name] = _mapped_directions(data[name], linear)
    if det < 0 and out.n_cells > 0:
        out.flip_faces(inplace=True)  # keeps the (already transformed) normals as they are
    return out


def _mapped_directions(directions, matrix: np.ndarray) -> np.ndarray:
    """Rows mapped by a 3x3 ``matrix`` and made unit length again (zero rows stay zero), float32."""
    d = np.asarray(directions, dtype=np.float64) @ matrix.T
    length = np.linalg.norm(d, axis=1, keepdims=True)
    return np.divide(d, length, out=np.zeros_like(d), where=length > 0).astype(np.float32)
