"""The version-1 pipeline-file schema (docs/pipeline-file.md), as pydantic models.

Every node forbids unknown keys. Materials are a union tagged by ``model`` (each model's own
parameter class, :mod:`pipeline.lighting`), lights a union tagged by ``type``
(:mod:`pipeline.lights`), sources a union of primitives tagged by ``primitive`` and mesh files.
"""
from __future__ import annotations

from typing import Annotated, Literal, Union

from pydantic import Field, Strict, field_validator, model_validator
from pydantic.json_schema import GenerateJsonSchema

from pipeline.config.filter_steps import FilterStep
from pipeline.config.registered import Registered
from pipeline.config.sources import Source
from pipeline.errors import short
from pipeline.lighting import MODELS
from pipeline.lighting.fluorescence import has_power
from pipeline.lights import LIGHT_TYPES, DirectionalLight, Light
from pipeline.values.colors import BLACK, TRANSPARENT, WHITE, Color
from pipeline.values.text import TextAnnotation
from pipeline.values.fields import MAX_MAGNITUDE, ColorField, Direction, Positive, StrictModel, Vec3
from pipeline.values.spectra import BAND_RANGE, MIN_SEEN, RANGE_LIMITS, VISIBLE, seen_share

#: Models whose objects draw silhouette and crease edges by default (technical illustration).
OUTLINED_MODELS = tuple(name for name, model in MODELS.items() if model.outlines)
#: Largest width or height of an image (OpenGL drivers allow renderbuffers up to 16384).
MAX_PIXELS = 16384
Pixels = Annotated[int, Strict(), Field(ge=1, le=MAX_PIXELS)]


class SpectralConfig(StrictModel):
    bands: int = Field(ge=BAND_RANGE[0], le=BAND_RANGE[1], description="equal bands over the range")
    range: tuple[int, int] = Field(
        VISIBLE, strict=False, description=f"[lo, hi] nm, {RANGE_LIMITS[0]} <= lo < hi <= {RANGE_LIMITS[1]}: below 380 "
        "for UV light to excite fluorescence (the observer sees nothing below 360); it must hold at least "
        f"{100 * MIN_SEEN:g} % of the observer's luminance sensitivity ȳ")

    @field_validator("range")
    @classmethod
    def _in_limits(cls, v):
        lo, hi = RANGE_LIMITS
        if not lo <= v[0] < v[1] <= hi:
            raise ValueError(f"expected [lo, hi] with {lo} <= lo < hi <= {hi} nm, got {list(v)}")
        if v[1] - v[0] < 30:
            raise ValueError(f"the range must span at least 30 nm, got {list(v)}")
        seen = seen_share(*v)
        if seen < MIN_SEEN:
            raise ValueError(f"the observer sees almost nothing in {list(v)} nm ({100 * seen:.2g} % of its luminance "
                             f"sensitivity, at least {100 * MIN_SEEN:g} %; it is zero below 360 nm): reach into 420–680 nm")
        return v


class RenderConfig(StrictModel):
    size: tuple[Pixels, Pixels] = Field(
        (640, 480), strict=False, description="width, height in pixels"  # lax: a list becomes the tuple
    )
    background: ColorField = Field(WHITE, description="not lit; written as given; transparent: an RGBA image")
    color_space: Literal["linear", "display"] = Field(
        "linear", description="linear: shade in linear RGB, sRGB-encode the result; display: VTK's legacy"
    )
    samples: Literal[0, 2, 4, 8] = Field(0, description="MSAA samples; 0 = off (bit-identical output)")
    output: str | None = Field(None, description="PNG path, relative to the pipeline file; the CLI's -o wins")
    spectral: SpectralConfig | None = Field(
        None, description="shade per wavelength band, then CIE 1931 XYZ → linear sRGB (off: RGB)"
    )

    @field_validator("background", mode="before")
    @classmethod
    def _transparent(cls, value):
        return TRANSPARENT if value == "transparent" else value

    @field_validator("output")
    @classmethod
    def _png(cls, v):
        if v is not None and not v.lower().endswith(".png"):
            raise ValueError(f"the output must be a .png file, got {short(v)}")
        return v

    @model_validator(mode="after")
    def _spectral_is_linear(self):
        if self.spectral is not None and self.color_space != "linear":
            raise ValueError("render.spectral shades in linear light: it needs color_space: linear")
        return self


