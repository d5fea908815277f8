"""A material's ``edges`` (silhouettes, creases) as line actors beside the actor they outline."""
from __future__ import annotations

import pyvista as pv
from vtkmodules.vtkCommonDataModel import vtkDataSet
from vtkmodules.vtkRenderingCore import vtkRenderer

from pipeline.config.material import MaterialSettings
from pipeline.plotting.bind import AppliedMaterial
from pipeline.scene.edges import SURFACE_OFFSET, edge_actors
from pipeline.scene.sources import outer_surface


def add_edge_lines(applied: AppliedMaterial, settings: MaterialSettings, mesh: vtkDataSet | pv.DataSet,
                   renderer: vtkRenderer) -> None:
    """Draw ``settings.edges`` of ``mesh`` (creases at the angle of its ``filters``' normals) as
    line actors in ``renderer``; undoing ``applied``, and removing the actor, removes them too. A
    grid's edges are its outer surface's, the surface PyVista draws of it."""
    mesh = pv.wrap(mesh)
    surface = mesh if isinstance(mesh, pv.PolyData) else outer_surface(mesh)
    lines = edge_actors(settings, surface, renderer.GetActiveCamera())  # reads the object's edges and filters
    if lines:  # push the surface back by its depth slope, so lines lying on it win the depth test
        applied.binding.actor.GetMapper().SetRelativeCoincidentTopologyPolygonOffsetParameters(*SURFACE_OFFSET)
    for line in lines:
        renderer.AddActor(line)
    applied.added_actors += lines
