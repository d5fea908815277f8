"""Mesh filters: each takes a ``pyvista.PolyData`` and returns a new one, never mutating its input."""
from filters.clean import clean
from filters.curvature import curvature_directions
from filters.explode import explode_faces, face_normals
from filters.normals import normals
from filters.transform import transform

__all__ = ["clean", "curvature_directions", "explode_faces", "face_normals", "normals", "transform"]
