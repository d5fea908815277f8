"""Object transforms of a pipeline file as 4x4 matrices (docs/README.md: scale, rotate about x, y, z, translate)."""
from __future__ import annotations

import numpy as np

from pipeline.config.schema import TransformConfig


def rotation(axis: int, degrees: float) -> np.ndarray:
    """Right-handed rotation by ``degrees`` about coordinate axis 0, 1 or 2, as a 3x3 matrix."""
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    m = np.eye(3)
    m[i, i], m[i, j], m[j, i], m[j, j] = c, -s, s, c
    return m


def object_matrix(t: TransformConfig) -> np.ndarray:
    """``translate · Rz · Ry · Rx · scale``: scale first, then rotate about x, y, z, then translate."""
    m = np.eye(4)
    m[:3, :3] = rotation(2, t.rotate[2]) @ rotation(1, t.rotate[1]) @ rotation(0, t.rotate[0]) @ np.diag(t.scale)
    m[:3, 3] = t.translate
    return m


def is_identity(t: TransformConfig) -> bool:
    return t.scale == (1.0, 1.0, 1.0) and t.rotate == (0.0, 0.0, 0.0) and t.translate == (0.0, 0.0, 0.0)
