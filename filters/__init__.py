"""Mesh filters: each takes a ``pyvista.PolyData`` and returns a new one, never mutating its input.

Array functions at their cores (after trimesh); VTK or pymeshlab where it already
does a step well. Independent of shadepipe's pipeline: nothing here knows a pipeline file.

May import: nothing of ours.
"""
from filters.clean import clean
from filters.contour import contour
from filters.curvature import curvature
from filters.decimate import decimate
from filters.explode import explode_faces, face_normals
from filters.normals import normals
from filters.smooth import smooth
from filters.elevation import elevation
from filters.extract_surface import extract_surface
from filters.tangents import texture_derivatives, texture_tangents
from filters.texture_map import texture_map
from filters.threshold import threshold
from filters.transform import transform

__all__ = [
    "clean", "contour", "curvature", "decimate", "elevation", "explode_faces", "extract_surface", "face_normals",
    "normals", "smooth", "texture_derivatives", "texture_map", "texture_tangents", "threshold", "transform",
]
