"""Float G-buffers of a scene's own meshes: what the reference shades where no exact surface exists.

Mesh files and data sets (contours, grids' surfaces) have no analytic form, so the reference
takes their geometry from the meshes the scene built (after filters and transform): VTK's
``vtkValuePass`` (inside ``vtkCameraPass`` → ``vtkSequencePass``, on plain
``vtkPolyDataMapper``\\ s) rasterises a float32 point or cell array per pixel, one component per
draw, read back at float precision (within ~3 ulp). Drawn arrays: the world position, the smoothly
interpolated vertex normal, the object index, and where the model reads them the colormap's
scalar (point arrays interpolated across the face, cell arrays by the face's id) and the mesh's
direction field. The points are then shaded in float64 exactly as ray-cast ones are.

The figure against such a reference is the shading's error on *this* tessellation (float32
geometry, interpolation, lighting code); how far the mesh is from the shape it stands for is
not part of it.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pyvista as pv
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper
from vtkmodules.vtkRenderingOpenGL2 import (
    vtkCameraPass,
    vtkRenderPassCollection,
    vtkSequencePass,
    vtkValuePass,
)

import filters
from pipeline.lighting import get_model
from pipeline.scene.camera import apply_camera
from pipeline.scene.scene import Scene, SceneObject, build_mesh
from pipeline.detail.inputs import UV_ARRAY
from pipeline.values.colormap import scalars

# vtkValuePass's array modes (VTK_SCALAR_MODE_USE_POINT_FIELD_DATA / _CELL_FIELD_DATA)
_POINT_FIELD, _CELL_FIELD = 3, 4


@dataclass
class GBuffer:
    """Per pixel (row 0 at the top) what the nearest mesh shows; NaN / -1 where no mesh is."""

    object_index: np.ndarray  # (H, W) int: index into scene.objects, -1 for none
    points: np.ndarray  # (H, W, 3) world positions
    normals: np.ndarray  # (H, W, 3) unit interpolated vertex normals (zero where the mesh has none)
    scalars: np.ndarray | None  # (H, W) the colormap's scalar, when an object colours by data
    tangents: np.ndarray | None  # (H, W, 3) the mesh's direction field, when a model reads one
    uv: np.ndarray | None = None  # (H, W, 2) texture coordinates, when an object has a surface stage
    frame: tuple[np.ndarray, np.ndarray] | None = None  # (H, W, 3) each: dp/du, dp/dv, for normal and bump maps


def smooth_mesh(scene: Scene, obj: SceneObject) -> pv.PolyData:
    """``obj``'s world-space mesh with vertex normals: a flat object's exploded faces are rebuilt
    smooth, so the reference is the surface the vertex normals describe, not the facets."""
    if obj.config.interpolation != "flat":
        return obj.mesh
    return build_mesh(obj.config.model_copy(update={"interpolation": "phong"}), scene.loaded.base_dir, obj.inputs)[0]


def _buffer_mesh(obj: SceneObject, mesh: pv.PolyData, with_scalars: bool, with_tangents: bool,
                 with_uv: bool = False, with_frame: bool = False) -> pv.PolyData:
    """A copy of the object's (smooth) mesh that carries only the arrays the passes draw."""
    out = pv.PolyData()
    out.shallow_copy(mesh)
    out.clear_data()
    out.point_data["gb_p"] = np.asarray(mesh.points, dtype=np.float32)
    normals = mesh.point_data["Normals"] if "Normals" in mesh.point_data else None
    if normals is None and get_model(obj.config.material.model).lights != "none":
        normals = filters.normals(mesh).point_data["Normals"]
    out.point_data["gb_n"] = np.zeros((mesh.n_points, 3), np.float32) if normals is None else np.asarray(normals, np.float32)
    out.point_data["gb_obj"] = np.full(mesh.n_points, obj.index, dtype=np.float32)
    if with_scalars:
        cmap = obj.color_map
        point = cmap is not None and cmap.array in mesh.point_data
        values = scalars(np.asarray(mesh.point_data[cmap.array]), cmap.component) if point else np.zeros(mesh.n_points)
        out.point_data["gb_s"] = values.astype(np.float32)
        out.cell_data["gb_cell"] = np.arange(mesh.n_cells, dtype=np.float32)  # exact below 2**24 cells
    if with_tangents:
        tangent = mesh.point_data["Tangent"] if "Tangent" in mesh.point_data else np.zeros((mesh.n_points, 3))
        out.point_data["gb_t"] = np.asarray(tangent, dtype=np.float32)
    if with_uv:
        uv = mesh.point_data[UV_ARRAY] if UV_ARRAY in mesh.point_data else np.zeros((mesh.n_points, 2))
        out.point_data["gb_uv"] = np.asarray(uv, dtype=np.float32)
    for name in ("dPdu", "dPdv") if with_frame else ():
        value = mesh.point_data[name] if name in mesh.point_data else np.zeros((mesh.n_points, 3))
        out.point_data[f"gb_{name}"] = np.asarray(value, dtype=np.float32)
    return out


