"""Mesh filters: each takes a ``pyvista.PolyData`` and returns a new one, never mutating its input."""
from filters.transform import transform

__all__ = ["transform"]
