"""From a pipeline file to meshes ready to shade, and the renders made from them.

- :mod:`~pipeline.scene.sources`: primitives and mesh files read into datasets.
- :mod:`~pipeline.scene.trial_read`: a mesh file read first in a forked child (a crash or hang ends only it).
- :mod:`~pipeline.scene.cell_checks`: the cells a reader returned, checked before any filter walks them.
- :mod:`~pipeline.scene.transforms`: the object transform's matrix.
- :mod:`~pipeline.scene.mesh`: from a dataset to the mesh a shader reads (files' objects and ``add_mesh``).
- :mod:`~pipeline.scene.camera`: the camera, fitted to the scene, and set on a plotter.
- :mod:`~pipeline.scene.edges`: silhouette and crease line actors.
- :mod:`~pipeline.scene.scene`: :class:`Scene` and :func:`load`.
- :mod:`~pipeline.scene.inputs`: the files a scene reads, which no output may replace.

May import: filters, pipeline.errors, pipeline.files, pipeline.values, pipeline.lighting, pipeline.detail, pipeline.lights,
pipeline.config, pipeline.vtk_side, pipeline.shaders.
"""
