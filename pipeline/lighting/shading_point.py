"""The records every lighting model reads: the surface point and one light sample.

One shading-point record (after three.js's ``GeometricContext`` and Mitsuba's
``SurfaceInteraction``) in two twins: the GLSL struct ``sp_ShadingPoint`` and the NumPy
:class:`ShadingPoint` over ``(N, …)`` arrays. Both always hold ``n`` (unit normal), ``p``
(position) and ``v`` (unit, towards the viewer); the optional members exist only when the
object's model asks for them (:data:`OPTIONAL_MEMBERS`), so a shader carries nothing its model
does not read:

- ``Cd``: the diffuse colour at the point (the material's colour today; per-point colours
  from data arrays go here too),
- ``t``: the model's direction field at the point (unit, not orthogonalised: the model
  decides what to do with its normal part),
- ``tw``: the direction field's length there before normalising (a weight the field carries:
  1 for a constant vector; gooch_metal's curvature field is scaled by how well defined it is),
- ``b``: with ``frame``, the shading frame's bitangent; ``t`` is then orthonormal to ``n``
  (:mod:`pipeline.lighting.frame`, built once by the composer).

A light sample is ``sp_LightSample {l, E}``: the unit direction towards the light and the
irradiance colour arriving (docs/lights.md), twin of :class:`LightSample`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Optional members of the shading point, by the name a model declares in ``needs``.
OPTIONAL_MEMBERS = {"color": "vec3 Cd;", "tangent": "vec3 t;", "tangent_weight": "float tw;", "frame": "vec3 b;"}


def shading_point_glsl(needs: frozenset[str]) -> str:
    """The GLSL declarations of ``sp_ShadingPoint`` (with only the members in ``needs``) and ``sp_LightSample``."""
    members = "".join(f"  {decl}\n" for name, decl in OPTIONAL_MEMBERS.items() if name in needs)
    return (
        "struct sp_ShadingPoint {\n  vec3 n;\n  vec3 p;\n  vec3 v;\n" + members + "};\n"
        "struct sp_LightSample {\n  vec3 l;\n  vec3 E;\n};\n"
    )


@dataclass
class ShadingPoint:
    """Float64 twin of ``sp_ShadingPoint``: rows are surface points, all vectors unit length."""

    n: np.ndarray  # (N, 3)
    p: np.ndarray  # (N, 3)
    v: np.ndarray  # (N, 3)
    Cd: np.ndarray | None = None  # (N, 3), when the model needs "color"
    t: np.ndarray | None = None  # (N, 3), when the model needs "tangent"
    tw: np.ndarray | None = None  # (N, 1), when the model needs "tangent_weight"
    b: np.ndarray | None = None  # (N, 3), when the model needs "frame"

    def flipped(self) -> ShadingPoint:
        """The same points seen from the other side (``n → −n``, so ``b = n × t`` too), for two-sided shading."""
        return ShadingPoint(-self.n, self.p, self.v, self.Cd, self.t, self.tw, None if self.b is None else -self.b)

    def select(self, mask: np.ndarray) -> ShadingPoint:
        """The rows where ``mask`` is true."""
        pick = lambda a: None if a is None else a[mask]  # noqa: E731
        return ShadingPoint(self.n[mask], self.p[mask], self.v[mask], pick(self.Cd), pick(self.t), pick(self.tw), pick(self.b))


@dataclass
class LightSample:
    """Float64 twin of ``sp_LightSample``: ``l`` (N, 3) unit towards the light, ``E`` (N, 3) irradiance colour."""

    l: np.ndarray
    E: np.ndarray
