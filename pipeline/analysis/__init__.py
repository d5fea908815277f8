"""Measuring the trade: ``compare`` (GPU image against the float64 reference, ΔE00 against
time), RGB against spectral, textures against the exact texture per filter and interpolation
space (``compare_textures``), ``tune`` (the cheapest settings within an error budget: its
ladders, search, decimated meshes, commented YAML edits, table and plots), and ``lobe`` (a
model's reflectance, plotted).

May import: filters, pipeline.errors, pipeline.files, pipeline.values, pipeline.lighting, pipeline.detail, pipeline.lights, pipeline.config,
pipeline.vtk_side, pipeline.shaders, pipeline.scene, pipeline.reference, pipeline.plotting.
"""
