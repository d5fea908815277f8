"""Errors the OpenGL driver reports but VTK does not: a frame too large to draw.

At sizes the driver cannot allocate (Mesa llvmpipe: 12000² pixels with 2 samples, beyond its
1 GiB per buffer), the multisampled framebuffer is incomplete; VTK logs nothing and the image
reads back all black. ``glGetError`` says so (``GL_INVALID_FRAMEBUFFER_OPERATION``).
"""
from __future__ import annotations

import ctypes
import ctypes.util
from functools import lru_cache

GL_NO_ERROR = 0
GL_MAX_SAMPLES = 0x8D57
GL_MAX_RENDERBUFFER_SIZE = 0x84E8
GL_ERROR_NAMES = {
    0x0500: "GL_INVALID_ENUM", 0x0501: "GL_INVALID_VALUE", 0x0502: "GL_INVALID_OPERATION",
    0x0505: "GL_OUT_OF_MEMORY", 0x0506: "GL_INVALID_FRAMEBUFFER_OPERATION",
}
#: Errors meaning the frame was not drawn (its buffers could not be allocated or completed).
FRAME_LOST = {0x0505, 0x0506}
#: Most errors drained at once (a context without errors returns GL_NO_ERROR at once).
_MAX_DRAINED = 32


@lru_cache(maxsize=1)
def _gl():
    """The GL dispatch library VTK's context is current in (glvnd), or None where there is none."""
    for name in ("libOpenGL.so.0", "libGL.so.1", ctypes.util.find_library("GL")):
        if name:
            try:
                return ctypes.CDLL(name)
            except OSError:
                continue
    return None


def gl_errors() -> set[int]:
    """Drain and return the error flags of the current GL context (empty if GL is not at hand)."""
    gl = _gl()
    if gl is None:
        return set()
    errors = set()
    for _ in range(_MAX_DRAINED):
        code = gl.glGetError()
        if code == GL_NO_ERROR:
            break
        errors.add(code)
    return errors


def gl_limits(ren_win) -> dict[str, int]:
    """The render window's largest multisample count and renderbuffer side, from the driver."""
    state = ren_win.GetState()
    limits = {}
    for name, enum in (("max samples", GL_MAX_SAMPLES), ("max renderbuffer size", GL_MAX_RENDERBUFFER_SIZE)):
        value = [0]
        state.vtkglGetIntegerv(enum, value)
        limits[name] = int(value[0])
    return limits


def gl_renderer(ren_win) -> str:
    """The driver's renderer string (``llvmpipe (LLVM 15.0.6, 256 bits)``, or a GPU's name), from
    a window that has rendered; "unknown" where VTK does not report one."""
    for line in ren_win.ReportCapabilities().splitlines():
        if line.startswith("OpenGL renderer string:"):
            return line.split(":", 1)[1].strip()
    return "unknown"
