"""``shadepipe compare``: a scene's GPU image against its float64 reference, per object, with
the time it costs, over interpolations and tessellations the user asks for (issue 11).

For each variant the report has, per object, CIEDE2000 mean / p95 / max over the object's
interior pixels (a 2-pixel silhouette band excluded, as in the tests; edge lines and scalar
bars too, which the reference does not draw), the steady frame time
(median of repeated renders of the built scene) and the first-frame time (building the
actors, compiling the shaders, drawing once). Each object says which reference it was
measured against (:data:`REFERENCES`): primitives are ray-cast exactly, so their figure includes
the tessellation's error; mesh files and data sets are shaded from float G-buffers of their own
mesh, so theirs is the shading's error on that mesh only.
"""
from __future__ import annotations

import json
import statistics
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from scipy import ndimage
from vtkmodules.vtkRenderingCore import vtkActor2D

from pipeline.config import LoadedConfig
from pipeline.render.window import window_pixels
from pipeline.scene.scene import Scene, load

#: Steady frames timed per variant (the median is reported).
FRAMES = 10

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
    frame_ms: float
    first_frame_ms: float

    @property
    def name(self) -> str:
        parts = [self.interpolation or "file", f"res {self.resolution}" if self.resolution else ""]
        return " ".join(p for p in parts if p)


def variant_config(loaded: LoadedConfig, interpolation: str | None, resolution: int | None) -> LoadedConfig:
    """The file's config with every object's interpolation and primitive resolution replaced."""
    objects = []
    for obj in loaded.config.objects:
        update: dict = {}
        if interpolation is not None:
            update["interpolation"] = interpolation
        if resolution is not None and "resolution" in type(obj.source).model_fields:
            update["source"] = obj.source.model_copy(update={"resolution": resolution})
        objects.append(obj.model_copy(update=update))
    config = loaded.config.model_copy(update={"objects": objects})
    return LoadedConfig(config, loaded.source, loaded.base_dir, loaded.lines)


def measure(scene: Scene, frames: int = FRAMES) -> tuple[np.ndarray, float, float, np.ndarray]:
    """The GPU image, the median steady frame time and the first-frame time (ms), and the
    pixels of its overlays (:func:`overlay_pixels`)."""
    start = time.perf_counter()
    pl = scene.plotter()
    first = (time.perf_counter() - start) * 1e3
    try:
        times = []
        for _ in range(frames):
            t = time.perf_counter()
            pl.ren_win.Render()
            times.append((time.perf_counter() - t) * 1e3)
        image = window_pixels(pl.ren_win)
        return image, statistics.median(times), first, overlay_pixels(pl, image)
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


def compare_variant(loaded: LoadedConfig, interpolation: str | None, resolution: int | None) -> tuple[Variant, np.ndarray]:
    """One variant's report and its per-pixel ΔE00 map (NaN off the objects)."""
    from pipeline.reference import delta_e, render_reference  # the float64 renderer: only for comparisons

    scene = load(variant_config(loaded, interpolation, resolution))
    image, frame_ms, first_ms, overlay = measure(scene)
    ref = render_reference(scene, viewer="local")  # an infinite viewer's error shows against the local truth
    de = delta_e(image[..., :3], ref.pixels)
    de_map = np.full(de.shape, np.nan)
    objects = []
    for k, obj in enumerate(scene.objects):
        mask = ndimage.binary_erosion(ref.object_index == k, iterations=2) & ~overlay
        values = de[mask]
        de_map[mask] = values
        stats = (float(values.mean()), float(np.percentile(values, 95)), float(values.max())) if values.size else (0.0,) * 3
        method = ref.methods[k]
        objects.append(ObjectError(obj.label, int(values.size), *stats, method, REFERENCES[method]))
    return Variant(interpolation, resolution, objects, frame_ms, first_ms), de_map


def error_map_png(path: Path, de_map: np.ndarray, title: str) -> None:
    """A perceptual (magma) map of ΔE00 with a legend in ΔE units; grey where no object is. The
    scale tops at the 95th percentile (at least 1): silhouette misfits of a coarse mesh would
    otherwise wash out the interior; larger values show at the top colour."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    h, w = de_map.shape
    top = max(1.0, float(np.nanpercentile(de_map, 95)) if np.isfinite(de_map).any() else 1.0)
    fig, ax = plt.subplots(figsize=(w / 100 + 1.4, h / 100 + 0.5), dpi=100)
    cmap = matplotlib.colormaps["magma"].with_extremes(bad="#808080")
    shown = ax.imshow(np.ma.masked_invalid(de_map), cmap=cmap, vmin=0.0, vmax=top, interpolation="nearest")
    ax.set_title(title, fontsize=9)
    ax.set_axis_off()
    fig.colorbar(shown, ax=ax, label="ΔE00 (CIEDE2000)", fraction=0.05, extend="max")
    fig.savefig(path, bbox_inches="tight")
    plt.close(fig)


def trade_plot_png(path: Path, variants: list[Variant]) -> None:
    """Mean ΔE00 against steady frame time, one line per interpolation: the curve a user picks from."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4), dpi=100)
    for name in dict.fromkeys(v.interpolation or "file" for v in variants):
        line = sorted((v for v in variants if (v.interpolation or "file") == name), key=lambda v: v.resolution or 0)
        errors = [np.mean([o.mean for o in v.objects]) for v in line]
        ax.plot([v.frame_ms for v in line], errors, "o-", label=name)
        for v, e in zip(line, errors):
            if v.resolution:
                ax.annotate(str(v.resolution), (v.frame_ms, e), fontsize=7, textcoords="offset points", xytext=(3, 3))
    ax.set_xlabel("steady frame time, ms")
    ax.set_ylabel("mean ΔE00 against the float64 reference")
    ax.set_yscale("log")
    ax.legend(title="interpolation (labels: resolution)")
    ax.grid(True, which="both", alpha=0.3)
    fig.savefig(path, bbox_inches="tight")
    plt.close(fig)


def table(variants: list[Variant]) -> str:
    """The report as text: one row per variant and object, then what each reference used means."""
    rows = ["variant            object               mean     p95     max   frame ms  first ms  reference"]
    for v in variants:
        for o in v.objects:
            rows.append(f"{v.name:18s} {o.label[:20]:20s} {o.mean:6.3f} {o.p95:7.3f} {o.max:7.2f} {v.frame_ms:9.2f} "
                        f"{v.first_frame_ms:9.1f}  {o.reference}")
    used = dict.fromkeys(o.reference for v in variants for o in v.objects)
    rows += ["", "ΔE00 over interior pixels; reference:"] + [f"  {name}: {REFERENCES[name]}" for name in used]
    return "\n".join(rows)


def report_json(variants: list[Variant]) -> str:
    return json.dumps([asdict(v) | {"name": v.name} for v in variants], indent=2)
