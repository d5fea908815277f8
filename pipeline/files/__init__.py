"""Every byte in and out of user files: bounded reads and header checks of the files a
pipeline names (before any VTK reader trusts them), and PNG output.

- :mod:`~pipeline.files.checks`: size limits, regular-file checks, PLY/OFF/legacy VTK/XML header checks.
- :mod:`~pipeline.files.png`: PNG encoding, reading, and the checks before an output is written.

May import: pipeline.errors.
"""
