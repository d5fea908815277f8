"""Numeric tolerances of the mesh filters, in one place."""

#: A 3x3 transform whose |determinant| is below this (relative to its largest entry cubed) is singular.
SINGULAR_DETERMINANT = 1e-12

#: A triangle whose height over its longest edge is at most this fraction of that edge is
#: degenerate (collinear or zero-area): its normal is not resolved in float32 arithmetic
#: (direction error ~ float32 eps / this ~ 0.1 rad), so ``clean`` drops it and ``normals``
#: gives it no weight.
DEGENERATE_FACE = 1e-6

#: Normal of a vertex with no non-degenerate face anywhere in its connected neighbourhood
#: (an unreferenced point, or a component made only of degenerate faces).
FALLBACK_NORMAL = (0.0, 0.0, 1.0)

#: Faces per block in ``weighted_vertex_normals`` and ``clean.degenerate_faces``: their
#: buffers (about 40 and 220 bytes a face) are reused, instead of full-size temporaries that
#: each cost fresh pages.
NORMALS_BLOCK = 1 << 16

#: A vertex normal whose cosine with a face's normal is at most this counts as flipped
#: against that face when curvature rotates the vertex frame into the face plane.
FLIPPED_NORMALS = -1.0 + 1e-6

#: Point arrays that hold tangent directions: mapped by an object transform's matrix itself
#: (normals take its inverse transpose) and renormalised.
TANGENT_ARRAYS = ("Tangent", "curvature_max", "curvature_min")
#: Of those, the ones that are unit by definition, renormalised where a face averages its corners
#: (``explode_faces``). ``Tangent`` is not: its length can carry a weight (gooch_metal's curvature
#: fade), so a face takes the field's mean at its centroid, as Phong interpolation would there.
UNIT_DIRECTION_ARRAYS = ("curvature_max", "curvature_min")

#: Tubes drawn around lines (slice, streamlines, feature_edges, tube) whose radius is not given
#: are this fraction of the data's bounding-box diagonal thick in radius: about 3 pixels when the
#: data fills a 600-pixel view.
TUBE_RADIUS = 0.005

#: Shortest axis of ``texture_map``'s cylinder and sides of its plane (``point_u − origin``,
#: ``point_v − origin``). VTK squares them (|a|², a cross product of two): below about 1e-154
#: that underflows to 0 and VTK logs "Bad cylinder axis" or "Bad plane definition" and makes no
#: coordinates. A coordinate is a distance over this length, so with coordinates within ±1e15
#: (shadepipe's MAX_COORDINATE) it stays below 1e30, inside float32. Shadepipe's smallest mesh
#: (MIN_EXTENT) is as long.
SHORTEST_TEXTURE_AXIS = 1e-15
