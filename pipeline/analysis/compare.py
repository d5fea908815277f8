"""``shadepipe compare``: a scene's GPU image against its float64 reference, per object, with
the time it costs, over interpolations and tessellations the user asks for.

For each variant the report has, per object, CIEDE2000 mean / p95 / max over the object's
interior pixels (a 2-pixel silhouette band excluded, as in the tests; edge lines and scalar
bars too, which the reference does not draw), the steady frame time (median and quartiles of
frames drawn in rounds that alternate the variants, wall clock and CPU) and the first-frame
time (building the actors, compiling the shaders, drawing once), and the GL renderer. Each object says which reference it was
measured against (:data:`REFERENCES`): primitives are ray-cast exactly, so their figure includes
the tessellation's error; mesh files and data sets are shaded from float G-buffers of their own
mesh, so theirs is the shading's error on that mesh only.
"""
from __future__ import annotations

import io
import json
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import pyvista as pv
from vtkmodules.vtkRenderingCore import vtkActor2D

from pipeline.config import LoadedConfig
from pipeline.config.schema import ObjectConfig
from pipeline.errors import PipelineError, Problem
from pipeline.files.outputs import write_bytes
from pipeline.vtk_side.gl_checks import gl_renderer
from pipeline.vtk_side.pixels import window_pixels
from pipeline.scene.scene import Scene, load
from pipeline.values.printable import printable

#: Timing: rounds over all variants in turn (each round starts one variant further on, since a
#: frame drawn first in a round runs 8–15 % slower: benchmarks/RESULTS.md), frames per variant
#: and round. The median and quartiles of all of a variant's frames are reported.
ROUNDS, FRAMES = 5, 4

#: What each reference method measures, as the report states it.
REFERENCES = {
    "exact": "exact primitive, ray-cast in float64: the tessellation's error is part of the figure",
    "gbuffer": "the object's own mesh, from float G-buffers: the tessellation's error is not part of the figure",
}


@dataclass
class ObjectError:
    label: str
    pixels: int
    mean: float
    p95: float
    max: float
    reference: str  # a key of REFERENCES
    reference_note: str


@dataclass
class Variant:
    interpolation: str | None  # None: as the file says
    resolution: int | None
    objects: list[ObjectError]
    frame_ms: float  # median steady frame, wall clock
    frame_ms_quartiles: tuple[float, float]  # its spread: 25th and 75th percentiles, wall clock
    frame_cpu_ms: float  # median steady frame, this process's CPU time (llvmpipe's threads count too)
    first_frame_ms: float  # building the actors, compiling the shaders, drawing once

    @property
    def name(self) -> str:
        return variant_name(self.interpolation, self.resolution)


def variant_name(interpolation: str | None, resolution: int | None) -> str:
    """A variant's name in the table and report (``phong res 16``); its error map is ``error_<name>.png``."""
    parts = [interpolation or "file", f"res {resolution}" if resolution else ""]
    return " ".join(p for p in parts if p)


def error_map_name(interpolation: str | None, resolution: int | None) -> str:
    """The file name of a variant's error map: ``error_phong_res_16.png``."""
    return f"error_{variant_name(interpolation, resolution).replace(' ', '_')}.png"


@dataclass
class Timing:
    frame_ms: float
    frame_ms_quartiles: tuple[float, float]
    frame_cpu_ms: float
    first_frame_ms: float


def variant_config(loaded: LoadedConfig, interpolation: str | None, resolution: int | None) -> LoadedConfig:
    """The file's config with every object's interpolation and primitive resolution replaced."""
    objects = []
    for obj in loaded.config.objects:
        update: dict = {}
        if interpolation is not None:
            update["interpolation"] = interpolation
        if resolution is not None and has_resolution(obj):
            update["source"] = obj.source.model_copy(update={"resolution": resolution})
        objects.append(obj.model_copy(update=update))
    config = loaded.config.model_copy(update={"objects": objects})
    return LoadedConfig(config, loaded.source, loaded.base_dir, loaded.lines)


def has_resolution(obj: ObjectConfig) -> bool:
    """Whether an object's source is a primitive with a ``resolution`` (a mesh file has none)."""
    return "resolution" in type(obj.source).model_fields


def variants_asked(loaded: LoadedConfig, interpolations: list[str] | None, resolutions: list[int] | None) -> list[tuple]:
    """The distinct ``(interpolation, resolution)`` variants asked for. ``resolutions`` on a scene
    without primitives is an input error (they would all be the same scene)."""
    if resolutions and not any(has_resolution(obj) for obj in loaded.config.objects):
        message = "applies to primitives' source.resolution; this scene has no primitive with one (its sources are mesh files)"
        raise PipelineError([Problem(loaded.source, "--resolutions", message)])
    asked = [(i, r) for i in (interpolations or [None]) for r in (resolutions or [None])]
    seen, distinct = set(), []
    for interpolation, resolution in asked:
        key = variant_config(loaded, interpolation, resolution).config.model_dump_json()
        if key not in seen:
            seen.add(key)
            distinct.append((interpolation, resolution))
    return distinct


