"""Edge lines for technical illustration: silhouettes that follow the camera, crease edges.

Each is its own line actor, drawn by VTK's plain unlit line shader in the edge colour as
given (sRGB-encoded, like the background): the objects' lighting replacements never reach
them. Both work on the object's merged topology (points welded again where crease splitting
or flat shading duplicated them), so split creases do not show up as open borders.
"""
from __future__ import annotations

from typing import Protocol

import numpy as np
import pyvista as pv
from vtkmodules.vtkFiltersHybrid import vtkPolyDataSilhouette
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkCamera,
    vtkMapper,
    vtkPolyDataMapper,
)

from pipeline.config.filter_steps import FilterStep, NormalsParams
from pipeline.config.schema import EdgesConfig

#: Polygon offset (factor × depth slope, units) of a surface that carries edge lines, and the
#: lines' own offset: together they keep lines lying on the surface in front of it.
SURFACE_OFFSET = (2.0, 2.0)
LINE_OFFSET = (-2.0, -2.0)


class Outlined(Protocol):
    """What edges are drawn from: a pipeline file's object, or the settings of
    :func:`pipeline.add_mesh` (:class:`pipeline.config.material.MaterialSettings`)."""

    edges: EdgesConfig
    filters: list[FilterStep]


def welded(mesh: pv.PolyData) -> pv.PolyData:
    """The mesh's faces with coincident points merged and no point data."""
    bare = pv.PolyData(np.asarray(mesh.points), mesh.faces)
    return bare.clean(tolerance=0.0, absolute=True, lines_to_points=False, polys_to_lines=False, strips_to_polys=False)


def crease_angle(obj: Outlined) -> float:
    """The object's own crease angle (its last ``normals`` filter), else that filter's default."""
    for step in reversed(obj.filters):
        if step.name == "normals":
            return step.params.crease_angle
    return NormalsParams().crease_angle


def _line_actor(mapper: vtkPolyDataMapper, edges: EdgesConfig) -> vtkActor:
    # VTK applies the per-mapper offsets only in its polygon-offset mode (a global setting).
    vtkMapper.SetResolveCoincidentTopologyToPolygonOffset()
    mapper.ScalarVisibilityOff()
    mapper.SetRelativeCoincidentTopologyLineOffsetParameters(*LINE_OFFSET)
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetColor(*edges.color.written)
    prop.SetLineWidth(edges.width)
    prop.LightingOff()
    return actor


def edge_actors(obj: Outlined, mesh: pv.PolyData, camera: vtkCamera) -> list[vtkActor]:
    """Line actors for the object's ``edges`` (none when both kinds are off)."""
    edges = obj.edges
    if not (edges.silhouette or edges.crease):
        return []
    surface = welded(mesh)
    actors = []
    if edges.crease:
        lines = surface.extract_feature_edges(
            feature_angle=crease_angle(obj), boundary_edges=False, non_manifold_edges=False,
            feature_edges=True, manifold_edges=False, clear_data=True,
        )
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(lines)
        actors.append(_line_actor(mapper, edges))
    if edges.silhouette:
        silhouette = vtkPolyDataSilhouette()
        silhouette.SetInputData(surface)
        silhouette.SetCamera(camera)  # recomputed whenever the camera moves
        silhouette.SetEnableFeatureAngle(False)
        silhouette.SetBorderEdges(True)  # open surfaces outline their borders too
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(silhouette.GetOutputPort())
        actors.append(_line_actor(mapper, edges))
    return actors
