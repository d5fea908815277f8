"""A contact sheet: images in a grid, each labelled underneath (text drawn as a scene's text: :mod:`pipeline.scene.text`)."""
from __future__ import annotations

import numpy as np

from pipeline.scene.text import text_coverage

_PAD = 8  # pixels around and between cells
_FONT = 13  # points at 72 dpi, i.e. pixels
_MISSING = 200  # grey of a cell whose scene failed


def contact_sheet(cells: list[tuple[np.ndarray | None, str]], columns: int) -> np.ndarray:
    """``(H, W, 3)`` uint8: the images (``None`` = a grey cell) in rows of ``columns``, each with
    its label (may hold line breaks) in black on white below it. Cells take the largest image's
    or label's size; smaller ones are centred."""
    shown = [image for image, _ in cells if image is not None]
    labels = [text_coverage(label, _FONT) for _, label in cells]
    ch = max((i.shape[0] for i in shown), default=64)
    cw = max([i.shape[1] for i in shown] + [a.shape[1] for a in labels])
    lh = max(a.shape[0] for a in labels) + _PAD
    rows = -(-len(cells) // columns)
    sheet = np.full((_PAD + rows * (ch + lh + _PAD), _PAD + columns * (cw + _PAD), 3), 255, np.uint8)
    for k, ((image, _), label) in enumerate(zip(cells, labels)):
        top = _PAD + (k // columns) * (ch + lh + _PAD)
        left = _PAD + (k % columns) * (cw + _PAD)
        if image is None:
            sheet[top:top + ch, left:left + cw] = _MISSING
        else:
            h, w = image.shape[:2]
            y, x = top + (ch - h) // 2, left + (cw - w) // 2
            sheet[y:y + h, x:x + w] = image[..., :3]
        y, x = top + ch + _PAD // 2, left + (cw - label.shape[1]) // 2
        region = sheet[y:y + label.shape[0], x:x + label.shape[1]]
        region[:] = np.rint(region * (1.0 - label[..., None])).astype(np.uint8)  # black text
    return sheet
