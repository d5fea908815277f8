"""``shadepipe tune`` on its benchmark cases, in one run: what it chooses, that the tuned file
is within the budget of the truth (measured here, independently of the search), and what it saves.

    nice python benchmarks/tune_bench.py [--rounds 3] [--root TREE] [--skip-big]

1. A resolution-400 Blinn-Phong sphere at 640×480, p95 ≤ 1: the chosen setting, the tuned
   render's error against the exact sphere, steady frame time (tune's alternated rounds) and
   each file's whole render process (wall time, peak memory; alternated).
2. A 1,977,254-triangle bunny (pymeshlab's bunny, Loop-subdivided twice, then its longer
   edges split at their midpoints) at 640×480, p95 ≤ 1: faces kept, error against the
   undecimated mesh's G-buffer truth, end-to-end time (load → filters → frame, one process
   each) of the untuned file, the tuned file and a plain PyVista script rendering the full mesh.
3. The ColorChecker (configs/colorchecker.yaml) under D65, A and FL2, p95 ≤ 1: the band count
   each needs.
4. The search's own cost for 1, 2 and 4 objects.
"""
from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from _compare import ROOT, alternate, machine, parser, run_process, summary, use_tree

SPHERE = """\
version: 1
render: {size: [640, 480], background: black}
lights: [{type: directional, direction: [-1, -1, -1]}]
objects:
  - name: ball
    source: {primitive: sphere, radius: 1, resolution: 400}
    interpolation: phong
    material: {model: blinn_phong, color: tan, specular: 0.5, shininess: 32}
"""

BUNNY = """\
version: 1
render: {size: [640, 480], background: white}
lights: [{type: directional, direction: [-0.5, -1, -1]}]
objects:
  - name: bunny
    source: {file: bunny2M.ply}
    material: {model: blinn_phong, color: "#c8a27a", specular: 0.3, shininess: 32}
"""

PYVISTA_SCRIPT = """\
import pyvista as pv
mesh = pv.read(MESH).compute_normals(split_vertices=False)
pl = pv.Plotter(off_screen=True, window_size=(640, 480))
pl.ren_win.SetMultiSamples(0)
pl.add_mesh(mesh, color="#c8a27a", smooth_shading=True, specular=0.3, specular_power=32)
pl.screenshot(OUT)
"""


def p95_against(image: np.ndarray, truth, k: int) -> float:
    from scipy import ndimage

    from pipeline.reference import delta_e

    mask = ndimage.binary_erosion(truth.object_index == k, iterations=2)
    return float(np.percentile(delta_e(image[..., :3], truth.pixels)[mask], 95))


def tuned_file(folder: Path, name: str, text: str, result) -> Path:
    """The tuned file and its decimated meshes, written as the CLI writes them."""
    from pipeline.analysis import tune_report

    out = folder / f"{name}-tuned.yaml"
    names = {}
    for k, path in tune_report.decimated(result).items():
        target = out.with_name(f"{out.stem}-{Path(path).name}")
        target.write_bytes(Path(path).read_bytes())
        names[k] = target.name
    out.write_text(tune_report.tuned_text(text, result, names))
    return out


def render_process(path: Path, png: Path) -> list[str]:
    return [sys.executable, "-c", "import sys; from pipeline.cli import main; sys.exit(main())", "render", str(path), "-o", str(png)]


def case(folder: Path, name: str, text: str, budget: float = 1.0):
    import pipeline
    from pipeline.analysis import tune
    from pipeline.reference import render_reference

    path = folder / f"{name}.yaml"
    path.write_text(text)
    result = tune.search(pipeline.config.load_config(path), budget)
    out = tuned_file(folder, name, text, result)
    truth = render_reference(pipeline.load(path), viewer="local")
    image = pipeline.load(out).render()
    errors = [p95_against(image, truth, k) for k in range(len(result.objects))]
    return result, out, errors


