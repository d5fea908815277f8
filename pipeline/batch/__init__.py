"""Many renders: worker pools (processes or Dask), sweeps over a file's values, contact
sheets, and the ``batch`` and ``sweep`` commands.

May import: pipeline.errors, pipeline.files, pipeline.config, pipeline.scene.
"""
