"""The work a scene asks for, estimated in seconds from its validated config before any mesh is
built: each object's triangles (a primitive's from its resolution; a file's once it is read),
plus what its filters declare (:attr:`~pipeline.config.filter_steps.FilterKind.work`: smooth's
point-iterations, decimate's collapses, subdivide's new triangles). Every object may pass its
own limits while the whole scene, through YAML aliases, asks for minutes: the sum is bounded.
"""
from __future__ import annotations

from pipeline.config.sources import MeshSize

#: Seconds per triangle built, given normals and drawn (a 40x30 frame, phong): a resolution-2048
#: sphere (8.38M triangles) took 10.8 s, start-up included, on 2 cores shared with other work.
SECONDS_PER_TRIANGLE = 1.2e-6
#: Seconds per object besides its triangles (actor, shader, draw): 1,000 small spheres took 23.6 s.
SECONDS_PER_OBJECT = 0.02
#: Most estimated seconds a scene may ask for (benchmarks/RESULTS.md: scene work).
MAX_SCENE_SECONDS = 90.0


class StepRefused(ValueError):
    """A filter step whose own bound the estimate already exceeds; knows which ``filters:`` entry."""

    def __init__(self, index: int, name: str, message: str):
        self.index, self.name = index, name
        super().__init__(message)


def object_seconds(obj, size: MeshSize) -> float:
    """Estimated seconds of one object (an ``ObjectConfig``) whose source is ``size``: its filters'
    own work plus its largest mesh along the way drawn; :class:`StepRefused` for a step past its bound."""
    seconds, largest = SECONDS_PER_OBJECT, size.triangles
    for j, step in enumerate(obj.filters):
        if step.kind.work is None:
            continue
        try:
            spent, size = step.kind.work(step.params, size)
        except ValueError as exc:
            raise StepRefused(j, step.name, str(exc)) from None
        seconds, largest = seconds + spent, max(largest, size.triangles)
    return seconds + largest * SECONDS_PER_TRIANGLE


def too_much(seconds: float, objects: int) -> str | None:
    """The message for a scene of ``objects`` objects estimated at ``seconds``, when that is past the bound."""
    if seconds <= MAX_SCENE_SECONDS:
        return None
    return (f"the scene's work, about {seconds:.0f} s here for its {objects} object(s) (triangles drawn and filter "
            f"work, estimated before any is done), exceeds {MAX_SCENE_SECONDS:g} s: use fewer or coarser objects, "
            "or fewer filter iterations")


def work_problems(config) -> list[tuple[tuple, str]]:
    """A ``PipelineConfig``'s steps past their own bounds and a scene past :data:`MAX_SCENE_SECONDS`,
    as (field path, message); mesh files count as empty here (:func:`object_seconds` again once read)."""
    problems, total = [], 0.0
    for i, obj in enumerate(config.objects):
        try:
            total += object_seconds(obj, obj.source.mesh_size())
        except StepRefused as exc:
            problems.append((("objects", i, "filters", exc.index, exc.name), str(exc)))
    message = too_much(total, len(config.objects))
    return problems + ([(("objects",), message)] if message else [])
