"""``shadepipe tune``: per object, the cheapest settings whose render stays within an error
budget of the scene's truth, measured.

The truth is the float64 reference of the file as given, at its render size, with a local
viewer: a primitive ray-cast exactly, a mesh file from the G-buffers of its undecimated mesh;
a scene with spectra at the finest band count (:data:`~pipeline.analysis.tune_candidates.BAND_LADDER`).
A candidate's error is ΔE00 (``p95``, ``mean`` or ``max``) over the object's interior pixels
in the truth (a 2-pixel silhouette band, edge lines and scalar bars left out, as ``compare``
does); its cost the steady frame time (median of alternated rounds, quartiles reported) and
the first-frame time, reported apart.

Search and its pruning:

1. Scene-wide settings first, the whole scene at a time, every object held to the budget
   (:mod:`~pipeline.analysis.tune_scene`): for scenes with spectra, band counts from RGB up,
   the first that holds (a finer one costs more); then the viewer model, both timed, the
   cheaper that holds.
2. Then each object alone (the others are not drawn, the camera is the scene's: an object's
   pixels do not depend on the other objects' settings), per interpolation, its geometry
   ladder from the coarsest rung up (a mesh file's rungs are decimated once, each from the
   next finer one, and written as files the candidate reads), **stopping at the first rung that meets the budget**.
   Only the finer rungs of that interpolation are skipped, and each costs at least as much
   as the one found, so no cheaper candidate that meets the budget is skipped; nothing is
   assumed about how the error varies along the ladder. The candidates evaluated (and the
   file's own setting) are timed together in alternated rounds, and the cheapest one that
   meets the budget wins (:func:`cheapest`: within the timing's spread, fewer triangles).

Work grows linearly in the number of objects: each object's candidates are drawn alone. No
candidate of an object meeting the budget is an input error naming the object and its best
error (:class:`ImpossibleBudget`).
"""
from __future__ import annotations

import math
import tempfile
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from pipeline.analysis.compare import Timing, measure, timings
from pipeline.analysis.file_names import unique_stems
from pipeline.analysis.compare_spectral import has_spectra, with_bands
from pipeline.analysis.tune_candidates import INTERPOLATIONS, Candidate, apply, file_candidate, ladder
from pipeline.analysis.tune_measure import METRICS, PinnedScene, object_stats, truth_of, with_objects
from pipeline.analysis.tune_meshes import decimated_meshes
from pipeline.analysis.tune_scene import BandTrial, ViewerTrial, search_bands, search_viewer, with_viewer
from pipeline.config import LoadedConfig, load_config
from pipeline.errors import PipelineError, Problem
from pipeline.scene.camera import Camera
from pipeline.scene.scene import Scene, load
from pipeline.values.printable import printable



class ImpossibleBudget(PipelineError):
    """Not even an object's most accurate candidate meets the budget."""


@dataclass
class Trial:
    """One candidate measured: ΔE00 statistics over the object's pixels, and its timing."""

    candidate: Candidate
    mean: float
    p95: float
    max: float
    timing: Timing | None = None
    triangles: int = 0  # drawn

    def error(self, metric: str) -> float:
        return getattr(self, metric)


@dataclass
class ObjectTune:
    label: str
    index: int
    trials: list[Trial]  # in the order evaluated; the file's own setting is one of them
    chosen: Trial
    own: Trial  # the file's setting
    meshes: dict[int, str] = field(default_factory=dict)  # face count -> the decimated mesh file tried