def sphere_case(folder: Path, rounds: int) -> None:
    import pipeline

    result, out, errors = case(folder, "sphere400", SPHERE)
    o = result.objects[0]
    ra, rb = alternate(lambda: run_process(render_process(out, folder / "t.png")),
                       lambda: run_process(render_process(folder / "sphere400.yaml", folder / "i.png")), rounds)
    s_time, s_mem = summary(ra, rb), summary(ra, rb, "MiB")
    meshes = [pipeline.load(p).objects[0].mesh for p in (folder / "sphere400.yaml", out)]
    print("\n### Resolution-400 Phong sphere, 640×480, p95 ≤ 1\n")
    print(f"- chosen: **{o.chosen.candidate.name}** (file: {o.own.candidate.name}); tuned render against the exact sphere, "
          f"measured independently: p95 **{errors[0]:.3f}** (tune's own figure {result.verified[0].p95:.3f})")
    print(f"- steady frame (tune's alternated rounds): input {result.input_timing.frame_ms:.2f} ms, tuned "
          f"{result.tuned_timing.frame_ms:.2f} ms (**{result.tuned_timing.frame_ms / result.input_timing.frame_ms:.2f}×**); "
          f"first frame {result.input_timing.first_frame_ms:.0f} → {result.tuned_timing.first_frame_ms:.0f} ms")
    print(f"- whole render process (tuned / input, {s_time['n']} alternated rounds): wall {s_time['a']:.2f} / "
          f"{s_time['b']:.2f} s ({s_time['ratio']:.2f}×), peak memory {s_mem['a']:.0f} / {s_mem['b']:.0f} MiB "
          f"({s_mem['ratio']:.2f}×)")
    print(f"- mesh: {meshes[0].n_cells:,} → {meshes[1].n_cells:,} triangles, {meshes[0].actual_memory_size:,} → "
          f"{meshes[1].actual_memory_size:,} KiB")
    print(f"- viewer: {result.viewer}; search: {result.candidates} candidates in {result.search_s:.1f} s")


def make_bunny(path: Path) -> int:
    import pymeshlab
    import pyvista as pv

    bunny = pv.read(Path(pymeshlab.__file__).parent / "tests/sample_meshes/bunny.obj").triangulate().clean()
    dense = bunny.subdivide(2, "loop")
    edges = dense.extract_all_edges()
    ends = edges.points[edges.lines.reshape(-1, 3)[:, 1:]]
    lengths = np.linalg.norm(ends[:, 1] - ends[:, 0], axis=1)
    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(np.asarray(dense.points, float), np.asarray(dense.regular_faces, np.int32)))
    ms.meshing_surface_subdivision_midpoint(iterations=1, threshold=pymeshlab.PureValue(float(np.percentile(lengths, 60))))
    mesh = pv.PolyData.from_regular_faces(ms.current_mesh().vertex_matrix(), ms.current_mesh().face_matrix())
    mesh.save(path, binary=True)
    return mesh.n_cells


