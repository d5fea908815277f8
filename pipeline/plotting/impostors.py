"""What an actor draws (faces, points as spheres, lines as tubes), and which of those shadepipe shades.

PyVista's habits, as :func:`~pipeline.plotting.material.apply_material` (and
:func:`~pipeline.plotting.material.add_mesh`: ``pipeline.add_mesh(pl, cloud, material,
render_points_as_spheres=True, point_size=20)`` adds the points as they are when no ``filters``
are given) take them:

- ``add_mesh(points, render_points_as_spheres=True, point_size=...)``: each point is shaded
  as a sphere of the point's size, facing the viewer, with the normal VTK's own sphere
  impostor computes, lit at the point on the sphere (its centre plus the radius times the
  normal), so the viewer direction and point lights vary across it; points coloured by
  ``scalars`` keep their colours. So is a mesh of faces or lines drawn with ``style="points"``
  and spheres.
- ``add_mesh(lines, render_lines_as_tubes=True, line_width=...)`` (``line_width`` above 1: VTK
  draws thinner tubes as plain lines): each line is shaded as a tube of that width, with
  the normal of VTK's tube impostor, lit at the point on the tube. So is a mesh of faces
  drawn with ``style="wireframe"`` and tubes.
- Plain points, plain lines (no spheres, no tubes) and ``style="wireframe"`` without tubes have
  no normal to shade by: a :class:`~pipeline.errors.PipelineError` saying what to set. So is
  a mesh that mixes faces, lines and vertices (VTK draws each kind with its own program):
  split it into one mesh a kind.
- Spheres and tubes are shaded per pixel: ``interpolation="phong"`` and
  ``interpolation_space="perspective"`` only. Turning the spheres or tubes off later removes
  the material at the next render, with a ``RuntimeWarning``: VTK draws the points or lines
  plainly.
- They differ from VTK's own lighting of the same impostor only where VTK lights the centre or
  the axis instead: with point lights, or a perspective camera with a highlight.
"""
from __future__ import annotations

from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkRenderingCore import VTK_POINTS, VTK_WIREFRAME, vtkActor

from pipeline.errors import PipelineError
from pipeline.plotting.actors import mesh_of
from pipeline.plotting.arguments import argument_error

#: What VTK draws each kind of cell as, by the property's representation.
_DRAWN = {VTK_POINTS: ("points", "points", "points"), VTK_WIREFRAME: ("points", "lines", "lines")}
_SURFACE = ("points", "lines", "faces")


def drawn_impostor(actor: vtkActor) -> str | None:
    """What ``actor`` draws: None for faces, ``"sphere"`` or ``"tube"`` for VTK's impostors;
    :class:`~pipeline.errors.PipelineError` for plain points or lines (saying what to set) and
    for a mix of faces, lines and points."""
    prop = actor.GetProperty()
    data = mesh_of(actor)
    if not isinstance(data, vtkPolyData):
        if data is not None and data.GetNumberOfCells() and data.GetMaxSpatialDimension() < 2:
            raise argument_error("actor", "this actor's dataset has only lines or points: give it as a PolyData "
                                 "(dataset.extract_geometry()) drawn as spheres or tubes")
        return None
    counts = (data.GetNumberOfVerts(), data.GetNumberOfLines(), data.GetNumberOfPolys() + data.GetNumberOfStrips())
    drawn = {kind for kind, n in zip(_DRAWN.get(prop.GetRepresentation(), _SURFACE), counts) if n}
    contents = f"{counts[2]} faces, {counts[1]} lines and {counts[0]} vertices"
    if len(drawn) != 1:
        what = " and ".join(sorted(drawn)) if drawn else "nothing"
        raise argument_error("actor", f"this actor draws {what} (its mesh has {contents}); shadepipe shades one kind a "
                             "mesh: faces, points as spheres or lines as tubes")
    kind = drawn.pop()
    if kind == "points" and not prop.GetRenderPointsAsSpheres():
        raise argument_error("actor", f"this actor draws plain points (its mesh has {contents}), which have no normal: "
                             "add it with render_points_as_spheres=True")
    if kind == "lines" and not (prop.GetRenderLinesAsTubes() and prop.GetLineWidth() > 1):
        raise argument_error("actor", f"this actor draws plain lines (its mesh has {contents}), which have no normal: "
                             "add it with render_lines_as_tubes=True and line_width > 1")
    return {"points": "sphere", "lines": "tube"}.get(kind)


def asks_for_impostors(mesh, add_mesh_kwargs: dict) -> bool:
    """Whether ``Plotter.add_mesh(mesh, **add_mesh_kwargs)`` draws a mesh without faces as spheres or tubes."""
    faceless = isinstance(mesh, vtkPolyData) and not (mesh.GetNumberOfPolys() or mesh.GetNumberOfStrips())
    return faceless and bool(add_mesh_kwargs.get("render_points_as_spheres") or add_mesh_kwargs.get("render_lines_as_tubes"))


def check_impostor_interpolation(impostor: str | None, interpolation: str, interpolation_space: str) -> None:
    """Spheres and tubes are shaded per pixel, perspective-correct: refuse anything else."""
    if impostor is None:
        return
    if interpolation != "phong":
        raise argument_error("interpolation", f"a {impostor} is shaded per pixel, by the normal VTK computes there: "
                             f"use interpolation='phong', not {interpolation!r}")
    if interpolation_space != "perspective":
        raise argument_error("interpolation_space", f"a {impostor} is shaded per pixel, by the normal VTK computes there: "
                             "use interpolation_space='perspective'")


def still_drawn(actor: vtkActor, impostor: str | None) -> str:
    """Empty while ``actor`` draws what it drew when its material was applied; else what it draws now."""
    try:
        now = drawn_impostor(actor)
    except PipelineError as exc:
        return exc.problems[0].message
    return "" if now == impostor else f"the actor now draws {now or 'faces'}, not {impostor or 'faces'}"