@dataclass
class TuneResult:
    """What ``tune`` measured and chose, and the tuned configuration."""

    source: str
    metric: str
    max_error: float
    objects: list[ObjectTune]
    band_trials: list[BandTrial]
    bands: int | None  # chosen (None: RGB); only meaningful when band_trials is not empty
    tuned: LoadedConfig
    verified: list[Trial] = field(default_factory=list)  # the tuned scene, per object, against the truth
    input_timing: Timing | None = None
    tuned_timing: Timing | None = None
    renderer: str = ""
    search_s: float = 0.0

    camera_pinned: bool = False  # the input's fitted view written into the tuned file
    file_bands: int | None = None  # the file's render.spectral bands (None: RGB)
    viewer_trials: list[ViewerTrial] = field(default_factory=list)
    viewer: str = "local"  # chosen
    file_viewer: str = "local"
    mesh_folder: object = None  # keeps a temporary folder of decimated meshes alive with the result

    @property
    def candidates(self) -> int:
        return sum(len(o.trials) for o in self.objects) + len(self.band_trials) + len(self.viewer_trials)

    def table(self) -> str:
        """Every candidate measured, per object (``*`` the one chosen, ``=`` the file's own),
        then the tuned scene against the input."""
        m = self.metric
        rows = [f"tune {self.source}: the cheapest settings within ΔE00 {m} <= {self.max_error:g} of the truth", ""]
        if self.band_trials:
            rows.append("scene: spectral        worst object  frame ms (quartiles)  first ms")
            for b in self.band_trials:
                mark = "*" if b.bands == self.bands else " "
                rows.append(f"  {mark} {_bands_name(b.bands):18s} {b.worst:9.3f}  {_timing(b.timing)}")
            rows.append("")
        rows.append("scene: viewer          worst object  frame ms (quartiles)  first ms")
        for v in self.viewer_trials:
            mark = "*" if v.viewer == self.viewer else " "
            rows.append(f"  {mark} {v.viewer:18s} {v.worst:9.3f}  {_timing(v.timing)}")
        rows.append("")
        rows.append("object               candidate             mean     p95     max  frame ms (quartiles)  first ms")
        for o in self.objects:
            for t in o.trials:
                mark = "*" if t is o.chosen else "=" if t is o.own else " "
                passed = "" if t.error(m) <= self.max_error else "  over"
                rows.append(f"{printable(o.label)[:20]:20s} {mark} {t.candidate.name:19s} {t.mean:6.3f} {t.p95:7.3f} {t.max:7.2f}  "
                            f"{_timing(t.timing)}{passed}")
        rows += ["", "tuned scene, drawn whole (* chosen, = the file's own; errors against the truth):"]
        for o, v in zip(self.objects, self.verified):
            rows.append(f"  {printable(o.label)[:20]:20s} {v.candidate.name:19s} {m} {v.error(m):.3f} (file's own {o.own.error(m):.3f})")
        if self.input_timing and self.tuned_timing:
            rows.append(f"  steady frame: input {_timing(self.input_timing)}; tuned {_timing(self.tuned_timing)} "
                        f"({self.tuned_timing.frame_ms / self.input_timing.frame_ms:.2f}x)")
        if self.camera_pinned:
            rows.append("  camera: the input's fitted view, pinned (the tuned meshes' bounds would have moved it)")
        rows.append(f"search: {self.candidates} candidates in {self.search_s:.1f} s; renderer: {self.renderer}")
        return "\n".join(rows)


def _bands_name(bands: int | None) -> str:
    return "RGB" if bands is None else f"{bands} bands"


def _timing(t: Timing | None) -> str:
    if t is None:
        return "not timed"
    lo, hi = t.frame_ms_quartiles
    return f"{t.frame_ms:8.2f} ({lo:.2f}-{hi:.2f}) {t.first_frame_ms:8.1f}"


def check_budget(max_error: float, metric: str) -> None:
    if not (isinstance(max_error, (int, float)) and math.isfinite(max_error) and max_error > 0):
        raise PipelineError([Problem("tune", "--max-error", f"expected a ΔE00 budget > 0, got {max_error!r}")])
    if metric not in METRICS:
        raise PipelineError([Problem("tune", "--metric", f"expected one of {', '.join(METRICS)}, got {metric!r}")])


def search(loaded: LoadedConfig, max_error: float, metric: str = "p95") -> TuneResult:
    """Measure and choose (the module's docstring says how); raise :class:`ImpossibleBudget`.
    Decimated meshes are written in a temporary folder that lives as long as the result."""
    check_budget(max_error, metric)
    start = time.perf_counter()
    folder = tempfile.TemporaryDirectory(prefix="shadepipe-tune-")
    scene = load(loaded)
    camera = scene.camera()
    truth = truth_of(loaded)
    spectral = loaded.config.render.spectral
    file_bands = bands = spectral.bands if spectral is not None else None
    band_trials = []
    if has_spectra(loaded):
        band_trials, bands = search_bands(loaded, truth, max_error, metric)
        loaded = with_bands(loaded, bands)
    file_viewer = loaded.config.camera.viewer
    viewer_trials, viewer = search_viewer(loaded, truth, max_error, metric)
    loaded = with_viewer(loaded, viewer)
    objects, renderer = [], ""
    for obj, stem in zip(scene.objects, unique_stems([o.label for o in scene.objects])):
        tuned, renderer = _search_object(loaded, obj, stem, camera, truth, max_error, metric, Path(folder.name))
        objects.append(tuned)
    tuned = with_objects(loaded, [apply(o.config, t.chosen.candidate, t.meshes) for o, t in zip(scene.objects, objects)])
    moved = not _same_camera(load(tuned).camera(), camera)
    if moved:
        tuned = LoadedConfig(tuned.config.model_copy(update={"camera": pinned_camera(tuned.config.camera, camera)}),
                             tuned.source, tuned.base_dir, tuned.lines)
    result = TuneResult(loaded.source, metric, max_error, objects, band_trials, bands, tuned, renderer=renderer,
                        camera_pinned=moved, file_bands=file_bands, viewer_trials=viewer_trials, viewer=viewer,
                        file_viewer=file_viewer, mesh_folder=folder)
    _verify(result, scene, truth)
    result.search_s = time.perf_counter() - start
    return result


def _same_camera(a: Camera, b: Camera) -> bool:
    """Whether two cameras draw the same view (a parallel scale counts only in parallel projection)."""
    fields = ("position", "focal_point", "view_up", "view_angle") + ("parallel_scale",) * a.parallel
    return a.parallel == b.parallel and all(np.allclose(getattr(a, f), getattr(b, f), rtol=1e-9, atol=1e-12) for f in fields)