def bunny_case(folder: Path, rounds: int) -> None:
    faces = make_bunny(folder / "bunny2M.ply")
    result, out, errors = case(folder, "bunny", BUNNY)
    o = result.objects[0]
    kept = o.chosen.candidate.faces or faces
    pv_cmd = [sys.executable, "-c", f"MESH, OUT = {str(folder / 'bunny2M.ply')!r}, {str(folder / 'pv.png')!r}\n" + PYVISTA_SCRIPT]
    runs = {"tuned": [], "untuned": [], "pyvista": []}
    for r in range(rounds):  # alternated, each first in turn
        order = list(runs)[r % 3:] + list(runs)[:r % 3]
        for who in order:
            cmd = {"tuned": render_process(out, folder / "t.png"), "untuned": render_process(folder / "bunny.yaml", folder / "u.png"),
                   "pyvista": pv_cmd}[who]
            runs[who].append(run_process(cmd, cwd=folder)["s"])
    med = {k: float(np.median(v)) for k, v in runs.items()}
    print(f"\n### {faces:,}-triangle bunny, 640×480, p95 ≤ 1\n")
    print(f"- chosen: **{o.chosen.candidate.name}**: {kept:,} of {faces:,} triangles kept ({kept / faces:.1%}); tuned "
          f"render against the undecimated mesh's G-buffer truth, measured independently: p95 **{errors[0]:.3f}** "
          f"(tune's {result.verified[0].p95:.3f})")
    print(f"- end-to-end (load → filters → frame, one process each, median of {rounds} alternated rounds): tuned "
          f"{med['tuned']:.2f} s, untuned {med['untuned']:.2f} s, PyVista full mesh {med['pyvista']:.2f} s: tuned / PyVista "
          f"**{med['tuned'] / med['pyvista']:.2f}×**, tuned / untuned {med['tuned'] / med['untuned']:.2f}×")
    print(f"- steady frame: untuned {result.input_timing.frame_ms:.1f} ms, tuned {result.tuned_timing.frame_ms:.1f} ms")
    print(f"- viewer: {result.viewer}; search: {result.candidates} candidates in {result.search_s / 60:.1f} min "
          "(decimating the ladder included)\n")
    print("| candidate | p95 | steady frame ms | triangles drawn |\n|---|---:|---:|---:|")
    for t in o.trials:
        mark = " (chosen)" if t is o.chosen else " (the file's)" if t is o.own else ""
        print(f"| {t.candidate.name}{mark} | {t.p95:.3f} | {t.timing.frame_ms:.1f} | {t.triangles:,} |")


def colorchecker_case(folder: Path) -> None:
    import yaml

    from pipeline.analysis import tune
    from pipeline.config import load_config

    print("\n### ColorChecker (configs/colorchecker.yaml at 300×200), p95 ≤ 1: the band count each illuminant needs\n")
    print("| illuminant | chosen | worst patch at the chosen count | RGB's worst patch | search s |")
    print("|---|---:|---:|---:|---:|")
    base = yaml.safe_load((ROOT / "configs" / "colorchecker.yaml").read_text())
    for illuminant in ("D65", "A", "FL2"):
        data = dict(base, lights=[dict(base["lights"][0], color={"illuminant": illuminant})])
        data["render"] = dict(data["render"], size=[300, 200])
        result = tune.search(load_config(data), 1.0)
        chosen = next(b for b in result.band_trials if b.bands == result.bands)
        print(f"| {illuminant} | {'RGB' if result.bands is None else f'{result.bands} bands'} | {chosen.worst:.2f} | "
              f"{result.band_trials[0].worst:.2f} | {result.search_s:.0f} |")


def objects_case(folder: Path) -> None:
    import pipeline
    from pipeline.analysis import tune

    print("\n### The search's cost against the number of objects (resolution-64 spheres, 320×240, p95 ≤ 1)\n")
    print("| objects | candidates | search s | s per object |")
    print("|---:|---:|---:|---:|")
    for n in (1, 2, 4):
        objects = [{"name": f"ball{i}", "source": {"primitive": "sphere", "radius": 0.4, "resolution": 64},
                    "transform": {"translate": [i - (n - 1) / 2, 0, 0]}, "material": {"model": "blinn_phong"}} for i in range(n)]
        cfg = {"render": {"size": [320, 240]}, "camera": {"position": [0, 0, 2 + 1.2 * n], "focal_point": [0, 0, 0]},
               "lights": [{"type": "directional", "direction": [-1, -1, -1]}], "objects": objects}
        start = time.perf_counter()
        result = tune.search(pipeline.config.load_config(cfg), 1.0)
        wall = time.perf_counter() - start
        print(f"| {n} | {result.candidates} | {wall:.1f} | {wall / n:.1f} |")


def main() -> None:
    ap = parser(__doc__)
    ap.add_argument("--skip-big", action="store_true", help="leave out the 2M-triangle case")
    args = ap.parse_args()
    use_tree(args.root)
    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    print(f"## shadepipe tune\n\n- {machine()}, tree {args.root}")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        sphere_case(folder, args.rounds)
        colorchecker_case(folder)
        objects_case(folder)
        if not args.skip_big:
            bunny_case(folder, args.rounds)


if __name__ == "__main__":
    main()
