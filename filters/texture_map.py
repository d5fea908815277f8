"""Texture coordinates projected onto a surface: VTK's plane, sphere and cylinder mappings (as
PyVista's ``texture_map_to_plane`` / ``_sphere`` / ``_cylinder``)."""
from __future__ import annotations

import numpy as np
import pyvista as pv
from vtkmodules.vtkFiltersTexture import vtkTextureMapToCylinder, vtkTextureMapToPlane, vtkTextureMapToSphere

from filters.constants import SHORTEST_TEXTURE_AXIS


def _vector(value, name: str) -> tuple[float, float, float]:
    v = np.asarray(value, dtype=np.float64)
    if v.shape != (3,) or not np.isfinite(v).all():
        raise ValueError(f"texture_map {name} must be three finite numbers")
    return tuple(float(c) for c in v)


def _long_enough(side: np.ndarray, what: str, start: str) -> None:
    """Refuse a side of the projection shorter than :data:`~filters.constants.SHORTEST_TEXTURE_AXIS`."""
    scale = float(np.abs(side).max())
    length = scale * float(np.linalg.norm(side / scale)) if scale else 0.0  # scaled: no square underflows
    if not length >= SHORTEST_TEXTURE_AXIS:
        raise ValueError(f"texture_map {what} {length:.3g} from {start}; at least {SHORTEST_TEXTURE_AXIS:g} "
                         "(texture coordinates are distances over that length)")


def texture_map(mesh: pv.PolyData, plane: dict | None = None, sphere: dict | None = None,
                cylinder: dict | None = None) -> pv.PolyData:
    """Return a copy of ``mesh`` whose active texture coordinates are one projection, the one given:

    - ``plane: {origin, point_u, point_v}``: ``u = (p − origin)·a / |a|²`` with ``a = point_u −
      origin``, ``v`` likewise along ``point_v − origin`` (all three omitted: VTK fits a plane to
      the points); ``vtkTextureMapToPlane``.
    - ``sphere: {center}``: ``u`` from the longitude (0 to 1 and back, so no seam), ``v`` from the
      latitude, about ``center`` (omitted: the points' mean); ``vtkTextureMapToSphere``.
    - ``cylinder: {point1, point2}``: ``u`` around the axis ``point1 → point2`` (likewise no seam),
      ``v`` along it (omitted: VTK fits the axis); ``vtkTextureMapToCylinder``.

    Raises ``ValueError`` for no or several projections, or a degenerate plane or axis.
    """
    given = [(name, params) for name, params in (("plane", plane), ("sphere", sphere), ("cylinder", cylinder))
             if params is not None]
    if len(given) != 1:
        raise ValueError("texture_map takes exactly one of plane, sphere, cylinder")
    (kind, params), = given
    params = {k: v for k, v in params.items() if v is not None}
    if kind == "plane":
        algorithm = vtkTextureMapToPlane()
        if params:
            if set(params) != {"origin", "point_u", "point_v"}:
                raise ValueError("texture_map plane takes origin, point_u and point_v together, or none of them")
            origin, pu, pv_ = (np.asarray(_vector(params[k], k)) for k in ("origin", "point_u", "point_v"))
            _long_enough(pu - origin, "plane's point_u is", "its origin")
            _long_enough(pv_ - origin, "plane's point_v is", "its origin")
            if np.linalg.norm(np.cross(pu - origin, pv_ - origin)) == 0:
                raise ValueError("texture_map plane's point_u and point_v must not be in line with its origin")
            algorithm.SetOrigin(*origin)
            algorithm.SetPoint1(*pu)
            algorithm.SetPoint2(*pv_)
            algorithm.AutomaticPlaneGenerationOff()
        else:
            algorithm.AutomaticPlaneGenerationOn()
    elif kind == "sphere":
        algorithm = vtkTextureMapToSphere()
        if "center" in params:
            algorithm.SetCenter(*_vector(params["center"], "center"))
            algorithm.AutomaticSphereGenerationOff()
        algorithm.PreventSeamOn()
    else:
        algorithm = vtkTextureMapToCylinder()
        if params:
            if set(params) != {"point1", "point2"}:
                raise ValueError("texture_map cylinder takes point1 and point2 together, or neither")
            p1, p2 = _vector(params["point1"], "point1"), _vector(params["point2"], "point2")
            _long_enough(np.subtract(p2, p1), "cylinder's point2 is", "point1")
            algorithm.SetPoint1(*p1)
            algorithm.SetPoint2(*p2)
            algorithm.AutomaticCylinderGenerationOff()
        algorithm.PreventSeamOn()
    algorithm.SetInputData(mesh)
    algorithm.Update()
    out = pv.wrap(algorithm.GetOutput())
    uv = out.active_texture_coordinates
    if uv is None or not np.isfinite(np.asarray(uv)).all():
        raise ValueError(f"texture_map {kind} gave no finite texture coordinates for this mesh")
    return out
