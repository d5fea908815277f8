"""Mesh filters: each takes a ``pyvista.PolyData`` and returns a new one, never mutating its input."""
from filters.explode import explode_faces, face_normals
from filters.transform import transform

__all__ = ["explode_faces", "face_normals", "transform"]