def render_gbuffer(scene: Scene, objects: list[SceneObject], size: tuple[int, int]) -> GBuffer:
    """Draw ``objects``' meshes (only these; depth among them by the GL's depth test) with the
    scene's camera at ``size``."""
    w, h = size
    with_scalars = any(obj.color_map is not None for obj in objects)
    with_tangents = any("tangent" in get_model(obj.config.material.model).needs(obj.config.material) for obj in objects)
    with_uv = any(UV_ARRAY in obj.mesh.point_data for obj in objects)
    with_frame = any("dPdu" in obj.mesh.point_data for obj in objects)
    smooth = [smooth_mesh(scene, obj) for obj in objects]
    meshes = [_buffer_mesh(obj, mesh, with_scalars, with_tangents, with_uv, with_frame) for obj, mesh in zip(objects, smooth)]
    pl = pv.Plotter(off_screen=True, window_size=(w, h), lighting=None)
    try:
        pl.ren_win.SetMultiSamples(0)  # one sample per pixel centre, as the rays
        # One actor for all: vtkValuePass keeps one value buffer, so a second actor would be
        # drawn with the first one's values (measured: its object index read 0).
        append = vtkAppendPolyData()
        for mesh in meshes:
            append.AddInputData(mesh)
        append.Update()
        mapper = vtkPolyDataMapper()  # not PyVista's vtkDataSetMapper: the value pass reads zeros through it
        mapper.SetInputData(append.GetOutput())
        actor = vtkActor()
        actor.SetMapper(mapper)
        pl.renderer.AddActor(actor)
        apply_camera(pl, scene.camera((w, h)))  # the scene's own camera setter: the same view as its render
        value = vtkValuePass()
        passes = vtkRenderPassCollection()
        passes.AddItem(value)
        sequence = vtkSequencePass()
        sequence.SetPasses(passes)
        camera_pass = vtkCameraPass()
        camera_pass.SetDelegatePass(sequence)
        pl.renderer.SetPass(camera_pass)

        def draw(name: str, component: int = 0, mode: int = _POINT_FIELD) -> np.ndarray:
            value.SetInputArrayToProcess(mode, name)
            value.SetInputComponentToProcess(component)
            pl.ren_win.Render()
            flat = vtk_to_numpy(value.GetFloatImageDataArray(pl.renderer))
            return flat.astype(np.float64).reshape(h, w)[::-1]  # GL rows run bottom-up

        def vector(name: str) -> np.ndarray:
            return np.stack([draw(name, c) for c in range(3)], axis=-1)

        object_index = np.rint(np.nan_to_num(draw("gb_obj"), nan=-1.0)).astype(int)  # NaN where nothing is drawn
        points, normals = vector("gb_p"), vector("gb_n")
        length = np.linalg.norm(normals, axis=-1, keepdims=True)
        normals = np.where(length > 0, normals / np.where(length > 0, length, 1.0), 0.0)
        tangents = vector("gb_t") if with_tangents else None
        uv = np.stack([draw("gb_uv", c) for c in range(2)], axis=-1) if with_uv else None
        frame = (vector("gb_dPdu"), vector("gb_dPdv")) if with_frame else None
        values = None
        if with_scalars:
            values = draw("gb_s")
            cells = draw("gb_cell", mode=_CELL_FIELD)
            for obj, mesh in zip(objects, smooth):
                cmap = obj.color_map
                if cmap is None or cmap.array in mesh.point_data:
                    continue
                on = object_index == obj.index
                per_face = scalars(np.asarray(mesh.cell_data[cmap.array]), cmap.component)
                values[on] = per_face[np.rint(cells[on]).astype(int)]
    finally:
        pl.close()
    return GBuffer(object_index, points, normals, values, tangents, uv, frame)
