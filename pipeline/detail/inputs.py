"""What an object's material declares for the surface stage, checked once against its model,
interpolation and colour space (docs/README.md#textures).

Inputs, in the order they run: a texture as ``C_d = texel × color`` for every model that reads
``C_d``; a normal map or a bump map, which perturb ``n`` in the frame ``(t, b, n)`` built once
here from the mesh's ``∂p/∂u`` and ``∂p/∂v`` (MikkTSpace-style: ``t`` is ``∂p/∂u``
orthogonalised against ``n``, ``b = w·(n × t)`` with ``w`` the sign of ``(∂p/∂u × ∂p/∂v)·n``,
so mirrored texture coordinates keep their handedness). Normal and bump maps are evaluated per
fragment only (phong); a model that reads no normals (unlit) takes neither. Under
phong the texel is looked up per fragment before the model runs; under flat and Gouraud the
model shades per face or vertex and the texel multiplies per fragment, as VTK does, which is
the texel's ``C_d`` shaded exactly when the model is affine in ``C_d``
(:meth:`~pipeline.lighting.base.LightingModel.color_affine`); a model that is not says so.
In a spectral render the texel is uplifted and multiplies the colour's bands, ``C_d(λ) =
uplift(texel) × color(λ)`` (:func:`pipeline.shaders.bands.shade_bands`); flat and Gouraud,
whose colour is summed over the bands per face or vertex, shade the texels R, G and B there and
combine them per fragment, the result being linear in the texel.
"""
from __future__ import annotations

from dataclasses import dataclass

from pipeline.lighting import get_model
from pipeline.values.colormap import ColorMap
from pipeline.values.texture import Texels

#: The mesh point array that carries texture coordinates to the shader (float32, two components).
UV_ARRAY = "UV"


class SurfaceInputError(ValueError):
    """A surface input the object cannot have; ``field`` is its path under ``material``."""

    def __init__(self, field: str, message: str):
        self.field = field
        super().__init__(message)


@dataclass(frozen=True, eq=False)
class TextureInput:
    """A texture that gives ``C_d``: its image and how it is looked up."""

    texels: Texels
    wrap: str  # repeat | clamp
    filter: str  # nearest | linear | mipmap


@dataclass(frozen=True, eq=False)
class NormalMapInput:
    """Tangent-space normals ``2·texel − 1`` (bilinear, linear data), ``x`` and ``y`` times ``strength``."""

    texels: Texels
    strength: float


@dataclass(frozen=True, eq=False)
class BumpInput:
    """Heights ``scale · texel/255`` (bilinear, channel 0), whose u and v derivatives tilt ``n`` (Blinn 1978)."""

    texels: Texels
    scale: float


@dataclass(frozen=True, eq=False)
class SurfaceInputs:
    """The surface stage of one object: what fills or perturbs its record before the lights."""

    texture: TextureInput | None = None
    normal_map: NormalMapInput | None = None
    bump: BumpInput | None = None

    @property
    def needs_uv(self) -> bool:
        """Whether the stage reads texture coordinates."""
        return not self.empty

    @property
    def needs_frame(self) -> bool:
        """Whether the stage reads the mesh's ``∂p/∂u``, ``∂p/∂v``."""
        return self.normal_map is not None or self.bump is not None

    @property
    def empty(self) -> bool:
        return self.texture is None and not self.needs_frame


def surface_inputs(material, interpolation: str, color_space: str, spectral: bool = False,
                   mapped_colors: bool = False, texture: TextureInput | None = None) -> SurfaceInputs:
    """The surface stage ``material`` declares, for an object shaded with ``interpolation`` in
    ``color_space`` (``linear`` or ``display``; ``spectral``: in bands; ``mapped_colors``: its
    ``C_d`` comes from colours mapped from data); ``texture``: an actor's own texture, in place
    of the material's (``apply_material``).
    Raises :class:`SurfaceInputError` naming the field when the combination cannot be shaded."""
    model = get_model(material.model)
    normals = _normal_inputs(model, material, interpolation)
    config = getattr(material, "texture", None)
    if config is None and texture is None:
        return SurfaceInputs(None, *normals)
    if "color" not in model.needs(material):
        raise SurfaceInputError("texture", f"{model.name} does not read the diffuse colour C_d, which a texture gives")
    if mapped_colors or isinstance(model.diffuse_color(material), ColorMap):
        raise SurfaceInputError("texture", "a texture and colours mapped from a data array both give C_d: use one of them")
    if interpolation != "phong" and not model.color_affine(material, color_space):
        raise SurfaceInputError(
            "texture", f"{model.name} blends its tones on sRGB-encoded C_d, so a texel cannot multiply a colour shaded per "
            f"{'face' if interpolation == 'flat' else 'vertex'}: use interpolation: phong, or tone_space: linear")
    return SurfaceInputs(texture or TextureInput(config.texels(), config.wrap, config.filter), *normals)


def _normal_inputs(model, material, interpolation: str) -> tuple[NormalMapInput | None, BumpInput | None]:
    normal_map, bump = getattr(material, "normal_map", None), getattr(material, "bump", None)
    for name, given in (("normal_map", normal_map), ("bump", bump)):
        if given is None:
            continue
        if model.lights == "none":
            raise SurfaceInputError(name, f"{model.name} reads no normals, which a {name} perturbs")
        if interpolation != "phong":
            raise SurfaceInputError(name, f"a {name} perturbs the normal per pixel: use interpolation: phong, not {interpolation}")
    return (None if normal_map is None else NormalMapInput(normal_map.texels(), normal_map.strength),
            None if bump is None else BumpInput(bump.texels(), bump.scale))
