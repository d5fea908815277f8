"""Mesh and data filters: each takes a ``pyvista.PolyData`` (or, the data filters, any data set)
and returns a new one, never mutating its input.

Array functions at their cores (after trimesh); VTK or pymeshlab where it already
does a step well. Independent of shadepipe's pipeline: nothing here knows a pipeline file.

May import: nothing of ours.
"""
from filters.cell_data_to_point_data import cell_data_to_point_data
from filters.clean import clean
from filters.clip import clip
from filters.connectivity import connectivity
from filters.contour import contour
from filters.curvature import curvature
from filters.decimate import decimate
from filters.explode import explode_faces, face_normals
from filters.feature_edges import feature_edges
from filters.fill_holes import fill_holes
from filters.glyph import glyph
from filters.normals import normals
from filters.point_data_to_cell_data import point_data_to_cell_data
from filters.slice import slice  # noqa: A004 (the filter's name)
from filters.smooth import smooth
from filters.elevation import elevation
from filters.extract_surface import extract_surface
from filters.streamlines import streamlines
from filters.subdivide import subdivide
from filters.tangents import texture_derivatives, texture_tangents
from filters.texture_map import texture_map
from filters.threshold import threshold
from filters.transform import transform
from filters.tube import tube
from filters.warp_by_scalar import warp_by_scalar
from filters.warp_by_vector import warp_by_vector

__all__ = [
    "cell_data_to_point_data", "clean", "clip", "connectivity", "contour", "curvature", "decimate", "elevation",
    "explode_faces", "extract_surface", "face_normals", "feature_edges", "fill_holes", "glyph", "normals",
    "point_data_to_cell_data", "slice", "smooth", "streamlines", "subdivide", "texture_derivatives", "texture_map",
    "texture_tangents", "threshold", "transform", "tube", "warp_by_scalar", "warp_by_vector",
]
