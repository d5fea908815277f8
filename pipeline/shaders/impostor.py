"""The shading point of VTK's impostors: points drawn as spheres (``render_points_as_spheres``)
and lines drawn as tubes (``render_lines_as_tubes``), docs/python.md#points-and-lines.

VTK (9.7) draws a sphere as a point sprite and a tube as a strip its geometry shader widens, and
its fragment template computes their normal before ``//VTK::Light::Impl``, which shadepipe
replaces: the sprite's ``(x, y, √(1 − x² − y²))`` for a sphere, the strip's across-the-line
vector plus its depth part for a tube, both unit and facing the viewer (a sprite, and the strip
VTK emits, are always front-facing). VTK names it ``normalVCVSOutput`` for spheres and renames
every ``normalVCVSOutput`` to ``normalVCGSOutput`` in a program with a geometry shader, ours too,
so one name serves both. VTK's own lighting takes the centre (sphere) or the axis (tube),
``vertexVC``, as the lit point; shadepipe lights the point on the surface: the centre plus the
radius times the normal. The radius is VTK's ``ZCalcR`` (point size or line width ÷ (viewport
width × the projection's x scale)): in view units under a parallel projection, per unit of
distance from the eye under perspective, where VTK offsets the depth by the same amount.
"""
from __future__ import annotations

#: The impostor's normal, in view coordinates, as VTK's template computed it.
IMPOSTOR_NORMAL = "normalVCVSOutput"


def impostor_position(n: str) -> str:
    """The GLSL expression of the lit point on the impostor's surface, for its unit normal ``n``."""
    return f"vertexVC.xyz + ZCalcR * (cameraParallel == 1 ? 1.0 : -vertexVC.z) * {n}"
