"""What ``shadepipe tune`` writes: the tuned pipeline file (the user's text with each changed
key commented with its measured error and time), the decimated meshes it reads, and a trade
plot per object."""
from __future__ import annotations

import io
from pathlib import Path

from pipeline.analysis.file_names import file_stem
from pipeline.analysis.tune import TuneResult, Trial, camera_fields
from pipeline.analysis.tune_yaml import SetValue, edited
from pipeline.config.lines import load_yaml_with_lines
from pipeline.config.load import load_data
from pipeline.files.outputs import write_bytes
from pipeline.scene.scene import load
from pipeline.values.printable import printable

#: The first line of a tuned file: how ``-o`` knows a file it may replace.
HEADER = "# shadepipe tune"


def _note(result: TuneResult, t: Trial, own: Trial) -> str:
    m = result.metric
    return (f"ΔE00 {m} {t.error(m):.2f} (was {own.error(m):.2f}), frame {t.timing.frame_ms:.2f} ms "
            f"(was {own.timing.frame_ms:.2f})")


def decimated(result: TuneResult) -> dict[int, str]:
    """Object index -> the decimated mesh file its chosen candidate reads (in the search's folder)."""
    return {o.index: o.meshes[o.chosen.candidate.faces] for o in result.objects if o.chosen.candidate.faces}


def changes(result: TuneResult, mesh_files: dict[int, str]) -> list[SetValue]:
    """The edits that turn the input file into the tuned one; ``mesh_files``: object index ->
    where the tuned file finds its decimated mesh (relative to the tuned file)."""
    out: list[SetValue] = []
    if result.band_trials:
        chosen = next(b for b in result.band_trials if b.bands == result.bands)
        first = result.band_trials[0]
        if result.file_bands != result.bands:
            note = (f"worst object ΔE00 {result.metric} {chosen.worst:.2f}, frame {chosen.timing.frame_ms:.2f} ms "
                    f"(RGB: {first.worst:.2f}, {first.timing.frame_ms:.2f} ms)")
            out.append(SetValue(("render", "spectral"), None if result.bands is None else {"bands": result.bands}, note))
    if result.viewer != result.file_viewer:
        trial = {v.viewer: v for v in result.viewer_trials}
        chosen, was = trial[result.viewer], trial[result.file_viewer]
        note = (f"worst object ΔE00 {result.metric} {chosen.worst:.2f} (was {was.worst:.2f}), frame {chosen.timing.frame_ms:.2f} ms "
                f"(was {was.timing.frame_ms:.2f})")
        if not result.camera_pinned:  # a pinned camera writes its viewer with it
            out.append(SetValue(("camera", "viewer"), result.viewer, note))
    for o in result.objects:
        chosen, own = o.chosen.candidate, o.own.candidate
        if chosen == own:
            continue
        note = _note(result, o.chosen, o.own)
        base = ("objects", o.index)
        if chosen.interpolation != own.interpolation:
            out.append(SetValue(base + ("interpolation",), chosen.interpolation, note))
        if chosen.resolution != own.resolution:
            out.append(SetValue(base + ("source", "resolution"), chosen.resolution, note))
        if chosen.faces is not None:
            note = f"the file's mesh decimated to {chosen.faces} faces (quadric edge collapse); {note}"
            out.append(SetValue(base + ("source", "file"), mesh_files[o.index], note))
            if _has_package(result, o.index):
                out.append(SetValue(base + ("source", "package"), None, "the decimated mesh is not in the package"))
    if result.camera_pinned:
        cam = load(result.tuned).camera()
        note = "the input's fitted view, pinned: the tuned meshes' bounds would move it"
        out.append(SetValue(("camera",), camera_fields(result.tuned.config.camera, cam), note))
    return out


def _has_package(result: TuneResult, index: int) -> bool:
    return result.tuned.lines.get(("objects", index, "source", "package")) is not None


def tuned_text(source_text: str, result: TuneResult, mesh_files: dict[int, str]) -> str:
    """The input file's text, tuned; checked to load as exactly the tuned configuration (with
    ``mesh_files`` in place of the search's decimated meshes)."""
    text = f"{HEADER}: ΔE00 {result.metric} <= {result.max_error:g}, measured against the truth of {Path(result.source).name}\n"
    text += edited(source_text, changes(result, mesh_files))
    data, lines = load_yaml_with_lines(text)
    again = load_data(data, result.tuned.source, result.tuned.base_dir, lines).config
    objects = [o.model_copy(update={"source": o.source.model_copy(update={"file": mesh_files[k]})}) if k in mesh_files else o
               for k, o in enumerate(result.tuned.config.objects)]
    if again.model_dump() != result.tuned.config.model_copy(update={"objects": objects}).model_dump():
        raise RuntimeError("the tuned file's text does not load as the tuned configuration")  # an internal error
    return text


def trade_plot_png(path: Path, result: TuneResult, index: int, inputs=()) -> None:
    """One object's candidates: error against steady frame time, one line per interpolation,
    the budget as a line, the chosen candidate and the file's own marked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    o = next(o for o in result.objects if o.index == index)
    m = result.metric
    fig, ax = plt.subplots(figsize=(6, 4), dpi=100)
    for name in dict.fromkeys(t.candidate.interpolation for t in o.trials):
        line = [t for t in o.trials if t.candidate.interpolation == name]
        ax.plot([t.timing.frame_ms for t in line], [t.error(m) for t in line], "o-", label=name)
        for t in line:
            rung = t.candidate.resolution or t.candidate.faces
            if rung:
                ax.annotate(str(rung), (t.timing.frame_ms, t.error(m)), fontsize=7, textcoords="offset points", xytext=(3, 3))
    ax.axhline(result.max_error, color="gray", linestyle="--", label=f"budget {result.max_error:g}")
    ax.plot([o.chosen.timing.frame_ms], [o.chosen.error(m)], "*", color="black", markersize=14, label="chosen")
    ax.plot([o.own.timing.frame_ms], [o.own.error(m)], "s", mfc="none", color="black", markersize=10, label="file's own")
    ax.set_xlabel("steady frame time, ms")
    ax.set_ylabel(f"ΔE00 {m} against the truth")
    ax.set_yscale("symlog", linthresh=result.max_error / 4)  # linear near 0 (an exact candidate), log above
    ax.set_title(f"{printable(o.label)} (labels: resolution or faces)", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", bbox_inches="tight")
    plt.close(fig)
    write_bytes(path, buffer.getvalue(), inputs)


def plot_name(label: str) -> str:
    """``trade_<object>.png``: the object's name (or ``objects_3_``) with only letters, digits, - and _."""
    return f"trade_{file_stem(label)}.png"
