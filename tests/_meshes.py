"""Meshes with known answers, shared by the filter tests."""
from __future__ import annotations

import os

import numpy as np
import pyvista as pv
from scipy.spatial import ConvexHull

NUT = os.path.join(os.path.dirname(pv.__file__), "examples", "nut.ply")


def random_sphere(count: int, seed: int = 0) -> pv.PolyData:
    """Convex hull of ``count`` random points on the unit sphere, faces outward (irregular)."""
    points = np.random.default_rng(seed).normal(size=(count, 3))
    points /= np.linalg.norm(points, axis=1, keepdims=True)
    faces = ConvexHull(points).simplices.copy()
    a, b, c = (points[faces[:, k]] for k in range(3))
    inward = (np.cross(b - a, c - a) * a).sum(1) < 0
    faces[inward] = faces[inward][:, [0, 2, 1]]
    return pv.PolyData(points, pv.CellArray.from_regular_cells(faces))


def angle_error(normals: np.ndarray, exact: np.ndarray) -> np.ndarray:
    """Degrees between rows of two arrays of vectors."""
    a = np.asarray(normals, dtype=np.float64)
    b = np.asarray(exact, dtype=np.float64)
    cross = np.linalg.norm(np.cross(a, b), axis=1)  # atan2 keeps small angles exact, unlike arccos
    return np.degrees(np.arctan2(cross, (a * b).sum(1)))
