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
from filters.constants import TUBE_RADIUS
from filters.decimate import decimate_seconds
from filters.glyph import GEOMETRY
from filters.smooth import smooth_seconds
from filters.subdivide import subdivided_faces
from pipeline.config.sources import MeshSize
from pipeline.errors import short
from pipeline.values.fields import Direction, DirectionOrName, StrictModel, Vec3

if TYPE_CHECKING:
    import pyvista as pv


Finite = Annotated[float, Field(allow_inf_nan=False)]


class CleanParams(StrictModel):
    tolerance: float = Field(0.0, ge=0, allow_inf_nan=False, description="merge distance, world units")


class NormalsParams(StrictModel):
    crease_angle: float = Field(30.0, ge=0, le=180, allow_inf_nan=False, description="degrees; 180 never splits")
    weighting: Literal["uniform", "area", "angle", "max"] = "angle"


class CurvatureParams(StrictModel):
    """No parameters: principal curvatures and directions (filters.curvature)."""


class ContourParams(StrictModel):
    array: str = Field(description="point array of the data (a volume, a grid or a surface)")
    values: list[Finite] = Field(min_length=1, max_length=256, description="isovalues")


class ThresholdParams(StrictModel):
    array: str = Field(description="point or cell array")
    range: tuple[Finite, Finite] = Field(
        strict=False, description="[lo, hi]: cells whose values lie in it are kept"
    )


class ExtractSurfaceParams(StrictModel):
    """No parameters: the outer surface of a grid (filters.extract_surface)."""


class SmoothParams(StrictModel):
    iterations: int = Field(20, ge=1, le=10000)
    # below ~1e-15 VTK's windowed sinc makes every point NaN (measured on a sphere, cube, torus)
    pass_band: float = Field(0.1, ge=1e-12, le=2, allow_inf_nan=False, description="smaller smooths more; at least 1e-12")


class DecimateParams(StrictModel):
    faces: int = Field(ge=4, le=100_000_000, description="target triangle count (welded, then quadric edge collapse; "
                                                         "boundaries kept; at most 1.5 times it, else an error)")
    crease_angle: float = Field(30.0, ge=0, le=180, allow_inf_nan=False,
                                description="degrees; faces at sharper edges are collapsed last (180: none)")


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


#: A plane's normal as PyVista takes it: ``[x, y, z]`` or an axis name.
PlaneNormal = DirectionOrName("x", "y", "z", "-x", "-y", "-z")


#: Lines are drawn as tubes (only surfaces are shaded): their radius and sides.
TubeRadius = Annotated[float | None, Field(gt=0, allow_inf_nan=False,
                                           description=f"tube radius, world units; omitted: {TUBE_RADIUS:g} × the data's diagonal")]
TubeSides = Annotated[int, Field(ge=3, le=360, description="sides around each tube")]


class ClipPlane(StrictModel):
    normal: PlaneNormal = Field("x", description="[x, y, z] or x, y, z, -x, -y, -z")
    origin: Vec3 | None = Field(None, description="a point of the plane; omitted: the data's centre")


class ClipBox(StrictModel):
    bounds: tuple[Finite, Finite, Finite, Finite, Finite, Finite] = Field(
        strict=False, description="[x_min, x_max, y_min, y_max, z_min, z_max]")

    @model_validator(mode="after")
    def _ordered(self):
        if any(self.bounds[2 * i] > self.bounds[2 * i + 1] for i in range(3)):
            raise ValueError("bounds must be [x_min, x_max, y_min, y_max, z_min, z_max], each min <= its max")
        return self


class ClipScalar(StrictModel):
    scalars: str = Field(description="point array of one component")
    value: Finite = Field(0.0, description="where the cut lies")


