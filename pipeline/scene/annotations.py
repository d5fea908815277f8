"""A file's text in its pictures: ``annotations`` at corners, edges or pixels, and each object's
``label`` beside it (docs/pipeline-file.md#textannotation), as 2D text actors (:mod:`pipeline.scene.text`)."""
from __future__ import annotations

import pyvista as pv

from pipeline.config.schema import PipelineConfig
from pipeline.scene.text import beside, text_actor
from pipeline.values.colors import BLACK, TRANSPARENT, WHITE

#: An object label's font size, pixels (PyVista's ``add_text`` default).
LABEL_SIZE = 18


def default_ink(config: PipelineConfig) -> tuple[float, float, float]:
    """Black on a light (or transparent) background, white on a dark one (by its sRGB luminance)."""
    background = config.render.background
    light = background is TRANSPARENT or float(background.pixel() @ (0.2126, 0.7152, 0.0722)) >= 127.5
    return (BLACK if light else WHITE).written


def add_text(pl: pv.Plotter, config: PipelineConfig, labels: list[tuple[str | None, tuple]]) -> None:
    """Add ``config``'s annotations and the objects' ``labels`` (text or None, world bounds) to
    ``pl``, whose camera is set."""
    window = tuple(pl.window_size)
    ink = default_ink(config)
    for note in config.annotations:
        color = ink if note.color is None else note.color.written
        pl.renderer.AddViewProp(text_actor(note.text, note.size, color, note.position, window))
    for label, bounds in labels:
        if label is not None:
            actor = text_actor(label, LABEL_SIZE, ink, beside(pl.renderer, bounds), window)
            actor.GetTextProperty().SetVerticalJustificationToTop()
            pl.renderer.AddViewProp(actor)
