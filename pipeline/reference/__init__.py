"""The float64 reference renderer, kept out of the runtime path of a render (nothing that
renders imports it; ``compare`` and the tests do).

- :mod:`pipeline.reference.raycast`: exact primitives ray-cast and shaded with each model's
  NumPy reference, and CIEDE2000 between images.
- :mod:`pipeline.reference.gbuffer`: float G-buffers (position, normal, object, scalar) of the
  meshes that have no exact form, which ``raycast`` shades the same way.
- :mod:`pipeline.reference.mesh`: per-vertex (Gouraud) and per-face (flat) shading of the
  actual tessellation.

May import: filters, pipeline.errors, pipeline.values, pipeline.lighting, pipeline.lights, pipeline.config,
pipeline.render, pipeline.shaders, pipeline.scene.
"""
from pipeline.reference.raycast import ReferenceImage, delta_e, render_reference

__all__ = ["ReferenceImage", "delta_e", "render_reference"]
