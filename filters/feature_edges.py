"""A surface's feature edges (PyVista's ``extract_feature_edges``), drawn as tubes."""
from __future__ import annotations

import pyvista as pv

from filters.arrays import array_names
from filters.tube import default_radius, tubes


def feature_edges(mesh: pv.PolyData, feature_angle: float = 30.0, boundary_edges: bool = True,
                  non_manifold_edges: bool = True, feature_edges: bool = True, manifold_edges: bool = True,
                  radius: float | None = None, n_sides: int = 20) -> pv.PolyData:
    """Return tubes of ``radius`` (omitted: :data:`~filters.constants.TUBE_RADIUS` of the mesh's
    diagonal) with ``n_sides`` sides around the edges of ``mesh`` of the kinds asked for (VTK's
    feature-edges filter, as PyVista's ``extract_feature_edges``): boundary edges (one face),
    non-manifold edges (three or more), feature edges (faces meeting at more than
    ``feature_angle`` degrees), manifold edges (every edge of two faces; VTK draws them only with
    ``feature_edges`` off).
    The faces are dropped: a second object of the same source draws them. Raises ``ValueError``
    when there is no such edge."""
    edges = mesh.extract_feature_edges(feature_angle=feature_angle, boundary_edges=boundary_edges,
                                       non_manifold_edges=non_manifold_edges, feature_edges=feature_edges,
                                       manifold_edges=manifold_edges)
    if edges.n_lines == 0:
        raise ValueError(f"the surface has no such edge (feature angle {feature_angle:g}°; {mesh.n_cells} faces; "
                         f"{array_names(mesh)})")
    return tubes(edges, default_radius(mesh) if radius is None else radius, n_sides)
