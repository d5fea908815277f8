"""Field types shared by the pipeline-file schema and the lighting models' parameters."""
from __future__ import annotations

import math
from typing import Annotated

from pydantic import AfterValidator, BaseModel, ConfigDict, PlainValidator, WithJsonSchema

from pipeline.colors import Color, parse_color


#: Largest material coefficient, exponent or ambient intensity, and largest |light intensity|
#: (lights far away in a big scene need large ones). The shaders compute in float32 (max
#: 3.4e38): with 1/r² at most 1e16 (lights.base.MIN_LIGHT_DISTANCE) no product of bounded
#: inputs can overflow to inf, and inf·0 (a light at grazing incidence) to NaN.
MAX_MAGNITUDE = 1e6
MAX_INTENSITY = 1e12


class StrictModel(BaseModel):
    """Base of every schema node: unknown keys are errors, values are immutable once loaded."""

    model_config = ConfigDict(extra="forbid", frozen=True, arbitrary_types_allowed=True, strict=True, defer_build=True)


_COLOR_JSON_SCHEMA = {
    "description": "sRGB-encoded colour: CSS/matplotlib name, hex string, [r, g, b] in 0..1, "
    "or {temperature: K} (blackbody, luminance 1)",
    "anyOf": [
        {"type": "string"},
        {"type": "array", "items": {"type": "number", "minimum": 0, "maximum": 1}, "minItems": 3, "maxItems": 3},
        {
            "type": "object",
            "properties": {"temperature": {"type": "number", "minimum": 1000, "maximum": 40000}},
            "required": ["temperature"],
            "additionalProperties": False,
        },
    ],
}

#: A colour as written in a pipeline file, parsed to a :class:`~pipeline.colors.Color`.
ColorField = Annotated[
    Color, PlainValidator(parse_color), WithJsonSchema(_COLOR_JSON_SCHEMA)
]


def _finite_vec3(value) -> tuple[float, float, float]:
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise ValueError(f"expected a list of three numbers, got {value!r}")
    if any(isinstance(c, bool) or not isinstance(c, (int, float)) for c in value):
        raise ValueError(f"expected a list of three numbers, got {value!r}")
    try:
        floats = tuple(float(c) for c in value)
    except OverflowError:  # an integer too large for a float
        raise ValueError("expected finite numbers; a component is too large") from None
    if not all(math.isfinite(c) for c in floats):
        raise ValueError(f"expected finite numbers, got {list(value)}")
    return floats


def _nonzero(v: tuple[float, float, float]) -> tuple[float, float, float]:
    if not any(v):
        raise ValueError("must not be the zero vector")
    return v


_VEC3_JSON_SCHEMA = {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3}

#: Three finite numbers.
Vec3 = Annotated[tuple[float, float, float], PlainValidator(_finite_vec3), WithJsonSchema(_VEC3_JSON_SCHEMA)]
#: Three finite numbers, not all zero (a direction).
Direction = Annotated[Vec3, AfterValidator(_nonzero)]


def _direction_or_name(names: tuple[str, ...]):
    def parse(value):
        if isinstance(value, str):
            if value in names:
                return value
            raise ValueError(f"expected a vector [x, y, z] or one of {', '.join(names)}, got {value!r}")
        return _nonzero(_finite_vec3(value))

    return parse


def DirectionOrName(*names: str):
    """A direction ``[x, y, z]`` (not the zero vector) or one of the given names."""
    schema = {"anyOf": [_VEC3_JSON_SCHEMA, {"enum": list(names)}]}
    return Annotated[tuple[float, float, float] | str, PlainValidator(_direction_or_name(names)), WithJsonSchema(schema)]
