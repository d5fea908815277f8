"""GLSL assembly: the composer owns every shader text (models and lights give their units,
it joins them), its shared snippets, and the binding that installs a composed shader on a
VTK actor.

- :mod:`~pipeline.shaders.compose`: ``compose``, the loop over lights and the output.
- :mod:`~pipeline.shaders.stages`: how each interpolation fills the shading point, per stage.
- :mod:`~pipeline.shaders.impostor`: the shading point of VTK's sphere and tube impostors.
- :mod:`~pipeline.shaders.bands`: the band groups of a spectral render.
- :mod:`~pipeline.shaders.fluorescence`: ``sp_fluoresce``, re-radiation in the band loop or by the reduced 3×3 matrix.
- :mod:`~pipeline.shaders.composed`: ``ComposedShader``, what the binding installs.
- :mod:`~pipeline.shaders.snippets`: the safe ``pow``, the exact sRGB encode, GLSL literals.
- :mod:`~pipeline.shaders.binding`: replacements, uniforms, attributes and tables on an actor.

May import: pipeline.errors, pipeline.values, pipeline.lighting, pipeline.detail, pipeline.lights, pipeline.vtk_side.
"""
