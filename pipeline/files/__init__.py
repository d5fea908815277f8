"""Every byte in and out of user files: bounded reads and header checks of the files a
pipeline names (before any VTK reader trusts them), and the one output policy.

- :mod:`~pipeline.files.checks`: size limits, regular-file checks, PLY/OFF/legacy VTK/XML header checks.
- :mod:`~pipeline.files.outputs`: what any verb may write where, checked before any work, written atomically.
- :mod:`~pipeline.files.png`: PNG encoding and reading.

May import: pipeline.errors.
"""
