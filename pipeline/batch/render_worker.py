"""Rendering scene after scene in one long-lived process (a batch worker, a Dask worker, or the caller).

Each thread keeps one off-screen window for all its scenes: a new ``pyvista.Plotter`` costs a
GL context, and VTK's shader cache belongs to the window, keyed on the composed source text,
so scenes whose shaders read the same reuse the compiled program (a sweep over values held in
uniforms compiles once). Measured in benchmarks/RESULTS.md: a small scene renders in about a
quarter of the time of a fresh plotter in the same warm process.
"""
from __future__ import annotations

import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Union

import numpy as np
import pyvista as pv

from pipeline.batch.sweep import Variant
from pipeline.errors import PipelineError, Problem
from pipeline.files.outputs import write_bytes
from pipeline.files.png import png_bytes
from pipeline.scene.scene import Scene, load

#: What can be rendered: a pipeline file, a mapping, or a sweep's variant of a file.
Spec = Union[str, Path, dict, Variant]


@dataclass(frozen=True)
class Task:
    """One scene to render and what to hand back: PNG bytes, the image array, or nothing but
    the status when ``output`` names a file the worker writes itself (a shared folder)."""

    spec: Spec
    size: tuple[int, int] | None = None
    encode: bool = True  # PNG bytes (True) or the (H, W, 3) uint8 array
    output: str | None = None


@dataclass(frozen=True)
class Outcome:
    """What became of a task; plain data, so it crosses process and network boundaries."""

    png: bytes | None = None
    image: np.ndarray | None = None
    problems: tuple[Problem, ...] = ()  # invalid input: located one-line messages
    error: str | None = None  # internal failure
    seconds: float = 0.0

    @property
    def ok(self) -> bool:
        return not self.problems and self.error is None


class RenderError(RuntimeError):
    """A scene failed for a reason other than its input (a shader that did not compile, a crash)."""


class KeptWindow:
    """One off-screen plotter, emptied and refilled for each scene."""

    def __init__(self) -> None:
        self.plotter: pv.Plotter | None = None

    def render(self, scene: Scene, size: tuple[int, int] | None) -> np.ndarray:
        w, h = scene.size(size)
        if self.plotter is None:
            self.plotter = pv.Plotter(off_screen=True, window_size=(w, h), lighting=None)
        else:
            self._empty((w, h))
        try:
            return scene.render(size, into=self.plotter)
        except BaseException:
            self.close()  # start the next scene from a fresh window
            raise

    def _empty(self, size: tuple[int, int]) -> None:
        pl = self.plotter
        ren = pl.renderer
        ren.RemoveObservers("StartEvent")  # the last scene's view-uniform and clipping updates
        pl.clear_actors()
        ren.RemoveAllViewProps()
        ren.RemoveAllLights()
        ren.camera = pv.Camera()
        pl.window_size = size

    def close(self) -> None:
        if self.plotter is not None:
            self.plotter.close()
            self.plotter = None


_LOCK = threading.Lock()  # one scene at a time per process, whatever the worker's thread count
_LOCAL = threading.local()  # a GL context is current in one thread: a window per thread


def _window() -> KeptWindow:
    if not hasattr(_LOCAL, "window"):
        _LOCAL.window = KeptWindow()
    return _LOCAL.window


def load_spec(spec: Spec) -> Scene:
    return spec.load() if isinstance(spec, Variant) else load(spec)


def run_task(task: Task) -> Outcome:
    """Load and render one scene in this process's kept window; never raises for one scene's failure."""
    start = time.perf_counter()
    try:
        with _LOCK:
            image = _window().render(load_spec(task.spec), task.size)
        if task.output is not None:
            try:
                write_bytes(task.output, png_bytes(image))
            except OSError as exc:
                return Outcome(problems=(Problem(task.output, "", f"cannot write the image: {exc}"),),
                               seconds=time.perf_counter() - start)
            return Outcome(seconds=time.perf_counter() - start)
        if task.encode:
            return Outcome(png=png_bytes(image), seconds=time.perf_counter() - start)
        return Outcome(image=image, seconds=time.perf_counter() - start)
    except PipelineError as exc:
        return Outcome(problems=tuple(exc.problems), seconds=time.perf_counter() - start)
    except Exception as exc:  # one scene's internal failure must not stop the others
        return Outcome(error=f"{type(exc).__name__}: {exc}", seconds=time.perf_counter() - start)
