"""The surface inputs, in the order they run on the record: one line per kind
(:class:`pipeline.detail.kind.SurfaceInput`). The material schema, the mesh preparation, the
composer, the references and the output policy all read this list."""
from __future__ import annotations

from pipeline.detail.bump import BumpInput
from pipeline.detail.kind import SurfaceInput
from pipeline.detail.normal_map import NormalMapInput
from pipeline.detail.texture import TextureInput

SURFACE_INPUTS: list[type[SurfaceInput]] = [
    TextureInput,
    NormalMapInput,
    BumpInput,
]
