"""Many renders: worker pools (processes or Dask), sweeps over a file's values, contact
sheets, and the rendering and summary of many jobs (under the ``batch`` and ``sweep`` verbs).

May import: pipeline.errors, pipeline.files, pipeline.config, pipeline.scene, pipeline.values.
"""
