"""``shadepipe compare`` for a scene with textures: the filters' and screen space's trade measured, not only shown.

For every textured object, the GPU image with each filter (nearest, linear, mipmap) in each
interpolation space (perspective, screen) against the exact texture: the float64 reference at
:data:`SUPERSAMPLE` × :data:`SUPERSAMPLE` rays a pixel, each taking the texel that covers its
point (the image as the piecewise-constant function it is, perspective-correct), the samples
averaged in linear light: what a pixel-sized box filter of the true texture shows. Per object
and variant the report gives ΔE00 mean / p95 / max over the pixels the object covers whole.
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass

import numpy as np
from scipy import ndimage

from pipeline.analysis.compare import measure
from pipeline.config import LoadedConfig
from pipeline.scene.scene import load
from pipeline.values.colors import encode_output

#: Rays a pixel side of the exact texture's reference (16 a pixel).
SUPERSAMPLE = 4
FILTERS = ("nearest", "linear", "mipmap")
SPACES = ("perspective", "screen")


@dataclass
class TextureError:
    label: str
    space: str
    filter: str
    pixels: int
    mean: float
    p95: float
    max: float


@dataclass
class TextureTrade:
    errors: list[TextureError]

    def table(self) -> str:
        rows = [f"textures against the exact texture ({SUPERSAMPLE}x{SUPERSAMPLE} rays a pixel), ΔE00",
                "object               space        filter    pixels    mean     p95     max"]
        rows += [f"{e.label[:20]:20s} {e.space:12s} {e.filter:8s} {e.pixels:7d} {e.mean:7.3f} {e.p95:7.3f} {e.max:7.2f}"
                 for e in self.errors]
        return "\n".join(rows)

    def json(self) -> str:
        return json.dumps({"supersample": SUPERSAMPLE, "errors": [asdict(e) for e in self.errors]}, indent=2)


def textured(loaded: LoadedConfig) -> list[int]:
    """Indices of the objects whose material has a texture."""
    return [i for i, obj in enumerate(loaded.config.objects) if getattr(obj.material, "texture", None) is not None]


def _variant(loaded: LoadedConfig, space: str, filter_: str) -> LoadedConfig:
    objects = []
    for i, obj in enumerate(loaded.config.objects):
        if i in textured(loaded):
            texture = obj.material.texture.model_copy(update={"filter": filter_})
            obj = obj.model_copy(update={"interpolation_space": space,
                                         "material": obj.material.model_copy(update={"texture": texture})})
        objects.append(obj)
    return LoadedConfig(loaded.config.model_copy(update={"objects": objects}), loaded.source, loaded.base_dir, loaded.lines)


def exact_texture(loaded: LoadedConfig) -> tuple[np.ndarray, np.ndarray]:
    """The exact texture's reference pixels ``(H, W, 3)`` and which object covers each pixel whole (-1: none or several)."""
    from pipeline.reference import render_reference  # the float64 renderer: only for comparisons

    scene = load(_variant(loaded, "perspective", "nearest"))
    w, h = scene.size()
    k = SUPERSAMPLE
    ref = render_reference(scene, (w * k, h * k), viewer="local")
    shaded = ref.shaded.reshape(h, k, w, k, 3).mean(axis=(1, 3))
    index = ref.object_index.reshape(h, k, w, k)
    whole = (index == index[:, :1, :, :1]).all(axis=(1, 3))
    owner = np.where(whole, index[:, 0, :, 0], -1)
    pixels = np.zeros((h, w, 3), dtype=np.uint8)
    on = owner >= 0
    pixels[on] = encode_output(shaded[on], scene.color_space)
    return pixels, owner


def texture_trade(loaded: LoadedConfig) -> TextureTrade:
    """Every textured object's ΔE00 against the exact texture, per interpolation space and filter."""
    from pipeline.reference import delta_e

    exact, owner = exact_texture(loaded)
    errors = []
    for space in SPACES:
        for filter_ in FILTERS:
            scene = load(_variant(loaded, space, filter_))
            image, overlay = measure(scene)
            de = delta_e(image[..., :3], exact)
            for i in textured(loaded):
                mask = ndimage.binary_erosion(owner == i, iterations=2) & ~overlay
                values = de[mask]
                stats = (float(values.mean()), float(np.percentile(values, 95)), float(values.max())) if values.size else (0.0,) * 3
                errors.append(TextureError(scene.objects[i].label, space, filter_, int(values.size), *stats))
    return TextureTrade(errors)