class CameraConfig(StrictModel):
    position: Vec3 | None = Field(None, description="omitted: fitted to the scene along +z of the focal point")
    focal_point: Vec3 | None = Field(None, description="omitted: the centre of the scene's bounds")
    view_up: Direction = (0.0, 1.0, 0.0)
    projection: Literal["perspective", "parallel"] = "perspective"
    view_angle: float = Field(30.0, gt=0, lt=180, allow_inf_nan=False, description="vertical field of view, degrees")
    parallel_scale: Positive | None = Field(None, description="half the viewport height (parallel); omitted: fitted")
    view: Literal["iso", "xy", "-xy", "xz", "-xz", "yz", "-yz", "yx", "-yx", "zx", "-zx", "zy", "-zy"] | None = Field(
        None, description="fit the scene looking along this view, as PyVista's view_* (position and view_up then fitted)"
    )
    azimuth: float = Field(0.0, ge=-360, le=360, allow_inf_nan=False, description="degrees about the view up, after fitting")
    elevation: float = Field(0.0, ge=-360, le=360, allow_inf_nan=False, description="degrees up, after azimuth")
    zoom: float = Field(1.0, gt=0, le=1000, allow_inf_nan=False, description="> 1 narrows the view (vtkCamera.Zoom)")
    viewer: Literal["local", "infinite"] = Field(
        "local", description="local: v towards the camera at each point; infinite: one v for the image (a "
        "viewer at infinity; exact for parallel projection)"
    )

    @model_validator(mode="after")
    def _view_or_position(self):
        if self.view is not None and (self.position is not None or "view_up" in self.model_fields_set):
            raise ValueError("give either view or position/view_up, not both")
        return self


class AmbientConfig(StrictModel):
    color: ColorField = WHITE
    intensity: float = Field(0.0, ge=0, le=MAX_MAGNITUDE, allow_inf_nan=False)


#: A light, tagged by ``type`` (the registry :data:`pipeline.lights.LIGHT_TYPES`, read when a file is validated).
LightConfig = Annotated[Light, Registered(LIGHT_TYPES, "type")]


#: Most lights and objects a scene may have. On llvmpipe a sphere under 128, 256, 1000 lights took 3.5,
#: 19.5, 175 s (the shader's loop compiles slowly); re-measured 2026-12-17 under a 3 GiB cap: 128
#: point lights 5.8 s. Small spheres, 40x30, under the cap: 2000 objects 17 s, 3000 37 s, 5000 95 s
#: (time per object grows with the count), 10,000 aborted: 3000 stays within a minute.
MAX_LIGHTS, MAX_OBJECTS = 128, 3000


def bounded(value, what: str, limit: int):
    """``value`` as given; ``ValueError`` when it is a list of more than ``limit`` ``what``."""
    if isinstance(value, (list, tuple)) and len(value) > limit:
        raise ValueError(f"{len(value)} {what}; at most {limit} (a scene past that takes minutes to draw)")
    return value


class TransformConfig(StrictModel):
    scale: Vec3 = (1.0, 1.0, 1.0)
    rotate: Vec3 = Field((0.0, 0.0, 0.0), description="degrees about x, then y, then z")
    translate: Vec3 = (0.0, 0.0, 0.0)

    @field_validator("scale")
    @classmethod
    def _no_zero_scale(cls, v):
        if any(c == 0 for c in v):
            raise ValueError("scale components must be non-zero (a zero scale flattens the mesh)")
        if any(not 1 / MAX_MAGNITUDE <= abs(c) <= MAX_MAGNITUDE for c in v):
            raise ValueError(f"scale components must be between {1 / MAX_MAGNITUDE:g} and {MAX_MAGNITUDE:g} in size, got {list(v)}")
        return v


class EdgesConfig(StrictModel):
    silhouette: bool = Field(False, description="outline where the surface turns away (follows the camera)")
    crease: bool = Field(False, description="edges whose dihedral angle exceeds the object's crease angle")
    color: ColorField = Field(BLACK, description="not lit; written as given")
    width: float = Field(1.0, gt=0, le=32, allow_inf_nan=False, description="line width, pixels")


#: A material, tagged by ``model`` (the registry :data:`pipeline.lighting.MODELS`).
Material = Annotated[Union[tuple(m.Params for m in MODELS.values())], Field(discriminator="model")]


class ObjectConfig(StrictModel):
    name: str | None = None
    label: str | None = Field(None, min_length=1, max_length=1000, description="text drawn beside the object, "
                              "right of its projected bounds, at their top (18 pixels, the annotations' default colour)")
    source: Source
    transform: TransformConfig = TransformConfig()
    filters: list[FilterStep] = Field(default_factory=list, description="run in order")
    interpolation: Literal["flat", "gouraud", "phong"] = Field(
        "phong", description="flat: one colour per face; gouraud: lit per vertex; phong: lit per pixel"
    )
    interpolation_space: Literal["perspective", "screen"] = Field(
        "perspective", description="screen: interpolate without perspective correction (GLSL noperspective)"
    )
    two_sided: bool = Field(True, description="as VTK's renderer: back faces lit with −n; false: one-sided, each face with its own n")
    lights: list[str] | None = Field(None, description="names of the lights that reach this object; omitted = all")
    material: Material = Field(default_factory=lambda: MODELS["lambert"].Params(model="lambert"))
    edges: EdgesConfig = Field(EdgesConfig(), description="default: none; silhouette and crease for gooch and gooch_metal")

    @model_validator(mode="before")
    @classmethod
    def _illustration_edges(cls, value):
        """Outlined models (gooch, gooch_metal) draw silhouettes and creases unless ``edges`` says otherwise (the paper's outlines)."""
        if isinstance(value, dict) and isinstance(value.get("material"), dict):
            if value["material"].get("model") in OUTLINED_MODELS:
                edges = value.get("edges", {})
                if isinstance(edges, dict):
                    value = {**value, "edges": {"silhouette": True, "crease": True, **edges}}
        return value


