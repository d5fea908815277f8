"""VTK's side of a frame (the package renders nothing itself; :mod:`pipeline.scene` does): GL error and limit checks, VTK's log captured, a window's pixels
read back, and VTK lights translated to shadepipe lights and back.

May import: pipeline.errors, pipeline.values, pipeline.lights.
"""
