"""shadepipe materials in ordinary PyVista plotting code (docs/python.md): ``apply_material``,
``remove_material`` and ``add_mesh``. (Named ``plotting``, not ``pyvista``, so that it never
reads as the library itself.)

May import: filters, pipeline.errors, pipeline.values, pipeline.lighting, pipeline.detail, pipeline.lights, pipeline.config,
pipeline.vtk_side, pipeline.shaders, pipeline.scene.
"""