def measure(scene: Scene) -> tuple[np.ndarray, np.ndarray]:
    """The GPU image and the pixels of its overlays (:func:`overlay_pixels`)."""
    pl = scene.plotter()
    try:
        image = window_pixels(pl.ren_win)
        return image, overlay_pixels(pl, image)
    finally:
        pl.close()


def overlay_pixels(pl, image: np.ndarray) -> np.ndarray:
    """``(H, W)`` bool: where edge lines or a scalar bar change the picture. The reference draws
    neither, so these pixels are left out of the figures. Found by drawing the frame again
    with only the shaded surfaces (the actors carrying shadepipe's shader replacements)."""
    hidden = [a for a in pl.renderer.GetActors() if a.GetShaderProperty().GetNumberOfShaderReplacements() == 0]
    hidden += [p for p in pl.renderer.GetViewProps() if isinstance(p, vtkActor2D)]  # the scalar bars
    for actor in hidden:
        actor.SetVisibility(False)
    pl.ren_win.Render()
    surfaces_only = window_pixels(pl.ren_win)
    for actor in hidden:
        actor.SetVisibility(True)
    return np.any(image != surfaces_only, axis=2)


def timings(scenes: list[Scene], rounds: int = ROUNDS, frames: int = FRAMES) -> tuple[list[Timing], str]:
    """Each scene's frame times, alternated round by round, and the GL renderer that drew them."""
    warm = pv.Plotter(off_screen=True, window_size=(8, 8))  # the process's GL start-up is no variant's cost
    warm.ren_win.Render()
    renderer = gl_renderer(warm.ren_win)
    warm.close()
    plotters, first = [], []
    try:
        for scene in scenes:
            start = time.perf_counter()
            plotters.append(scene.plotter())
            first.append((time.perf_counter() - start) * 1e3)
        wall: list[list[float]] = [[] for _ in scenes]
        cpu: list[list[float]] = [[] for _ in scenes]
        for r in range(rounds):
            for k in (np.arange(len(scenes)) + r) % len(scenes):
                for _ in range(frames):
                    t, c = time.perf_counter(), time.process_time()
                    plotters[k].ren_win.Render()
                    wall[k].append((time.perf_counter() - t) * 1e3)
                    cpu[k].append((time.process_time() - c) * 1e3)
    finally:
        for pl in plotters:
            pl.close()
    return [Timing(float(np.median(w)), (float(np.percentile(w, 25)), float(np.percentile(w, 75))), float(np.median(c)), f)
            for w, c, f in zip(wall, cpu, first)], renderer


def errors(scene: Scene) -> tuple[list[ObjectError], np.ndarray]:
    """Per object, ΔE00 of the GPU image against the float64 reference, and the per-pixel map (NaN off the objects)."""
    from pipeline.reference import (  # the float64 renderer: only for comparisons
        delta_e,
        render_reference,
    )
    from pipeline.reference.metric import interior, summary

    image, overlay = measure(scene)
    ref = render_reference(scene, viewer="local")  # an infinite viewer's error shows against the local truth
    de = delta_e(image[..., :3], ref.pixels)
    de_map = np.full(de.shape, np.nan)
    objects = []
    for k, obj in enumerate(scene.objects):
        mask = interior(ref.object_index, k, overlay)
        values = de[mask]
        de_map[mask] = values
        method = ref.methods[k]
        objects.append(ObjectError(obj.label, int(values.size), *summary(values), method, REFERENCES[method]))
    return objects, de_map


@dataclass
class Comparison:
    variants: list[Variant]
    error_maps: list[np.ndarray]
    renderer: str  # the GL renderer that drew the GPU images and was timed


def compare_all(loaded: LoadedConfig, interpolations: list[str] | None = None,
                resolutions: list[int] | None = None) -> Comparison:
    """Every variant asked for (:func:`variants_asked`): its errors, and its frame times taken
    in alternated rounds with the others'."""
    asked = variants_asked(loaded, interpolations, resolutions)
    scenes = [load(variant_config(loaded, *v)) for v in asked]
    timed, renderer = timings(scenes)
    variants, maps = [], []
    for (interpolation, resolution), scene, t in zip(asked, scenes, timed):
        objects, de_map = errors(scene)
        variants.append(Variant(interpolation, resolution, objects, t.frame_ms, t.frame_ms_quartiles, t.frame_cpu_ms,
                                t.first_frame_ms))
        maps.append(de_map)
    return Comparison(variants, maps, renderer)


