"""Finer triangles: each split into four, ``nsub`` times (PyVista's ``subdivide``)."""
from __future__ import annotations

import pyvista as pv

from filters import _vtk

#: Most triangles a subdivide may make (each level quadruples them): 16M triangles take about
#: 2.5 GiB to shade smoothly (``pipeline.scene.mesh.BYTES_PER_TRIANGLE``).
MAX_FACES = 1 << 24


def subdivided_faces(triangles: int, nsub: int) -> int:
    """Triangles ``nsub`` subdivisions make of ``triangles``; ``ValueError`` past :data:`MAX_FACES`."""
    if (made := triangles * 4**nsub) > MAX_FACES:
        raise ValueError(f"{nsub} subdivisions of {triangles} triangles make {made} triangles, more than {MAX_FACES}; use fewer")
    return made


def subdivide(mesh: pv.PolyData, nsub: int, subfilter: str = "linear") -> pv.PolyData:
    """Return ``mesh`` (triangulated) with every triangle split into four ``nsub`` times (PyVista's
    ``subdivide``): ``linear`` keeps the shape (new points at edge midpoints), ``butterfly``
    (Dyn et al. 1990, interpolating) and ``loop`` (Loop 1987, approximating) round it. Normals it
    carried are dropped; shading computes them anew. Raises ``ValueError`` beyond 2²⁴
    (:data:`MAX_FACES`) triangles."""
    tri = _vtk.triangles(mesh)
    subdivided_faces(tri.n_cells, nsub)
    return _vtk.drop_normals(tri.subdivide(nsub, subfilter=subfilter))
