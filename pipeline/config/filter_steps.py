"""The ``filters:`` steps of an object (docs/filters.md): each filter's parameters, and the
one-key step that names it.
"""
from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from pipeline.errors import short
from pipeline.values.fields import StrictModel, Vec3


class CleanParams(StrictModel):
    tolerance: float = Field(0.0, ge=0, allow_inf_nan=False, description="merge distance, world units")


class NormalsParams(StrictModel):
    crease_angle: float = Field(30.0, ge=0, le=180, allow_inf_nan=False, description="degrees; 180 never splits")
    weighting: Literal["uniform", "area", "angle", "max"] = "angle"


class CurvatureParams(StrictModel):
    """No parameters: principal curvatures and directions (filters.curvature)."""


class ContourParams(StrictModel):
    array: str = Field(description="point array of the data (a volume, a grid or a surface)")
    values: list[Annotated[float, Field(allow_inf_nan=False)]] = Field(min_length=1, max_length=256, description="isovalues")


class ThresholdParams(StrictModel):
    array: str = Field(description="point or cell array")
    range: tuple[Annotated[float, Field(allow_inf_nan=False)], Annotated[float, Field(allow_inf_nan=False)]] = Field(
        strict=False, description="[lo, hi]: cells whose values lie in it are kept"
    )


class ExtractSurfaceParams(StrictModel):
    """No parameters: the outer surface of a grid (filters.extract_surface)."""


class SmoothParams(StrictModel):
    iterations: int = Field(20, ge=1, le=10000)
    # below ~1e-15 VTK's windowed sinc makes every point NaN (measured on a sphere, cube, torus)
    pass_band: float = Field(0.1, ge=1e-12, le=2, allow_inf_nan=False, description="smaller smooths more; at least 1e-12")


class DecimateParams(StrictModel):
    faces: int = Field(ge=4, le=100_000_000, description="target triangle count (quadric edge collapse; boundaries kept)")
    crease_angle: float = Field(30.0, ge=0, le=180, allow_inf_nan=False,
                                description="degrees; faces touching a sharper edge are kept (180: none)")


class ElevationParams(StrictModel):
    low: Vec3 = Field(description="where elevation is 0")
    high: Vec3 = Field(description="where elevation is 1")


class PlaneMapParams(StrictModel):
    origin: Vec3 | None = Field(None, description="where (u, v) = (0, 0); omitted with point_u and point_v: VTK fits a plane")
    point_u: Vec3 | None = Field(None, description="where (u, v) = (1, 0)")
    point_v: Vec3 | None = Field(None, description="where (u, v) = (0, 1)")


class SphereMapParams(StrictModel):
    center: Vec3 | None = Field(None, description="omitted: the points' mean")


class CylinderMapParams(StrictModel):
    point1: Vec3 | None = Field(None, description="one end of the axis; omitted with point2: VTK fits the axis")
    point2: Vec3 | None = None


class TextureMapParams(StrictModel):
    """Texture coordinates by one projection (filters.texture_map): exactly one of the three."""

    plane: PlaneMapParams | None = None
    sphere: SphereMapParams | None = None
    cylinder: CylinderMapParams | None = None

    @model_validator(mode="after")
    def _one_projection(self):
        given = [name for name in ("plane", "sphere", "cylinder") if getattr(self, name) is not None]
        if len(given) != 1:
            raise ValueError("give exactly one projection: plane, sphere or cylinder")
        plane = self.plane
        if plane is not None and len({plane.origin is None, plane.point_u is None, plane.point_v is None}) > 1:
            raise ValueError("plane takes origin, point_u and point_v together, or none of them")
        if self.cylinder is not None and (self.cylinder.point1 is None) != (self.cylinder.point2 is None):
            raise ValueError("cylinder takes point1 and point2 together, or neither")
        return self


FILTERS: dict[str, type[StrictModel]] = {
    "clean": CleanParams, "normals": NormalsParams, "curvature": CurvatureParams, "contour": ContourParams,
    "threshold": ThresholdParams, "extract_surface": ExtractSurfaceParams, "smooth": SmoothParams,
    "elevation": ElevationParams, "texture_map": TextureMapParams, "decimate": DecimateParams,
}
#: Filters that take any dataset (volumes, grids) and so may come before it is a surface.
DATASET_FILTERS = ("contour", "threshold", "extract_surface")


class FilterStep(StrictModel):
    """One ``filters:`` entry: a mapping with exactly one key, the filter's name."""

    clean: CleanParams | None = None
    normals: NormalsParams | None = None
    curvature: CurvatureParams | None = None
    contour: ContourParams | None = None
    threshold: ThresholdParams | None = None
    extract_surface: ExtractSurfaceParams | None = None
    smooth: SmoothParams | None = None
    elevation: ElevationParams | None = None
    texture_map: TextureMapParams | None = None
    decimate: DecimateParams | None = None

    @model_validator(mode="before")
    @classmethod
    def _one_filter(cls, value):
        if isinstance(value, str):
            value = {value: None}
        if not isinstance(value, dict) or len(value) != 1:
            raise ValueError(f"each filter is a mapping with one key, one of {', '.join(FILTERS)}")
        (name, params), = value.items()
        if name not in FILTERS:
            raise ValueError(f"unknown filter {short(name)}; choose from {', '.join(FILTERS)}")
        return {name: params if params is not None else {}}

    @property
    def name(self) -> str:
        return next(iter(self.model_fields_set))

    @property
    def params(self) -> StrictModel:
        return getattr(self, self.name)
