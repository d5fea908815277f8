"""``scalar_bar: {...}`` of a colormap: the options of PyVista's ``add_scalar_bar`` a file may set."""
from __future__ import annotations

import re
from typing import Annotated, Union

from pydantic import Discriminator, Field, Tag, field_validator

from pipeline.values.fields import StrictModel

#: A printf format of one number, as VTK's ``vtkScalarBarActor.SetLabelFormat`` passes it to C.
_NUMBER_FORMAT = re.compile(r"[^%]*%[-+ 0#]*\d{0,2}(\.\d{1,2})?[eEfFgG][^%]*")



class ScalarBar(StrictModel):
    """PyVista's scalar bar (``add_scalar_bar``) of the unlit colormap; sizes and position are
    fractions of the window, as PyVista's."""

    title: str | None = Field(None, max_length=200, description="default: the array's name")
    n_labels: int = Field(5, ge=0, le=50, description="tick labels along the bar; 0 = none")
    fmt: str | None = Field(None, max_length=40, description="printf format of the labels, e.g. '%.2f'; default VTK's, 3 significant digits")
    vertical: bool = Field(False, description="a vertical bar at the right, or a horizontal one along the bottom")
    position: tuple[float, float] | None = Field(None, strict=False, description="[x, y] of its lower left corner, "
                                                 "fractions of the window; default PyVista's for the orientation")
    width: float | None = Field(None, strict=False, gt=0, le=1, allow_inf_nan=False, description="fraction of the window; default PyVista's")
    height: float | None = Field(None, strict=False, gt=0, le=1, allow_inf_nan=False, description="fraction of the window; default PyVista's")

    @field_validator("fmt")
    @classmethod
    def _one_number(cls, value):
        if value is not None and not _NUMBER_FORMAT.fullmatch(value):
            raise ValueError(f"fmt must be a printf format of one number, such as '%.2f' or '%.3g', got {value!r}")
        return value

    @field_validator("position")
    @classmethod
    def _in_window(cls, value):
        if value is not None and not all(0 <= c <= 1 for c in value):
            raise ValueError(f"position is [x, y], fractions of the window in 0..1, got {list(value)}")
        return value


#: Tags of ``scalar_bar``'s union: on or off, or the bar's options.
BAR_TAGS = ("on", "options")

#: ``scalar_bar: true | false | {title: ..., ...}``: an option's error is reported at the option.
ScalarBarField = Annotated[
    Union[Annotated[bool, Tag("on")], Annotated[ScalarBar, Tag("options")]],
    Discriminator(lambda value: "on" if isinstance(value, bool) else "options"),
]
