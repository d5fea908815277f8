"""``material.bump``: heights ``scale · texel/255`` (bilinear, channel 0, from a file or seeded
noise), whose u and v derivatives tilt ``n`` (Blinn 1978) in the frame of the mesh's ``∂p/∂u``
and ``∂p/∂v``. Per fragment only (phong); a model that reads no normals (unlit) takes none.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from pydantic import Field, field_validator, model_validator

from pipeline.detail.filtering import bilinear_gradient
from pipeline.detail.images import checked_image, image_texels
from pipeline.detail.kind import StagePoints, SurfaceInput
from pipeline.detail.normal_map import check_normals
from pipeline.values.rows import dot, unit
from pipeline.detail.texels import Texels, height_noise
from pipeline.detail.texture_glsl import data_lookup_glsl, data_table
from pipeline.values.fields import FileName, StrictModel

#: The sampler of the height map's table.
HEIGHT_TABLE = "sp_hmap"


class NoiseConfig(StrictModel):
    frequency: int = Field(8, ge=1, le=256, description="random heights across the texture, per side (periodic)")
    amplitude: float = Field(1.0, ge=0, le=1, allow_inf_nan=False, description="height range, in [0, 1] of the scale")
    seed: int = Field(0, ge=0, le=2**32 - 1)


class BumpConfig(StrictModel):
    file: FileName | None = Field(None, description="PNG or JPEG height image (its red channel, linear data: texel/255)")
    noise: NoiseConfig | None = Field(None, description="instead of a file: smooth seeded noise (filters.height_noise)")
    scale: float = Field(0.05, ge=-1e3, le=1e3, allow_inf_nan=False,
                         description="height, world units, of a texel value 1 (on a unit texture square)")

    _readable = field_validator("file")(checked_image)

    @model_validator(mode="after")
    def _one_height(self):
        if (self.file is None) == (self.noise is None):
            raise ValueError("give the heights as file: PATH (PNG or JPEG) or as noise: {frequency, amplitude, seed}, one of the two")
        return self

    def texels(self) -> Texels:
        if self.noise is not None:
            return height_noise(self.noise.frequency, self.noise.amplitude, self.noise.seed)
        return image_texels(self.file)


@dataclass(frozen=True, eq=False)
class BumpInput(SurfaceInput):
    """Heights times ``scale``."""

    texels: Texels
    scale: float

    field = "bump"
    Config = BumpConfig
    description = "perturbs n from a height field (Blinn 1978; interpolation phong)"
    needs = frozenset({"uv", "frame"})
    replaces = frozenset({"n"})

    @classmethod
    def from_config(cls, config: BumpConfig) -> BumpInput:
        return cls(config.texels(), config.scale)

    def check(self, model, material, interpolation, color_space, mapped_colors):
        check_normals(self.field, model, interpolation)

    def glsl(self, color_space):
        code = data_lookup_glsl(HEIGHT_TABLE, self.texels.data.shape[:2], gradient=True)
        return code, f"""\
  vec2 sp_dh = {self.scale!r} * sp_hmap_gradient(sp_hmap_levels[0], uv);
  float sp_D = dot(s.n, cross(dpdu, dpdv));  // Blinn 1978: n' ~ (p_u x p_v) + h_u (n x p_v) + h_v (p_u x n)
  if (sp_D != 0.0) {{
    s.n = sp_unit_normal(abs(sp_D) * s.n + sign(sp_D) * (sp_dh.x * cross(s.n, dpdv) + sp_dh.y * cross(dpdu, s.n)));
  }}
"""

    def tables(self, color_space):
        return {HEIGHT_TABLE: data_table(self.texels)}

    def apply(self, s, color_space, at: StagePoints):
        """Blinn's perturbed normal ``n' ∝ |D|·n + sign(D)·(h_u (n × p_v) + h_v (p_u × n))``,
        ``D = n·(p_u × p_v)``, ``h_u``, ``h_v`` the heights' derivatives; unchanged where ``D = 0``."""
        n, (dpdu, dpdv) = s.n, at.frame
        dh = self.scale * bilinear_gradient(self.texels.linear_data(), at.uv, "repeat")
        d = dot(n, np.cross(dpdu, dpdv))
        tilted = unit(np.abs(d) * n + np.sign(d) * (dh[:, :1] * np.cross(n, dpdv) + dh[:, 1:] * np.cross(dpdu, n)))
        return replace(s, n=np.where(d != 0, tilted, n))
