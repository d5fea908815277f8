"""VTK's side of a frame, what shadepipe asks of VTK itself around a render (the package renders
nothing; :mod:`pipeline.scene` does): GL error and limit checks, VTK's log captured, and a
window's pixels read back.

May import: pipeline.errors, pipeline.values.
"""
