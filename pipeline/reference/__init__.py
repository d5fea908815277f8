"""The float64 reference renderer, kept out of the runtime path of a render (nothing that
renders imports it; ``compare`` and the tests do).

- :mod:`pipeline.reference.raycast`: the reference image: per object exact (a primitive) or
  from G-buffers, the nearer surface along each ray, shaded and encoded.
- :mod:`pipeline.reference.rays`: camera rays through pixel centres, and world points back to pixels.
- :mod:`pipeline.reference.intersect`: exact ray intersections and normals of the six primitives.
- :mod:`pipeline.reference.tangents`: the direction fields known exactly on a primitive.
- :mod:`pipeline.reference.record`: the float64 shading point at given points (colormap
  scalars interpolated on the mesh).
- :mod:`pipeline.reference.shade`: each model's NumPy reference summed over its lights, per
  colour space or spectral band group.
- :mod:`pipeline.reference.fluoresce`: fluorescence re-radiated at 1 nm (a double sum), apart
  from the shader path.
- :mod:`pipeline.reference.metric`: CIEDE2000 between images.
- :mod:`pipeline.reference.gbuffer`: float G-buffers (position, normal, object, scalar) of the
  meshes that have no exact form, which ``raycast`` shades the same way.
- :mod:`pipeline.reference.mesh`: per-vertex (Gouraud) and per-face (flat) shading of the
  actual tessellation.

May import: filters, pipeline.errors, pipeline.values, pipeline.lighting, pipeline.detail, pipeline.lights, pipeline.config,
pipeline.vtk_side, pipeline.shaders, pipeline.scene.
"""
from pipeline.reference.metric import delta_e
from pipeline.reference.raycast import ReferenceImage, render_reference

__all__ = ["ReferenceImage", "delta_e", "render_reference"]
