"""Surface detail ("details beget realism"): the declared inputs that fill or perturb the shading
point (:mod:`pipeline.lighting.shading_point`) after the geometry and before any light, as
three.js's ``map_fragment`` and Mitsuba's textures evaluated at the surface interaction do.
Models read ``s.Cd`` and never sample a texture.

- :mod:`~pipeline.detail.inputs`: what an object's material declares (a texture as ``C_d``),
  checked against its model, interpolation and colour space.
- :mod:`~pipeline.detail.texture_glsl`: the GLSL of a texture lookup and its texel table.
- :mod:`~pipeline.detail.lookup`: the float64 twin of the stage, over arrays of points.

May import: pipeline.errors, pipeline.files, pipeline.values, pipeline.lighting.
"""
