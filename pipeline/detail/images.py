"""Image files of surface inputs: each read and checked once, when the pipeline file is
validated (a missing or broken file is an error at its field), and read again only when edited."""
from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path

from pydantic import ValidationInfo

from pipeline.detail.texels import Texels
from pipeline.detail.texture_budget import check_texture_size
from pipeline.files.checks import shown
from pipeline.files.image import read_image


def checked_image(cls, value: str | None, info: ValidationInfo) -> str | None:
    """A ``file`` field's validator: the absolute path of an image file that reads, passes its
    checks and fits in memory as a texture (relative to the pipeline file's folder, the validation context's ``base_dir``)."""
    if value is None:
        return None
    base = (info.context or {}).get("base_dir") or Path.cwd()
    path = os.path.abspath(Path(base) / value)  # not resolve(): a symlink loop raises there
    try:
        check_texture_size(*image_texels(path).size, "texture image")
    except ValueError as exc:  # FileCheckError too
        raise ValueError(f"{shown(value)}: {exc}") from None
    return path


def image_texels(path: str) -> Texels:
    """The texels of the image file at ``path`` (absolute)."""
    return _picture(path, *_stamp(path))


def _stamp(path: str) -> tuple[int, int]:
    """The file's size and modification time, so that an edited file is read again."""
    try:
        st = os.stat(path)
    except (OSError, ValueError):
        return -1, -1
    return st.st_size, st.st_mtime_ns


@lru_cache(maxsize=8)
def _picture(path: str, _size: int, _mtime: int) -> Texels:
    return Texels.from_picture(read_image(path))