#: The light a scene gets when it names no ``lights`` at all: a headlight, as in VTK.
HEADLIGHT = DirectionalLight(type="directional", name="headlight", direction=(0.0, 0.0, -1.0), frame="camera")
#: The key light gooch and gooch_metal objects get instead when a file names no ``lights``: Gooch
#: et al. 1998's, perpendicular to the gaze, "up and to the right", moving with the camera.
PAPER_KEY_LIGHT = DirectionalLight(type="directional", name="paper_key", direction=(-1.0, -1.0, 0.0), frame="camera")


class PipelineConfig(StrictModel):
    version: Literal[1] = 1

    @field_validator("version", mode="before")
    @classmethod
    def _not_a_bool(cls, v):
        if isinstance(v, bool):  # True == 1 would pass the literal
            raise ValueError(f"expected 1, got {short(v)}")
        return v
    render: RenderConfig = RenderConfig()
    camera: CameraConfig = CameraConfig()
    ambient: AmbientConfig = AmbientConfig()
    lights: list[LightConfig] = Field(
        default_factory=lambda: [HEADLIGHT],
        description="omitted: one camera-frame headlight (gooch and gooch_metal objects: the paper's key light, "
        f"directional, camera frame, direction [-1, -1, 0]); [] for none; at most {MAX_LIGHTS}",
    )
    objects: list[ObjectConfig] = Field(min_length=1, description=f"at most {MAX_OBJECTS}")
    annotations: list[TextAnnotation] = Field(default_factory=list, max_length=100, description="text drawn in the picture")

    @model_validator(mode="after")
    def _fluorescence_in_range(self):
        """Fluorescence shades in linear light, and its emission must have power in the rendered range."""
        lo, hi = self.render.spectral.range if self.render.spectral is not None else VISIBLE
        for i, obj in enumerate(self.objects):
            fl = getattr(obj.material, "fluorescence", None)
            if fl is None:
                continue
            if self.render.color_space != "linear":
                raise ValueError(f"objects[{i}].material.fluorescence shades in linear light: it needs render.color_space: linear")
            if not has_power(fl, lo, hi):
                raise ValueError(f"objects[{i}].material.fluorescence.emission has no power in the rendered range {lo}–{hi} nm")
        return self

    @field_validator("lights", "objects", mode="before")
    @classmethod
    def _bounded(cls, value, info):
        return bounded(value, info.field_name, MAX_LIGHTS if info.field_name == "lights" else MAX_OBJECTS)


def light_link_problems(data: dict) -> list[tuple[tuple, str]]:
    """Light names used twice, object ``lights:`` entries naming no light, and lights an object
    links twice, as (path, message).

    Works on the raw mapping, so these are reported even when other fields are invalid.
    """
    lights = data.get("lights", [{"name": HEADLIGHT.name}])
    lights = lights if isinstance(lights, list) else []
    names = [l.get("name") if isinstance(l, dict) else None for l in lights]
    named = [n for n in names if isinstance(n, str)]
    problems = [(("lights", i, "name"), f"light name {short(n)} is used twice") for i, n in enumerate(names)
                if isinstance(n, str) and named.count(n) > 1]
    known = ", ".join(dict.fromkeys(named)) or "none"
    objects = data.get("objects")
    for i, obj in enumerate(objects if isinstance(objects, list) else []):
        links = obj.get("lights") if isinstance(obj, dict) else None
        links = links if isinstance(links, list) else []
        for j, name in enumerate(links):
            if isinstance(name, str) and name not in named:
                problems.append((("objects", i, "lights", j), f"unknown light {short(name)}; lights named in this file: {known}"))
            elif isinstance(name, str) and name in links[:j]:
                problems.append((("objects", i, "lights", j), f"light {short(name)} is linked twice (it would light the object twice)"))
    return problems


class _JsonSchema(GenerateJsonSchema):
    """Writes colour defaults as a user would write them (``"white"``), not as parsed triples.

    A colour inside a model default (``edges``) is serialised by :data:`ColorField`'s own
    serialiser; a bare colour default needs this.
    """

    def encode_default(self, dft):
        if isinstance(dft, Color):
            return dft.spec
        return super().encode_default(dft)


def json_schema() -> dict:
    """JSON Schema of the version-1 pipeline file, for editors (``shadepipe schema``)."""
    schema = PipelineConfig.model_json_schema(schema_generator=_JsonSchema)
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "shadepipe pipeline file, version 1"
    return schema
