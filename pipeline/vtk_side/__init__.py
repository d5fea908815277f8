"""VTK's side of a frame (the package renders nothing itself; :mod:`pipeline.scene` does): GL error and limit checks, VTK's log captured, and a window's pixels
read back.

May import: pipeline.errors, pipeline.values.
"""
