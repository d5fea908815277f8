"""The ``filters:`` steps of an object (docs/filters.md): each filter's parameters, the
registry :data:`FILTERS` that holds everything the pipeline asks of a filter, and the one-key
step built from it.

A new filter is one function in ``filters/`` and one line in :data:`FILTERS` (its parameters
model beside the others); code outside the package adds one with :func:`register_filter`.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Annotated, Any, Literal, get_args

from pydantic import BaseModel, Field, model_validator
from pydantic.fields import FieldInfo

import filters
from pipeline.errors import short
from pipeline.values.fields import StrictModel, Vec3

if TYPE_CHECKING:
    import pyvista as pv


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


@dataclass(frozen=True)
class FilterKind:
    """One kind of filter: everything the pipeline asks of it."""

    #: The step's parameters (``- name: {...}``), validated and documented as the schema.
    params: type[StrictModel]
    #: ``run(data, **params)`` → a new dataset; a ``ValueError`` when it refuses its input.
    run: Callable[..., pv.DataSet]
    #: Takes any dataset, so it may run on a grid or volume before that is a surface.
    accepts_datasets: bool = False
    #: Afterwards a primitive's mesh is no longer that primitive's exact surface (moved or cut),
    #: so the float64 reference shades the mesh instead of ray-casting the primitive.
    changes_shape: bool = False


#: The filters a pipeline file may name, in the order the schema and docs list them.
FILTERS: dict[str, FilterKind] = {
    "clean": FilterKind(CleanParams, filters.clean),
    "normals": FilterKind(NormalsParams, filters.normals),
    "curvature": FilterKind(CurvatureParams, filters.curvature),
    "contour": FilterKind(ContourParams, filters.contour, accepts_datasets=True, changes_shape=True),
    "threshold": FilterKind(ThresholdParams, filters.threshold, accepts_datasets=True, changes_shape=True),
    "extract_surface": FilterKind(ExtractSurfaceParams, filters.extract_surface, accepts_datasets=True),
    "smooth": FilterKind(SmoothParams, filters.smooth, changes_shape=True),
    "elevation": FilterKind(ElevationParams, filters.elevation),
    "texture_map": FilterKind(TextureMapParams, filters.texture_map),
    "decimate": FilterKind(DecimateParams, filters.decimate),
}


class FilterStep(StrictModel):
    """One ``filters:`` entry: a mapping with exactly one key, the filter's name."""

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

    @property
    def kind(self) -> FilterKind:
        return FILTERS[self.name]


def register_filter(name: str, kind: FilterKind) -> None:
    """Add the filter ``name`` from outside the package (a plugin, a test) and rebuild the
    schema (:func:`rebuild_filter_steps`): pipeline files may name it from then on, and
    ``shadepipe schema`` lists it. ``ValueError`` if the name is taken."""
    if name in FILTERS:
        raise ValueError(f"a filter named {short(name)} is already registered")
    FILTERS[name] = kind
    rebuild_filter_steps()


def rebuild_filter_steps() -> None:
    """Give :class:`FilterStep` one optional field per entry of :data:`FILTERS`, then rebuild it
    and every model that holds it (``ObjectConfig``, ``PipelineConfig``): call after changing
    :data:`FILTERS` by hand (pydantic builds a model's validator once, when it is defined)."""
    FilterStep.model_fields.clear()
    FilterStep.model_fields.update(
        {name: FieldInfo.from_annotated_attribute(kind.params | None, None) for name, kind in FILTERS.items()})
    _rebuild(FilterStep)


def _rebuild(model: type[BaseModel]) -> None:
    """Rebuild ``model``, then, in turn, every model with a field that holds it."""
    model.model_rebuild(force=True)
    for holder in _models(StrictModel):
        if holder is not model and any(_mentions(f.annotation, model) for f in holder.model_fields.values()):
            _rebuild(holder)


def _models(base: type[BaseModel]) -> list[type[BaseModel]]:
    return [m for sub in base.__subclasses__() for m in (sub, *_models(sub))]


def _mentions(annotation: Any, model: type[BaseModel]) -> bool:
    return annotation is model or any(_mentions(arg, model) for arg in get_args(annotation))


rebuild_filter_steps()
