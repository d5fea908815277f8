"""Row-wise vector arithmetic over ``(N, 3)`` arrays, as every float64 twin of a GLSL unit does it."""
from __future__ import annotations

import numpy as np


def dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise dot product of ``(N, 3)`` arrays, shape ``(N, 1)``."""
    return np.einsum("ij,ij->i", a, b)[:, None]


def unit(a: np.ndarray) -> np.ndarray:
    """Rows of ``a`` scaled to unit length; zero rows stay zero."""
    length = np.linalg.norm(a, axis=1, keepdims=True)
    return np.divide(a, length, out=np.zeros_like(a), where=length > 0)
