"""GLSL assembly: the composer owns every shader text (models and lights give their units,
it joins them), its shared snippets, and the binding that installs a composed shader on a
VTK actor.

May import: pipeline.errors, pipeline.values, pipeline.lighting, pipeline.lights, pipeline.render.
"""
