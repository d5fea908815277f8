"""Mesh filters: each takes a ``pyvista.PolyData`` and returns a new one, never mutating its input."""
from filters.clean import clean
from filters.curvature import curvature
from filters.explode import explode_faces, face_normals
from filters.normals import normals
from filters.tangents import texture_tangents
from filters.transform import transform

__all__ = ["clean", "curvature", "explode_faces", "face_normals", "normals", "texture_tangents", "transform"]
