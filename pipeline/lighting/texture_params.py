"""The material fields of surface detail (docs/README.md#textures), one mixin every model that reads ``C_d`` takes.

``texture: {file: image.png | .jpg}`` or ``{checker: {squares: [nu, nv], colors: [c0, c1]}}``,
with ``wrap: repeat | clamp`` and ``filter: nearest | linear | mipmap``: ``C_d = texel × color``
(the texel decoded like a colour). ``normal_map: {file, strength}``: tangent-space normals
(OpenGL convention, linear data). ``bump: {file, scale} | {noise: {frequency, amplitude,
seed}}``: a height field (Blinn 1978). Image files are read and checked at load time, so a
missing or broken file is an error at its field.
"""
from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, ValidationInfo, field_validator, model_validator

from pipeline.files.checks import FileCheckError
from pipeline.files.image import read_image
from pipeline.values.fields import ColorField, FileName, StrictModel
from pipeline.values.texture import CHECKER_TEXELS, Texels, checker, height_noise

#: Most squares of a checker along u or v: its image must fit the texture size limit.
MAX_CHECKER_SQUARES = 4096 // CHECKER_TEXELS


class CheckerConfig(StrictModel):
    squares: tuple[Annotated[int, Field(ge=1, le=MAX_CHECKER_SQUARES)], Annotated[int, Field(ge=1, le=MAX_CHECKER_SQUARES)]] = Field(
        (8, 8), strict=False, description=f"[nu, nv]: squares along u and v ({CHECKER_TEXELS} texels each)")
    colors: tuple[ColorField, ColorField] = Field(("black", "white"), strict=False, validate_default=True,
                                                   description="[c0, c1]: square (i, j) has colour c[(i + j) mod 2]")


def _checked_image(cls, value: str | None, info: ValidationInfo) -> str | None:
    """The absolute path of an image file that reads and passes its header check."""
    if value is None:
        return None
    base = (info.context or {}).get("base_dir") or Path.cwd()
    path = os.path.abspath(Path(base) / value)  # not resolve(): a symlink loop raises there
    try:
        _picture(path, *_stamp(path))
    except FileCheckError as exc:
        raise ValueError(f"{value}: {exc}") from None
    return path


def _image(path: str) -> Texels:
    return _picture(path, *_stamp(path))


class TextureConfig(StrictModel):
    file: FileName | None = Field(None, description="PNG or JPEG image (8-bit sRGB), relative to the pipeline file")
    checker: CheckerConfig | None = Field(None, description="instead of a file: a checkerboard image")
    wrap: Literal["repeat", "clamp"] = Field("repeat", description="outside [0, 1]: repeat the image, or clamp to its edge")
    filter: Literal["nearest", "linear", "mipmap"] = Field(
        "mipmap", description="nearest texel, bilinear, or trilinear between mip levels chosen per pixel")

    _readable = field_validator("file")(_checked_image)

    @model_validator(mode="after")
    def _one_image(self):
        if (self.file is None) == (self.checker is None):
            raise ValueError("give the image as file: PATH (PNG or JPEG) or as checker: {squares, colors}, one of the two")
        return self

    def texels(self) -> Texels:
        """The texture's image, row 0 at ``v = 0``."""
        if self.checker is not None:
            return checker(self.checker.squares, self.checker.colors)
        return _image(self.file)


class NormalMapConfig(StrictModel):
    file: FileName = Field(description="PNG or JPEG of tangent-space normals: texel = (n + 1)/2, x along +u, y along +v, "
                           "z out of the surface (OpenGL convention; linear data, not sRGB)")
    strength: float = Field(1.0, ge=0, le=100, allow_inf_nan=False, description="scales the normals' x and y")

    _readable = field_validator("file")(_checked_image)

    def texels(self) -> Texels:
        return _image(self.file)


class NoiseConfig(StrictModel):
    frequency: int = Field(8, ge=1, le=256, description="random heights across the texture, per side (periodic)")
    amplitude: float = Field(1.0, ge=0, le=1, allow_inf_nan=False, description="height range, in [0, 1] of the scale")
    seed: int = Field(0, ge=0, le=2**32 - 1)


class BumpConfig(StrictModel):
    file: FileName | None = Field(None, description="PNG or JPEG height image (its red channel, linear data: texel/255)")
    noise: NoiseConfig | None = Field(None, description="instead of a file: smooth seeded noise (filters.height_noise)")
    scale: float = Field(0.05, ge=-1e3, le=1e3, allow_inf_nan=False,
                         description="height, world units, of a texel value 1 (on a unit texture square)")

    _readable = field_validator("file")(_checked_image)

    @model_validator(mode="after")
    def _one_height(self):
        if (self.file is None) == (self.noise is None):
            raise ValueError("give the heights as file: PATH (PNG or JPEG) or as noise: {frequency, amplitude, seed}, one of the two")
        return self

    def texels(self) -> Texels:
        if self.noise is not None:
            return height_noise(self.noise.frequency, self.noise.amplitude, self.noise.seed)
        return _image(self.file)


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


class SurfaceDetail(StrictModel):
    """The material fields that fill the surface record before any light (the surface stage)."""

    texture: TextureConfig | None = Field(None, description="C_d = texel × color, from the mesh's texture coordinates")
    normal_map: NormalMapConfig | None = Field(None, description="perturbs n from tangent-space normals (interpolation phong)")
    bump: BumpConfig | None = Field(None, description="perturbs n from a height field (Blinn 1978; interpolation phong)")

    @model_validator(mode="before")
    @classmethod
    def _white_under_a_texture(cls, value):
        """Under a texture ``color`` defaults to white, so the texture shows as it is;
        otherwise to the models' light blue, which shows on the default white background."""
        if isinstance(value, dict) and value.get("texture") is not None and "color" not in value and "color" in cls.model_fields:
            value = {**value, "color": "white"}
        return value

    @model_validator(mode="after")
    def _one_normal_input(self):
        if self.normal_map is not None and self.bump is not None:
            raise ValueError("give normal_map or bump, not both")
        return self
