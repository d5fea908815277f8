"""Every byte in and out of user files: bounded reads and header checks of the files a
pipeline names (before any VTK reader trusts them), and the one output policy.

- :mod:`~pipeline.files.checks`: size limits, regular-file checks, a header's promise against the file's size.
- :mod:`~pipeline.files.mesh_checks`: the one entry to a mesh file's checks (a ``.vtm``'s blocks too), by format:
  :mod:`~pipeline.files.ply_checks`, :mod:`~pipeline.files.legacy_checks`, :mod:`~pipeline.files.xml_checks`,
  :mod:`~pipeline.files.obj_checks`, :mod:`~pipeline.files.off_checks`.
- :mod:`~pipeline.files.image`: texture images, checked whole (:mod:`~pipeline.files.png_checks`,
  :mod:`~pipeline.files.jpeg_checks`) before they are decoded.
- :mod:`~pipeline.files.outputs`: what any verb may write where, checked before any work, written atomically.
- :mod:`~pipeline.files.png`: PNG encoding and reading.

May import: pipeline.errors.
"""
