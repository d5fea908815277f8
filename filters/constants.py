"""Numeric tolerances of the mesh filters, in one place."""

#: A 3x3 transform whose |determinant| is below this (relative to its largest entry cubed) is singular.
SINGULAR_DETERMINANT = 1e-12
