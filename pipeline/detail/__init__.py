"""Surface detail ("details beget realism"): the declared inputs that fill or perturb the shading
point (:mod:`pipeline.lighting.shading_point`) after the geometry and before any light, as
three.js's ``map_fragment`` and Mitsuba's textures evaluated at the surface interaction do.
Models read ``s.Cd`` and ``s.n`` and never sample a texture. It sits below
:mod:`pipeline.lighting` (whose parameters take its schema): checks that need a lighting model
are handed one.

A new surface input is one module here (a :class:`~pipeline.detail.kind.SurfaceInput`: its
material field and schema, the files it reads, what it needs, its checks, its GLSL and float64
twin) and one line in :mod:`~pipeline.detail.registry`.

- :mod:`~pipeline.detail.kind`: the protocol of a kind.
- :mod:`~pipeline.detail.registry`: the kinds, in the order they run.
- :mod:`~pipeline.detail.texture`, :mod:`~pipeline.detail.normal_map`, :mod:`~pipeline.detail.bump`: the kinds.
- :mod:`~pipeline.detail.schema`: ``SurfaceDetail``, the material fields, from the registry.
- :mod:`~pipeline.detail.inputs`: one object's inputs, made once, checked, joined.
- :mod:`~pipeline.detail.texels`: texel images (sRGB decoding, checker, noise, mip pyramid).
- :mod:`~pipeline.detail.filtering`: float64 wrap and nearest / bilinear / mipmap lookups.
- :mod:`~pipeline.detail.texture_glsl`: the GLSL of the lookups and the tables they read.
- :mod:`~pipeline.detail.images`: image files read and checked once.
- :mod:`~pipeline.detail.texture_budget`: a texture's size against the GL table and the memory left.
- :mod:`~pipeline.detail.steps`: per-pixel steps of texture coordinates (mipmap).

May import: pipeline.errors, pipeline.files, pipeline.values.
"""