def camera_fields(cfg, cam: Camera) -> dict:
    """A camera config's fields that draw exactly ``cam`` (fitted values written out)."""
    fields = {"position": cam.position.tolist(), "focal_point": cam.focal_point.tolist(), "view_up": cam.view_up.tolist(),
              "projection": cfg.projection, "view_angle": float(cam.view_angle)}
    if cam.parallel:
        fields["parallel_scale"] = float(cam.parallel_scale)
    if cfg.viewer != "local":
        fields["viewer"] = cfg.viewer
    return fields


def pinned_camera(cfg, cam: Camera):
    """``cfg`` replaced by one that draws ``cam`` whatever the scene's bounds."""
    return type(cfg).model_validate(camera_fields(cfg, cam))


def tune(spec, max_error: float, metric: str = "p95") -> tuple[Scene, TuneResult]:
    """The tuned :class:`Scene` of ``spec`` (a Scene, path, mapping or loaded config) and what was
    measured (``result.table()`` prints it); raise :class:`ImpossibleBudget` when an object cannot
    meet ``max_error``."""
    loaded = spec.loaded if isinstance(spec, Scene) else spec if isinstance(spec, LoadedConfig) else load_config(spec)
    result = search(loaded, max_error, metric)
    return load(result.tuned), result


def _search_object(loaded: LoadedConfig, obj, stem: str, camera: Camera, truth, max_error: float, metric: str,
                   folder: Path) -> tuple[ObjectTune, str]:
    """One object's candidates, drawn alone through the scene's camera (the module's step 2);
    ``stem``: the object's own in file names."""
    cfg = obj.config
    candidates = ladder(cfg, obj.mesh.n_cells)
    counts = sorted({c.faces for c in candidates if c.faces})
    reached = decimated_meshes(cfg, stem, loaded.base_dir, counts, folder) if counts else {}
    candidates = [c if c.faces is None else replace(c, faces=reached[c.faces][0])  # the faces a rung has, not its target
                  for c in candidates if c.faces is None or c.faces in reached]  # rungs that decimate further
    meshes = dict(reached.values())
    own = file_candidate(cfg)
    trials: dict[Candidate, Trial] = {}
    scenes: dict[Candidate, Scene] = {}

    def evaluate(c: Candidate) -> Trial | None:
        """``c`` measured; None where the object cannot be drawn so (a normal map under flat
        shading, a rung decimated to nothing): a setting to skip, not the user's error."""
        if c not in trials:
            try:
                scene = PinnedScene(load(with_objects(loaded, [apply(cfg, c, meshes)])), camera)
            except PipelineError:
                if c == own:  # the file's own setting loaded before: any error is real
                    raise
                return None
            image, overlay = measure(scene)
            trials[c] = Trial(c, *object_stats(image, overlay, truth, obj.index), triangles=scene.objects[0].mesh.n_cells)
            scenes[c] = scene
        return trials[c]

    for interpolation in dict.fromkeys(c.interpolation for c in candidates):
        for c in (c for c in candidates if c.interpolation == interpolation):  # coarsest first
            trial = evaluate(c)
            if trial is not None and trial.error(metric) <= max_error:
                break  # the finer rungs cost more
    evaluate(own)  # the file's own setting, for comparison
    timed, renderer = timings(list(scenes.values()))
    for c, t in zip(scenes, timed):
        trials[c].timing = t
    evaluated = list(trials.values())
    passing = [t for t in evaluated if t.error(metric) <= max_error]
    if not passing:
        best = min(evaluated, key=lambda t: t.error(metric))
        message = (f"no setting of {obj.label} meets ΔE00 {metric} <= {max_error:g}: the most accurate, {best.candidate.name}, "
                   f"measures {best.error(metric):.3g}")
        raise ImpossibleBudget([loaded.problem(("objects", obj.index), message)])
    return ObjectTune(obj.label, obj.index, evaluated, cheapest(passing), trials[own], meshes), renderer


def cheapest(passing: list[Trial]) -> Trial:
    """The least median steady frame time; candidates whose quartiles reach the cheapest's are
    timed as equal, and the one drawing fewest triangles (then flat, gouraud, phong) wins."""
    best = min(passing, key=lambda t: t.timing.frame_ms)
    tied = [t for t in passing if t.timing.frame_ms_quartiles[0] <= best.timing.frame_ms_quartiles[1]]
    return min(tied, key=lambda t: (t.triangles, INTERPOLATIONS.index(t.candidate.interpolation)))


def _verify(result: TuneResult, scene: Scene, truth) -> None:
    """The tuned scene drawn whole, each object's error against the truth, and its frame time
    against the input's, alternated."""
    tuned = load(result.tuned)
    image, overlay = measure(tuned)
    for o in result.objects:
        result.verified.append(Trial(o.chosen.candidate, *object_stats(image, overlay, truth, o.index)))
    (result.input_timing, result.tuned_timing), result.renderer = timings([scene, tuned])