def compare_variant(loaded: LoadedConfig, interpolation: str | None, resolution: int | None) -> tuple[Variant, np.ndarray]:
    """One variant's report and its per-pixel ΔE00 map (NaN off the objects)."""
    run = compare_all(loaded, [interpolation] if interpolation else None, [resolution] if resolution else None)
    return run.variants[0], run.error_maps[0]


def error_scale(maps: list[np.ndarray]) -> float:
    """One ΔE00 scale for every error map of a run: the top of the colour bar, at the largest
    95th percentile of the maps (at least 1), so that equal colours mean equal errors."""
    tops = [float(np.nanpercentile(m, 95)) for m in maps if np.isfinite(m).any()]
    return max([1.0] + tops)


def error_map_png(path: Path, de_map: np.ndarray, title: str, top: float | None = None, inputs=()) -> None:
    """A perceptual (magma) map of ΔE00 with a legend in ΔE units; grey where no object is. The
    scale tops at ``top`` (:func:`error_scale` of the run), by default this map's 95th
    percentile (at least 1): silhouette misfits of a coarse mesh would otherwise wash out the
    interior; larger values show at the top colour."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    h, w = de_map.shape
    top = error_scale([de_map]) if top is None else top
    fig, ax = plt.subplots(figsize=(w / 100 + 1.4, h / 100 + 0.5), dpi=100)
    cmap = matplotlib.colormaps["magma"].with_extremes(bad="#808080")
    shown = ax.imshow(np.ma.masked_invalid(de_map), cmap=cmap, vmin=0.0, vmax=top, interpolation="nearest")
    ax.set_title(printable(title), fontsize=9)
    ax.set_axis_off()
    fig.colorbar(shown, ax=ax, label="ΔE00 (CIEDE2000)", fraction=0.05, extend="max")
    _save(fig, path, inputs)


def _save(fig, path: Path, inputs) -> None:
    """A figure written as PNG under the output policy (atomically, never over an input)."""
    import matplotlib.pyplot as plt

    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", bbox_inches="tight")
    plt.close(fig)
    write_bytes(path, buffer.getvalue(), inputs)


def trade_plot_png(path: Path, variants: list[Variant], inputs=()) -> None:
    """Mean ΔE00 against steady frame time, one line per interpolation: the curve a user picks from."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4), dpi=100)
    all_errors = []
    for name in dict.fromkeys(v.interpolation or "file" for v in variants):
        line = sorted((v for v in variants if (v.interpolation or "file") == name), key=lambda v: v.resolution or 0)
        errors = [np.mean([o.mean for o in v.objects]) for v in line]
        all_errors.append(errors)
        ax.plot([v.frame_ms for v in line], errors, "o-", label=name)
        for v, e in zip(line, errors):
            if v.resolution:
                ax.annotate(str(v.resolution), (v.frame_ms, e), fontsize=7, textcoords="offset points", xytext=(3, 3))
    ax.set_xlabel("steady frame time, ms")
    ax.set_ylabel("mean ΔE00 against the float64 reference")
    if min(min(e) for e in all_errors) > 0:  # a log axis needs positive values (a mesh's own G-buffer can give 0)
        ax.set_yscale("log")
    ax.legend(title="interpolation (labels: resolution)")
    ax.grid(True, which="both", alpha=0.3)
    _save(fig, path, inputs)


def table(run: Comparison) -> str:
    """The report as text: one row per variant and object, then what the columns and each reference used mean."""
    rows = ["variant            object               mean     p95     max   frame ms (quartiles)   cpu ms  first ms  reference"]
    for v in run.variants:
        lo, hi = v.frame_ms_quartiles
        for o in v.objects:
            rows.append(f"{v.name:18s} {printable(o.label)[:20]:20s} {o.mean:6.3f} {o.p95:7.3f} {o.max:7.2f} {v.frame_ms:9.2f} "
                        f"({lo:5.2f}-{hi:5.2f}) {v.frame_cpu_ms:8.2f} {v.first_frame_ms:9.1f}  {o.reference}")
    used = dict.fromkeys(o.reference for v in run.variants for o in v.objects)
    rows += ["", f"ΔE00 over interior pixels. Frames: median wall clock and its quartiles, and the median CPU time of "
             f"this process, over {ROUNDS} alternated rounds of {FRAMES} frames; renderer: {run.renderer}. A first frame "
             "compiles only the shaders no earlier variant compiled. Reference:"]
    rows += [f"  {name}: {REFERENCES[name]}" for name in used]
    return "\n".join(rows)


def report_json(run: Comparison) -> str:
    return json.dumps({"renderer": run.renderer, "rounds": ROUNDS, "frames_per_round": FRAMES,
                       "variants": [asdict(v) | {"name": v.name} for v in run.variants]}, indent=2)
