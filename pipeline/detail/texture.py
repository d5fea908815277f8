"""``material.texture``: ``C_d = texel × color`` from the mesh's texture coordinates
(docs/README.md, "Textures").

``{file: image.png | .jpg}`` or ``{checker: {squares: [nu, nv], colors: [c0, c1]}}``, with
``wrap: repeat | clamp`` and ``filter: nearest | linear | mipmap`` (the texel decoded like a
colour; under a texture ``color`` defaults to white, so the texture shows as it is). For every
model that reads ``C_d``. Under phong the texel is looked up per fragment before the model runs;
under flat and Gouraud the model shades per face or vertex and the texel multiplies per
fragment, as VTK does (:mod:`pipeline.shaders.stages`), which is the texel's ``C_d`` shaded
exactly when the model is affine in ``C_d``
(:meth:`~pipeline.lighting.base.LightingModel.color_affine`); a model that is not says so. In a
spectral render the texel is uplifted and multiplies the colour's bands, ``C_d(λ) =
uplift(texel) × color(λ)`` (:func:`pipeline.shaders.bands.shade_bands`).
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, field_validator, model_validator

from pipeline.detail.filtering import bilinear, mip_level, mipmapped, nearest
from pipeline.detail.images import checked_image, image_texels
from pipeline.detail.kind import StagePoints, SurfaceInput, SurfaceInputError
from pipeline.detail.texels import CHECKER_TEXELS, Texels, checker
from pipeline.detail.texture_budget import check_texture_size
from pipeline.detail.texture_glsl import TABLE, texel_glsl, texel_table
from pipeline.values.colormap import ColorMap
from pipeline.values.fields import ColorField, FileName, StrictModel

#: Most squares of a checker along u or v: its image must fit the texture size limit.
MAX_CHECKER_SQUARES = 4096 // CHECKER_TEXELS


class CheckerConfig(StrictModel):
    squares: tuple[Annotated[int, Field(ge=1, le=MAX_CHECKER_SQUARES)], Annotated[int, Field(ge=1, le=MAX_CHECKER_SQUARES)]] = Field(
        (8, 8), strict=False, description=f"[nu, nv]: squares along u and v ({CHECKER_TEXELS} texels each)")
    colors: tuple[ColorField, ColorField] = Field(("black", "white"), strict=False, validate_default=True,
                                                   description="[c0, c1]: square (i, j) has colour c[(i + j) mod 2]")

    @model_validator(mode="after")
    def _fits(self):
        check_texture_size(self.squares[0] * CHECKER_TEXELS, self.squares[1] * CHECKER_TEXELS, "checker image")
        return self


class TextureConfig(StrictModel):
    file: FileName | None = Field(None, description="PNG or JPEG image (8-bit sRGB), relative to the pipeline file")
    checker: CheckerConfig | None = Field(None, description="instead of a file: a checkerboard image")
    wrap: Literal["repeat", "clamp"] = Field("repeat", description="outside [0, 1]: repeat the image, or clamp to its edge")
    filter: Literal["nearest", "linear", "mipmap"] = Field(
        "mipmap", description="nearest texel, bilinear, or trilinear between mip levels chosen per pixel")

    _readable = field_validator("file")(checked_image)

    @model_validator(mode="after")
    def _one_image(self):
        if (self.file is None) == (self.checker is None):
            raise ValueError("give the image as file: PATH (PNG or JPEG) or as checker: {squares, colors}, one of the two")
        return self

    def texels(self) -> Texels:
        """The texture's image, row 0 at ``v = 0``."""
        if self.checker is not None:
            return checker(self.checker.squares, self.checker.colors)
        return image_texels(self.file)


@dataclass(frozen=True, eq=False)
class TextureInput(SurfaceInput):
    """A texture that gives ``C_d``: its image and how it is looked up."""

    texels: Texels
    wrap: str  # repeat | clamp
    filter: str  # nearest | linear | mipmap

    field = "texture"
    Config = TextureConfig
    description = "C_d = texel × color, from the mesh's texture coordinates"

    @classmethod
    def from_config(cls, config: TextureConfig) -> TextureInput:
        return cls(config.texels(), config.wrap, config.filter)

    @classmethod
    def material_defaults(cls, value: dict, fields: dict) -> dict:
        """Under a texture ``color`` defaults to white, so the texture shows as it is."""
        if value.get("texture") is not None and "color" not in value and "color" in fields:
            return {**value, "color": "white"}
        return value

    def check(self, model, material, interpolation, color_space, mapped_colors):
        if "color" not in model.needs(material):
            raise SurfaceInputError("texture", f"{model.name} does not read the diffuse colour C_d, which a texture gives")
        if mapped_colors or isinstance(model.diffuse_color(material), ColorMap):
            raise SurfaceInputError("texture", "a texture and colours mapped from a data array both give C_d: use one of them")
        if interpolation != "phong" and not model.color_affine(material, color_space):
            raise SurfaceInputError(
                "texture", f"{model.name} blends its tones on sRGB-encoded C_d, so a texel cannot multiply a colour shaded per "
                f"{'face' if interpolation == 'flat' else 'vertex'}: use interpolation: phong, or tone_space: linear")

    def lookup_glsl(self, color_space: str) -> str:
        """``vec3 sp_map_texel(vec2 uv)``, which flat and Gouraud shading also read per fragment."""
        return texel_glsl(self.texels, self.wrap, self.filter, color_space)

    def glsl(self, color_space):
        return self.lookup_glsl(color_space), "  s.Cd *= sp_map_texel(uv);\n"

    def tables(self, color_space):
        return {TABLE: texel_table(self.texels, self.filter, color_space)}

    def texel_colors(self, color_space: str, uv: np.ndarray, steps: tuple[np.ndarray, np.ndarray] | None = None) -> np.ndarray:
        """The texels ``(N, 3)`` at ``uv`` ``(N, 2)`` in the shading colour space; ``steps`` are the
        uv changes one pixel to the right and one up (mipmap only; none: level 0)."""
        if self.filter == "nearest":
            return nearest(self.texels.values(color_space), uv, self.wrap)
        if self.filter == "linear":
            return bilinear(self.texels.values(color_space), uv, self.wrap)
        levels = self.texels.levels(color_space)
        lam = np.zeros(len(uv)) if steps is None else mip_level(steps[0], steps[1], self.texels.size)
        return mipmapped(levels, uv, self.wrap, lam)

    def apply(self, s, color_space, at: StagePoints):
        return replace(s, Cd=s.Cd * self.texel_colors(color_space, at.uv, at.steps))