class ClipParams(StrictModel):
    """A cut (filters.clip): exactly one of plane, box, scalar."""

    plane: ClipPlane | None = None
    box: ClipBox | None = None
    scalar: ClipScalar | None = None
    invert: bool = Field(True, description="true (PyVista's default) keeps what lies behind the plane, outside the box, "
                                           "below the value")
    crinkle: bool = Field(False, description="keep whole cells instead of cutting them (plane, box)")

    @model_validator(mode="after")
    def _one_cut(self):
        if sum(getattr(self, name) is not None for name in ("plane", "box", "scalar")) != 1:
            raise ValueError("give exactly one cut: plane, box or scalar")
        return self


class SliceParams(ClipPlane):
    radius: TubeRadius = None
    n_sides: TubeSides = 20


class WarpByScalarParams(StrictModel):
    scalars: str = Field(description="point array of one component")
    factor: Finite = Field(1.0, description="points move factor × scalars")
    normal: Direction | None = Field(None, description="the direction they move in; omitted: each point's normal "
                                                       "(+z without normals)")


class WarpByVectorParams(StrictModel):
    vectors: str = Field(description="point array of three components (a displacement)")
    factor: Finite = Field(1.0, description="points move factor × vectors")


class CellDataToPointDataParams(StrictModel):
    pass_cell_data: bool = Field(False, description="keep the cell arrays too")


class PointDataToCellDataParams(StrictModel):
    pass_point_data: bool = Field(False, description="keep the point arrays too")
    categorical: bool = Field(False, description="a cell takes the value most of its points hold, not their mean")


class GlyphParams(StrictModel):
    geom: Literal[tuple(GEOMETRY)] = Field("arrow", description="the shape put at every point")  # type: ignore[valid-type]
    orient: str | None = Field(None, description="vector array the shapes turn along (+x to it); omitted: not turned")
    scale: str | None = Field(None, description="array the shapes are sized by (a vector's length); omitted: all factor")
    factor: float = Field(1.0, gt=0, allow_inf_nan=False, description="size of a shape of scale 1, world units")
    tolerance: float | None = Field(None, ge=0, le=1, allow_inf_nan=False,
                                    description="merge points closer than this fraction of the diagonal first")


class StreamlinesParams(StrictModel):
    vectors: str = Field(description="point array of three components")
    points: list[Vec3] | None = Field(None, min_length=1, max_length=100_000, description="starting points")
    pointa: Vec3 | None = Field(None, description="one end of a line of starting points")
    pointb: Vec3 | None = Field(None, description="its other end")
    n_points: int = Field(100, ge=1, le=100_000, description="the line's starting points are n_points + 1, evenly spaced")
    integration_direction: Literal["both", "forward", "backward"] = "both"
    max_length: float | None = Field(None, gt=0, allow_inf_nan=False,
                                     description="longest streamline; omitted: 4 × the data's diagonal")
    radius: TubeRadius = None
    n_sides: TubeSides = 20

    @model_validator(mode="after")
    def _seeds(self):
        if (self.pointa is None) != (self.pointb is None):
            raise ValueError("pointa and pointb go together")
        if (self.points is None) == (self.pointa is None):
            raise ValueError("give starting points: points, or pointa and pointb")
        return self


class TubeParams(StrictModel):
    radius: TubeRadius = None
    n_sides: TubeSides = 20
    capping: bool = Field(True, description="close the tubes' ends")


class ConnectivityParams(StrictModel):
    extraction_mode: Literal["all", "largest"] = Field("all", description="all regions, or the one of most cells")


class SubdivideParams(StrictModel):
    nsub: int = Field(ge=1, le=8, description="times every triangle is split into four")
    subfilter: Literal["linear", "butterfly", "loop"] = Field("linear", description="linear keeps the shape; "
                                                                                    "butterfly and loop round it")


class FillHolesParams(StrictModel):
    hole_size: float = Field(gt=0, allow_inf_nan=False,
                             description="holes whose boundary fits in a sphere of this radius are closed")


