"""Which normal a surface point is shaded with (``two_sided``: docs/README.md), decided here once for the shader
composer and the float64 references alike.

A point is on a back face where the face turns away from the viewer. On a two-sided object a
back face is shaded with ``−n``, lit from the side that is seen; on a one-sided object every
face, back faces included, is shaded with its own ``n``.
"""
from __future__ import annotations

import numpy as np


def flips_back_faces(two_sided: bool) -> bool:
    """Whether back faces are shaded with ``−n``: on two-sided objects only."""
    return bool(two_sided)


def flipped(back: np.ndarray, two_sided: bool) -> np.ndarray:
    """``(N,)`` bool: which points are shaded with ``−n``, for ``back``, whether each lies on a back face."""
    return np.asarray(back, dtype=bool) & flips_back_faces(two_sided)


def shaded_normals(n: np.ndarray, back: np.ndarray, two_sided: bool) -> np.ndarray:
    """The normals ``(N, 3)`` that points with their own normals ``n`` are shaded with."""
    return np.where(flipped(back, two_sided)[:, None], -n, n)


def fragment_normal_glsl(name: str, two_sided: bool) -> str:
    """GLSL statements turning ``name``, a fragment's normal negated on back faces (as VTK's
    fragment template hands ``normalVCVSOutput`` over), into the shaded normal."""
    return "" if flips_back_faces(two_sided) else f"  if (!gl_FrontFacing) {name} = -{name};  // one-sided: its own n\n"
