"""The shading frame ``(n, t, b)``, built once per point by the composer (and by the float64
references) for a model that declares ``frame``: ``t`` is the direction field with its ``n``
part removed, normalised (where that is (nearly) zero, ``n × a`` with ``a`` the coordinate axis
least aligned with ``n``), ``b = n × t``. It is built after the surface stage, so it follows a
normal or bump map's ``n``; models read ``s.t`` and ``s.b`` and build no frame of their own.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from pipeline.lighting.shading_point import ShadingPoint
from pipeline.values.rows import dot, unit

#: A tangent whose part perpendicular to ``n`` is shorter than this is taken as parallel to ``n``.
PARALLEL_TANGENT = 1e-4

FRAME_GLSL = f"""\
vec3 sp_orthonormal_tangent(vec3 n, vec3 t) {{
  vec3 u = t - n * dot(n, t);
  if (length(u) > {PARALLEL_TANGENT:.1e}) return normalize(u);
  vec3 a = abs(n.x) <= abs(n.y) && abs(n.x) <= abs(n.z) ? vec3(1.0, 0.0, 0.0)
         : (abs(n.y) <= abs(n.z) ? vec3(0.0, 1.0, 0.0) : vec3(0.0, 0.0, 1.0));
  return normalize(cross(n, a));
}}
"""
#: The statements that build the frame of the shading point ``s`` (its ``n`` and ``t`` filled).
FRAME_LINES = "  s.t = sp_orthonormal_tangent(s.n, s.t);\n  s.b = cross(s.n, s.t);\n"


def orthonormal_tangent(n: np.ndarray, t: np.ndarray) -> np.ndarray:
    """``t`` with its ``n`` part removed, normalised; ``n × a`` where that is (nearly) zero."""
    u = t - n * dot(n, t)
    length = np.linalg.norm(u, axis=1, keepdims=True)
    a = np.zeros_like(n)
    absn = np.abs(n)
    pick = np.where((absn[:, 0] <= absn[:, 1]) & (absn[:, 0] <= absn[:, 2]), 0, np.where(absn[:, 1] <= absn[:, 2], 1, 2))
    a[np.arange(len(n)), pick] = 1.0
    return np.where(length > PARALLEL_TANGENT, u / np.maximum(length, 1e-300), unit(np.cross(n, a)))


def shading_frame(s: ShadingPoint) -> ShadingPoint:
    """``s`` with ``t`` orthonormalised against ``n`` and ``b = n × t``: the twin of :data:`FRAME_LINES`."""
    t = orthonormal_tangent(s.n, s.t)
    return replace(s, t=t, b=np.cross(s.n, t))
