"""What ``shadepipe tune`` may change, per object and per scene, and the ladders it walks.

Per object: the interpolation (those the model can be shaded with) and one geometry ladder,
coarsest rung first and ending at the file's own setting: a primitive's ``source.resolution``
halved down to its smallest, a mesh file's face count halved down to :data:`FEWEST_FACES` (the
file's surface decimated once per rung, :mod:`~pipeline.analysis.tune_meshes`, and the
candidate reading that mesh instead). Per scene: RGB or a band count (:data:`BAND_LADDER`), when the
scene has spectra. A coarser rung never costs more to draw (fewer triangles, fewer bands):
the search relies on that, and on nothing about the errors.
"""
from __future__ import annotations

from dataclasses import dataclass

from pipeline.analysis.compare import has_resolution
from pipeline.config.schema import ObjectConfig
from pipeline.lighting import get_model
from pipeline.values.spectra import BAND_RANGE

#: The interpolations, cheapest first where frame times tie.
INTERPOLATIONS = ("flat", "gouraud", "phong")
#: The coarsest rung of a mesh file's face ladder.
FEWEST_FACES = 500
#: Spectral candidates, cheapest first: RGB (None), then band counts up to the finest the
#: schema takes, which is also the truth a spectral candidate is measured against.
BAND_LADDER: tuple[int | None, ...] = (None, 3, 6, 9, 12, 18, 24, 31, 48, 72, BAND_RANGE[1])
#: Smallest ``resolution`` of each primitive that has one (the schema's lower bounds).
LOWEST_RESOLUTION = {"plane": 1}
_DEFAULT_LOWEST = 3


@dataclass(frozen=True)
class Candidate:
    """One object's setting: its interpolation and its rung (a resolution, a face count, or None
    for the file's own geometry)."""

    interpolation: str
    resolution: int | None = None
    faces: int | None = None

    @property
    def name(self) -> str:
        rung = f" res {self.resolution}" if self.resolution else f" {self.faces} faces" if self.faces else ""
        return self.interpolation + rung


def halvings(top: int, lowest: int) -> list[int]:
    """``top`` and the powers of two below it down to ``lowest`` (at least one rung below
    ``top`` where ``top > lowest``), coarsest first: 400, 3 → [4, 8, ..., 256, 400]."""
    rungs = [top]
    step = 1 << max(top - 1, 1).bit_length() - 1  # the largest power of two below top
    while step >= lowest and step < top:
        rungs.append(step)
        step //= 2
    if len(rungs) == 1 and top > lowest:
        rungs.append(lowest)
    return sorted(set(rungs))


def decimatable(obj: ObjectConfig) -> bool:
    """A mesh file whose surface is the file's own (no contour or threshold makes it)."""
    return hasattr(obj.source, "file") and not (obj.filters and obj.filters[0].kind.accepts_datasets)


def ladder(obj: ObjectConfig, faces: int) -> list[Candidate]:
    """Every candidate of one object, grouped by interpolation, each group coarsest rung first
    and ending at the file's own geometry. ``faces``: the object's built face count."""
    interpolations = [i for i in INTERPOLATIONS if i in get_model(obj.material.model).interpolations]
    if has_resolution(obj):
        lowest = LOWEST_RESOLUTION.get(obj.source.primitive, _DEFAULT_LOWEST)
        rungs = [dict(resolution=r) for r in halvings(obj.source.resolution, lowest)]
    elif decimatable(obj) and faces > FEWEST_FACES:
        counts = halvings(faces, FEWEST_FACES)[:-1]  # the top rung is the file's mesh, undecimated
        rungs = [dict(faces=f) for f in counts] + [{}]
    else:
        rungs = [{}]
    return [Candidate(i, **r) for i in interpolations for r in rungs]


def apply(obj: ObjectConfig, c: Candidate, meshes: dict[int, str] | None = None) -> ObjectConfig:
    """``obj`` with the candidate's settings; ``meshes``: the decimated mesh file of each face count."""
    update: dict = {"interpolation": c.interpolation}
    if c.resolution is not None:
        update["source"] = obj.source.model_copy(update={"resolution": c.resolution})
    if c.faces is not None:
        update["source"] = obj.source.model_copy(update={"file": meshes[c.faces], "package": None})
    return obj.model_copy(update=update)


def file_candidate(obj: ObjectConfig) -> Candidate:
    """The file's own setting as a candidate."""
    return Candidate(obj.interpolation, obj.source.resolution if has_resolution(obj) else None)
