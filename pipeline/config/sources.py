"""The ``source`` of an object (docs/pipeline-file.md#sources-objectssource): the primitives, each built with PyVista and
centred at the origin, and mesh or dataset files; a union tagged by ``primitive`` or ``file``.
"""
from __future__ import annotations

from typing import Annotated, Any, Literal, NamedTuple, Union

from pydantic import Discriminator, Field, Tag

from pipeline.values.fields import Direction, FileName, Positive, StrictModel

class MeshSize(NamedTuple):
    """How big a mesh is (or will be): what the scene's work is estimated from (pipeline.config.work)."""

    points: int
    triangles: int


Resolution = Annotated[int, Field(ge=3, le=4096)]
# The primitives whose triangles grow with resolution² (2·r² triangles), bounded by what renders
# under a 3 GiB address-space cap within ~60 s (2026-12-17, 2 cores, 40x30 frame, phong): sphere
# 2048 in 3.9 s, 4096 aborts (std::bad_alloc); plane 2048 in 7.2 s; torus 1448 in 18 s, 2048 in
# 85 s. Flat shading triples the points: sphere 2048 flat is a located out-of-memory error.
MAX_SURFACE_RESOLUTION, MAX_TORUS_RESOLUTION = 2048, 1448
SurfaceResolution = Annotated[int, Field(ge=3, le=MAX_SURFACE_RESOLUTION)]


class Sphere(StrictModel):
    primitive: Literal["sphere"]
    radius: Positive = 0.5
    resolution: SurfaceResolution = 30

    def mesh_size(self) -> MeshSize:
        """PyVista's sphere: ``r - 2`` rings of ``r`` points and the poles."""
        r = self.resolution
        return MeshSize(r * (r - 2) + 2, 2 * r * (r - 2))


class Cube(StrictModel):
    primitive: Literal["cube"]
    size: Positive = 1.0

    def mesh_size(self) -> MeshSize:
        """Six faces of their own four corners each, two triangles a face."""
        return MeshSize(24, 12)


class _Axial(StrictModel):
    """Fields of the primitives built around an axis (PyVista's defaults: along x)."""

    radius: Positive = 0.5
    height: Positive = 1.0
    direction: Direction = (1.0, 0.0, 0.0)
    capping: bool = True


class Cylinder(_Axial):
    primitive: Literal["cylinder"]
    resolution: Resolution = 100

    def mesh_size(self) -> MeshSize:
        """``r`` quads of side; each cap an ``r``-gon of its own rim points."""
        r = self.resolution
        return MeshSize(4 * r, 4 * r - 4) if self.capping else MeshSize(2 * r, 2 * r)


class Cone(_Axial):
    primitive: Literal["cone"]
    resolution: Resolution = 6

    def mesh_size(self) -> MeshSize:
        """``r`` side triangles to the apex, and the base ``r``-gon."""
        r = self.resolution
        return MeshSize(r + 1, 2 * r - 2) if self.capping else MeshSize(r + 2, r)


class Torus(StrictModel):
    primitive: Literal["torus"]
    ring_radius: Positive = 1.0
    cross_section_radius: Positive = 0.2
    resolution: Annotated[int, Field(ge=3, le=MAX_TORUS_RESOLUTION)] = 50

    def mesh_size(self) -> MeshSize:
        """A periodic ``(r - 1)²`` grid, two triangles a cell."""
        r = self.resolution - 1
        return MeshSize(r * r, 2 * r * r)


class Plane(StrictModel):
    primitive: Literal["plane"]
    size: Positive = 1.0
    resolution: Annotated[int, Field(ge=1, le=MAX_SURFACE_RESOLUTION)] = 10

    def mesh_size(self) -> MeshSize:
        """An ``r × r`` grid of cells, two triangles a cell."""
        r = self.resolution
        return MeshSize((r + 1) ** 2, 2 * r * r)


class MeshFile(StrictModel):
    file: FileName = Field(
        description="mesh or dataset path (.ply .obj .stl .off .vtk .vtp .vtu .vts .vtr .vti .vtm), relative to the pipeline file"
    )
    package: str | None = Field(
        None, description="read `file` from inside this installed Python package (e.g. pyvista)"
    )

    def mesh_size(self) -> MeshSize:
        """Unknown until the file is read (the scene counts it then): none."""
        return MeshSize(0, 0)


#: Tags of the ``source`` union: the primitives' names and ``file``.
SOURCE_TAGS = ("sphere", "cube", "cylinder", "cone", "torus", "plane", "file")


def _source_tag(value: Any) -> str | None:
    if isinstance(value, dict):
        return "file" if "file" in value else value.get("primitive")
    return getattr(value, "primitive", "file" if isinstance(value, MeshFile) else None)


Source = Annotated[
    Union[
        Annotated[Sphere, Tag("sphere")],
        Annotated[Cube, Tag("cube")],
        Annotated[Cylinder, Tag("cylinder")],
        Annotated[Cone, Tag("cone")],
        Annotated[Torus, Tag("torus")],
        Annotated[Plane, Tag("plane")],
        Annotated[MeshFile, Tag("file")],
    ],
    Discriminator(
        _source_tag,
        custom_error_type="source",
        custom_error_message="expected {primitive: sphere|cube|cylinder|cone|torus|plane, ...} or {file: PATH}",
    ),
]