class FeatureEdgesParams(StrictModel):
    feature_angle: float = Field(30.0, ge=0, le=180, allow_inf_nan=False, description="degrees")
    boundary_edges: bool = Field(True, description="edges of one face")
    non_manifold_edges: bool = Field(True, description="edges of three or more faces")
    feature_edges: bool = Field(True, description="faces meeting at more than feature_angle")
    manifold_edges: bool = Field(True, description="every edge of two faces, when feature_edges is false (VTK's rule)")
    radius: TubeRadius = None
    n_sides: TubeSides = 20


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
    #: ``work(params, size)`` → (estimated seconds, the size it leaves), known before any mesh is
    #: built (pipeline.config.work); a ``ValueError`` past the filter's own bound. None: no work
    #: beyond the mesh's triangles, and the size unchanged.
    work: Callable[[Any, MeshSize], tuple[float, MeshSize]] | None = None


def _smooth_work(p: SmoothParams, size: MeshSize) -> tuple[float, MeshSize]:
    return smooth_seconds(size.points, p.iterations), size


def _decimate_work(p: DecimateParams, size: MeshSize) -> tuple[float, MeshSize]:
    if size.triangles <= p.faces:
        return 0.0, size
    return decimate_seconds(size.triangles, p.faces), MeshSize(p.faces // 2 + 2, p.faces)


def _subdivide_work(p: SubdivideParams, size: MeshSize) -> tuple[float, MeshSize]:
    triangles = subdivided_faces(size.triangles, p.nsub)
    return 0.0, MeshSize(size.points + (triangles - size.triangles) // 2, triangles)


#: The filters a pipeline file may name, in the order the schema and docs list them.
FILTERS: dict[str, FilterKind] = {
    "clean": FilterKind(CleanParams, filters.clean),
    "normals": FilterKind(NormalsParams, filters.normals),
    "curvature": FilterKind(CurvatureParams, filters.curvature),
    "contour": FilterKind(ContourParams, filters.contour, accepts_datasets=True, changes_shape=True),
    "threshold": FilterKind(ThresholdParams, filters.threshold, accepts_datasets=True, changes_shape=True),
    "extract_surface": FilterKind(ExtractSurfaceParams, filters.extract_surface, accepts_datasets=True),
    "smooth": FilterKind(SmoothParams, filters.smooth, changes_shape=True, work=_smooth_work),
    "elevation": FilterKind(ElevationParams, filters.elevation),
    "texture_map": FilterKind(TextureMapParams, filters.texture_map),
    "decimate": FilterKind(DecimateParams, filters.decimate, work=_decimate_work),
    "clip": FilterKind(ClipParams, filters.clip, accepts_datasets=True, changes_shape=True),
    "slice": FilterKind(SliceParams, filters.slice, accepts_datasets=True, changes_shape=True),
    "warp_by_scalar": FilterKind(WarpByScalarParams, filters.warp_by_scalar, accepts_datasets=True, changes_shape=True),
    "warp_by_vector": FilterKind(WarpByVectorParams, filters.warp_by_vector, accepts_datasets=True, changes_shape=True),
    "cell_data_to_point_data": FilterKind(CellDataToPointDataParams, filters.cell_data_to_point_data,
                                          accepts_datasets=True),
    "point_data_to_cell_data": FilterKind(PointDataToCellDataParams, filters.point_data_to_cell_data,
                                          accepts_datasets=True),
    "glyph": FilterKind(GlyphParams, filters.glyph, accepts_datasets=True, changes_shape=True),
    "streamlines": FilterKind(StreamlinesParams, filters.streamlines, accepts_datasets=True, changes_shape=True),
    "tube": FilterKind(TubeParams, filters.tube, accepts_datasets=True, changes_shape=True),
    "connectivity": FilterKind(ConnectivityParams, filters.connectivity, accepts_datasets=True, changes_shape=True),
    "subdivide": FilterKind(SubdivideParams, filters.subdivide, changes_shape=True, work=_subdivide_work),
    "fill_holes": FilterKind(FillHolesParams, filters.fill_holes, changes_shape=True),
    "feature_edges": FilterKind(FeatureEdgesParams, filters.feature_edges, changes_shape=True),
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
