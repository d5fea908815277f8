"""Capture VTK's error and warning messages instead of letting them reach the terminal."""
from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import (
    VTK_STRING,
    vtkLogger,
    vtkOutputWindow,
    vtkStringOutputWindow,
)


@contextmanager
def captured_vtk_messages() -> Iterator[list[str]]:
    """Within the block, VTK errors and warnings are appended to the yielded list, not printed.

    VTK (and PyVista, which forwards them to ``logging``) would otherwise print reader
    failures and shader logs as noise around our own one-line messages.
    """
    messages: list[str] = []
    previous = vtkOutputWindow.GetInstance()
    previous.Register(None)  # keep it alive while replaced
    window = vtkStringOutputWindow()
    window.SetDisplayModeToNever()  # events only: no stderr, no vtkLogger

    @calldata_type(VTK_STRING)
    def on_message(_obj, _event, text):
        messages.append(text)

    window.AddObserver("ErrorEvent", on_message)
    window.AddObserver("WarningEvent", on_message)
    vtkOutputWindow.SetInstance(window)
    # Objects without an ErrorEvent observer also log through vtkLogger to stderr.
    verbosity = vtkLogger.GetCurrentVerbosityCutoff()
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    try:
        yield messages
    finally:
        vtkLogger.SetStderrVerbosity(vtkLogger.ConvertToVerbosity(verbosity))
        vtkOutputWindow.SetInstance(previous)
        previous.UnRegister(None)


def message_text(message: str) -> str:
    """The human part of a VTK message: its text after the ``ERROR: In file, line N`` header and object tag."""
    lines = [l for l in message.strip().splitlines() if l.strip()]
    if lines and lines[0].startswith(("ERROR: In", "Warning: In", "Generic Warning")):
        lines = lines[1:]
    if lines and "): " in lines[0] and lines[0].startswith("vtk"):
        lines[0] = lines[0].split("): ", 1)[1]
    return "\n".join(lines)
