"""A PyVista/VTK actor's own texture (``add_mesh(texture=...)``) as the surface stage's ``C_d``
texture, and the texture coordinates its vertex shader reads (docs/README.md#textures)."""
from __future__ import annotations

import numpy as np
import pyvista as pv
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkRenderingCore import vtkActor

from pipeline.plotting.actors import mesh_of
from pipeline.shaders.composed import UV
from pipeline.detail.texels import Texels
from pipeline.detail.texture import TextureInput
from pipeline.detail.texture_budget import check_texture_size


def actor_texture(actor: vtkActor) -> TextureInput | None:
    """The actor's ``vtkTexture`` as a texture input: its image (8-bit, row 0 at v = 0, as VTK
    stores it), ``repeat`` or ``clamp`` as it repeats, and its filter (``mipmap`` when it
    mipmaps, ``linear`` when it interpolates, else ``nearest``); None without one.
    Raises ``ValueError`` for an image that is not 8-bit, or too large to shade here."""
    texture = actor.GetTexture()
    if texture is None or texture.GetInput() is None:
        return None
    image = texture.GetInput()
    scalars = image.GetPointData().GetScalars()
    if scalars is None:
        return None
    w, h, _ = image.GetDimensions()
    check_texture_size(w, h, "actor's texture")
    data = vtk_to_numpy(scalars).reshape(h, w, -1)
    if data.dtype != np.uint8:
        raise ValueError(f"the actor's texture holds {data.dtype} texels; shadepipe reads 8-bit sRGB texels")
    rgb = np.repeat(data[..., :1], 3, axis=2) if data.shape[2] in (1, 2) else data[..., :3]
    filter_ = "mipmap" if texture.GetMipmap() else ("linear" if texture.GetInterpolate() else "nearest")
    return TextureInput(Texels(np.ascontiguousarray(rgb)), "repeat" if texture.GetRepeat() else "clamp", filter_)


def add_uv_array(actor: vtkActor) -> vtkPolyData:
    """Copy the actor's mesh's active texture coordinates into its ``UV`` point array (what the
    vertex shader reads); returns that mesh. Raises ``ValueError`` when it has none."""
    source = mesh_of(actor)
    uv = pv.wrap(source).active_texture_coordinates
    if uv is None:
        raise ValueError("the actor has a texture and its mesh no texture coordinates: give it some, e.g. "
                         "mesh.texture_map_to_plane() (or _sphere, _cylinder)")
    array = numpy_to_vtk(np.ascontiguousarray(np.asarray(uv)[:, :2], dtype=np.float32), deep=True)
    array.SetName(UV.array)
    source.GetPointData().AddArray(array)
    return source
