"""``material.normal_map``: tangent-space normals ``2·texel − 1`` (bilinear, linear data, OpenGL
convention), ``x`` and ``y`` times ``strength``, which replace ``n`` in the frame ``(t, b, n)``
built from the mesh's ``∂p/∂u`` and ``∂p/∂v`` (MikkTSpace-style: ``t`` is ``∂p/∂u``
orthogonalised against ``n``, ``b = w·(n × t)`` with ``w`` the sign of ``(∂p/∂u × ∂p/∂v)·n``, so
mirrored texture coordinates keep their handedness). Per fragment only (phong); a model that
reads no normals (unlit) takes none.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from pydantic import Field, field_validator

from pipeline.detail.filtering import bilinear
from pipeline.detail.images import checked_image, image_texels
from pipeline.detail.kind import StagePoints, SurfaceInput, SurfaceInputError
from pipeline.values.rows import dot, unit
from pipeline.detail.texels import Texels
from pipeline.detail.texture_glsl import data_lookup_glsl, data_table
from pipeline.values.fields import FileName, StrictModel

#: The sampler of the normal map's table.
NORMAL_TABLE = "sp_nmap"


class NormalMapConfig(StrictModel):
    file: FileName = Field(description="PNG or JPEG of tangent-space normals: texel = (n + 1)/2, x along +u, y along +v, "
                           "z out of the surface (OpenGL convention; linear data, not sRGB)")
    strength: float = Field(1.0, ge=0, le=100, allow_inf_nan=False, description="scales the normals' x and y")

    _readable = field_validator("file")(checked_image)

    def texels(self) -> Texels:
        return image_texels(self.file)


def check_normals(field: str, model, interpolation: str) -> None:
    """An input that perturbs ``n`` needs a model that reads normals, shaded per fragment."""
    if model.lights == "none":
        raise SurfaceInputError(field, f"{model.name} reads no normals, which a {field} perturbs")
    if interpolation != "phong":
        raise SurfaceInputError(field, f"a {field} perturbs the normal per pixel: use interpolation: phong, not {interpolation}")


@dataclass(frozen=True, eq=False)
class NormalMapInput(SurfaceInput):
    """Tangent-space normals, ``x`` and ``y`` times ``strength``."""

    texels: Texels
    strength: float

    field = "normal_map"
    Config = NormalMapConfig
    description = "perturbs n from tangent-space normals (interpolation phong)"
    needs = frozenset({"uv", "frame"})
    replaces = frozenset({"n"})

    @classmethod
    def from_config(cls, config: NormalMapConfig) -> NormalMapInput:
        return cls(config.texels(), config.strength)

    def check(self, model, material, interpolation, color_space, mapped_colors):
        check_normals(self.field, model, interpolation)

    def glsl(self, color_space):
        code = data_lookup_glsl(NORMAL_TABLE, self.texels.data.shape[:2])
        return code, f"""\
  vec3 sp_t = dpdu - s.n * dot(s.n, dpdu);
  if (dot(sp_t, sp_t) > 0.0) {{  // MikkTSpace-style frame: t from dp/du, b = w (n x t)
    sp_t = normalize(sp_t);
    float sp_w = dot(cross(dpdu, dpdv), s.n) < 0.0 ? -1.0 : 1.0;
    vec3 sp_m = 2.0 * sp_nmap_bilinear(sp_nmap_levels[0], uv) - 1.0;
    sp_m.xy *= {self.strength!r};
    s.n = sp_unit_normal(sp_m.x * sp_t + sp_m.y * (sp_w * cross(s.n, sp_t)) + sp_m.z * s.n);
  }}
"""

    def tables(self, color_space):
        return {NORMAL_TABLE: data_table(self.texels)}

    def apply(self, s, color_space, at: StagePoints):
        """``n`` replaced by the map's normal in the frame; unchanged where ``t`` is degenerate."""
        n, (dpdu, dpdv) = s.n, at.frame
        t = dpdu - n * dot(n, dpdu)
        ok = np.linalg.norm(t, axis=1) > 0
        t = unit(t)
        w = np.where(dot(np.cross(dpdu, dpdv), n) < 0, -1.0, 1.0)
        m = 2.0 * bilinear(self.texels.linear_data(), at.uv, "repeat") - 1.0
        m[:, :2] *= self.strength
        mapped = unit(m[:, :1] * t + m[:, 1:2] * w * np.cross(n, t) + m[:, 2:] * n)
        return replace(s, n=np.where(ok[:, None], mapped, n))
