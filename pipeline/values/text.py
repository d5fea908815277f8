"""Text in pictures (docs/pipeline-file.md#textannotation): ``annotations: [{text, position, size, color}]``."""
from __future__ import annotations

from typing import Annotated, Literal, get_args

from pydantic import Field, PlainValidator, WithJsonSchema

from pipeline.values.fields import ColorField, StrictModel

#: PyVista's ``add_text`` position names: corners, the middles of edges.
PositionName = Literal["upper_left", "upper_right", "lower_left", "lower_right", "upper_edge", "lower_edge",
                       "left_edge", "right_edge"]
#: Largest pixel coordinate of a text's position.
MAX_PIXEL = 16384


def parse_position(value) -> str | tuple[int, int]:
    """A position name, or ``[x, y]`` as a pair of pixel coordinates ``0..MAX_PIXEL``."""
    names = get_args(PositionName)
    if isinstance(value, str):
        if value not in names:
            raise ValueError(f"unknown position {value!r}; expected one of: {', '.join(names)}, or [x, y] in pixels")
        return value
    if (isinstance(value, (list, tuple)) and len(value) == 2
            and all(isinstance(c, int) and not isinstance(c, bool) and 0 <= c <= MAX_PIXEL for c in value)):
        return int(value[0]), int(value[1])
    raise ValueError(f"expected one of: {', '.join(names)}, or [x, y]: two whole pixels 0..{MAX_PIXEL}, got {value!r}")


Position = Annotated[object, PlainValidator(parse_position), WithJsonSchema({"anyOf": [
    {"enum": list(get_args(PositionName))},
    {"type": "array", "items": {"type": "integer", "minimum": 0, "maximum": MAX_PIXEL}, "minItems": 2, "maxItems": 2}]})]
#: Largest font size, pixels (points at 72 dpi).
MAX_FONT = 200


class TextAnnotation(StrictModel):
    """A line (or lines) of text at a corner or edge of the picture, or at a pixel."""

    text: str = Field(min_length=1, max_length=1000, description="may hold line breaks")
    position: Position = Field(
        "upper_left", description="a corner or edge (PyVista's add_text names), or [x, y]: the text's lower left corner "
        "in pixels from the picture's lower left")
    size: int = Field(18, ge=1, le=MAX_FONT, description="font size, pixels (PyVista's default 18)")
    color: ColorField | None = Field(None, description="default: black on a light background, white on a dark one")
