"""The shading frame ``(n, t, b)``, built once per point by the composer (and by the float64
references) for a model that declares ``frame``: ``t`` is the direction field with its ``n``
part removed, normalised (where that is (nearly) zero, ``n × a`` with ``a`` the axis of the
object's frame, the world's for a pipeline file, least aligned with ``n``), ``b = n × t``. It is
built after the surface stage, so it follows a normal or bump map's ``n``; models read ``s.t``
and ``s.b`` and build no frame of their own.

The GPU shades in view space: the object's axes reach it as the view uniforms
:data:`FRAME_AXES` (those axes in view space), so the fallback is the same whatever the camera.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from pipeline.lighting.shading_point import ShadingPoint
from pipeline.values.rows import dot, unit

#: A tangent whose part perpendicular to ``n`` is shorter than this is taken as parallel to ``n``.
PARALLEL_TANGENT = 1e-4
#: Two axes whose |cosines| with ``n`` differ by at most this count as equally aligned: the first
#: (x before y before z) is taken, so float32 rounding in view space breaks no tie.
AXIS_TIE = 1e-4
#: The view uniforms that hold the object frame's x, y and z axes in view space.
FRAME_AXES = ("sp_axis_x", "sp_axis_y", "sp_axis_z")

FRAME_GLSL = f"""\
vec3 sp_orthonormal_tangent(vec3 n, vec3 t) {{
  vec3 u = t - n * dot(n, t);
  if (length(u) > {PARALLEL_TANGENT:.1e}) return normalize(u);
  // the object frame's axis least aligned with n (its axes given in view space)
  vec3 m = abs(vec3(dot(n, {FRAME_AXES[0]}), dot(n, {FRAME_AXES[1]}), dot(n, {FRAME_AXES[2]})));
  vec3 a = m.x <= m.y + {AXIS_TIE:.1e} && m.x <= m.z + {AXIS_TIE:.1e} ? {FRAME_AXES[0]}
         : (m.y <= m.z + {AXIS_TIE:.1e} ? {FRAME_AXES[1]} : {FRAME_AXES[2]});
  return normalize(cross(n, a));
}}
"""
#: The statements that build the frame of the shading point ``s`` (its ``n`` and ``t`` filled).
FRAME_LINES = "  s.t = sp_orthonormal_tangent(s.n, s.t);\n  s.b = cross(s.n, s.t);\n"


def orthonormal_tangent(n: np.ndarray, t: np.ndarray) -> np.ndarray:
    """``t`` with its ``n`` part removed, normalised; ``n × a`` where that is (nearly) zero, ``a``
    the world axis least aligned with ``n`` (ties within :data:`AXIS_TIE` to the first)."""
    u = t - n * dot(n, t)
    length = np.linalg.norm(u, axis=1, keepdims=True)
    m = np.abs(n)
    pick = np.where((m[:, 0] <= m[:, 1] + AXIS_TIE) & (m[:, 0] <= m[:, 2] + AXIS_TIE), 0,
                    np.where(m[:, 1] <= m[:, 2] + AXIS_TIE, 1, 2))
    a = np.eye(3)[pick]
    return np.where(length > PARALLEL_TANGENT, u / np.maximum(length, 1e-300), unit(np.cross(n, a)))


def shading_frame(s: ShadingPoint) -> ShadingPoint:
    """``s`` with ``t`` orthonormalised against ``n`` and ``b = n × t``: the twin of :data:`FRAME_LINES`."""
    t = orthonormal_tangent(s.n, s.t)
    return replace(s, t=t, b=np.cross(s.n, t))
