"""Vertex normals: accuracy against analytic normals, and time and peak memory against VTK.

Run ``python benchmarks/normals_bench.py``; it prints the ``## Vertex normals`` section of
``benchmarks/RESULTS.md`` as Markdown. ``--quick`` runs small sizes only (a smoke test).
"""
from __future__ import annotations

import argparse
import os
import platform
import statistics
import subprocess
import sys
import time
from importlib import metadata

import numpy as np
import pymeshlab
import pyvista as pv
import vtk
from scipy.spatial import ConvexHull
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
import filters  # noqa: E402
from filters.normals import WEIGHTINGS  # noqa: E402

PYMESHLAB = {"uniform": "Simple Average", "area": "By Area", "angle": "By Angle", "max": "As defined by N. Max"}


# ---------------------------------------------------------------- meshes with exact normals
def sphere_regular(resolution: int) -> tuple[pv.PolyData, np.ndarray]:
    mesh = pv.Sphere(radius=1.0, theta_resolution=resolution, phi_resolution=resolution)
    mesh.point_data.clear()
    return mesh, np.asarray(mesh.points, dtype=np.float64)


def sphere_irregular(count: int, seed: int = 0) -> tuple[pv.PolyData, np.ndarray]:
    """Convex hull of random points on the unit sphere."""
    points = np.random.default_rng(seed).normal(size=(count, 3))
    points /= np.linalg.norm(points, axis=1, keepdims=True)
    faces = ConvexHull(points).simplices.copy()
    a, b, c = (points[faces[:, k]] for k in range(3))
    inward = (np.cross(b - a, c - a) * a).sum(1) < 0
    faces[inward] = faces[inward][:, [0, 2, 1]]
    return pv.PolyData(points.astype(np.float32), pv.CellArray.from_regular_cells(faces)), points


def torus(n_u: int, jitter: float, seed: int = 0, ring: float = 1.0, tube: float = 0.35) -> tuple[pv.PolyData, np.ndarray]:
    """A torus from an (n_u x n_u/2) parameter grid; with ``jitter`` > 0 the grid points move
    by up to that fraction of a cell and each quad gets a random diagonal (irregular; at 0.25
    no triangle folds over)."""
    n_v = n_u // 2
    rng = np.random.default_rng(seed)
    i, j = np.meshgrid(np.arange(n_u), np.arange(n_v), indexing="ij")
    u = (i + jitter * rng.uniform(-1, 1, i.shape)) * 2 * np.pi / n_u
    v = (j + jitter * rng.uniform(-1, 1, j.shape)) * 2 * np.pi / n_v
    u, v = u.ravel(), v.ravel()
    points = np.c_[(ring + tube * np.cos(v)) * np.cos(u), (ring + tube * np.cos(v)) * np.sin(u), tube * np.sin(v)]
    normals = np.c_[np.cos(v) * np.cos(u), np.cos(v) * np.sin(u), np.sin(v)]
    a = (i * n_v + j).ravel()
    b = (((i + 1) % n_u) * n_v + j).ravel()
    c = (((i + 1) % n_u) * n_v + (j + 1) % n_v).ravel()
    d = (i * n_v + (j + 1) % n_v).ravel()
    flip = rng.random(len(a)) < 0.5 if jitter > 0 else np.zeros(len(a), dtype=bool)
    first = np.where(flip[:, None], np.c_[a, b, d], np.c_[a, b, c])
    second = np.where(flip[:, None], np.c_[b, c, d], np.c_[a, c, d])
    faces = np.vstack([first, second])
    return pv.PolyData(points.astype(np.float32), pv.CellArray.from_regular_cells(faces)), normals


# ---------------------------------------------------------------- methods
def vtk_normals(mesh: pv.PolyData, crease_angle: float) -> pv.PolyData:
    """The same job for VTK: feature angle, splitting on (off at 180), consistency off."""
    stripped = mesh.copy(deep=False)
    stripped.point_data.clear()  # else VTK may return the normals it was given
    f = vtkPolyDataNormals()
    f.SetInputData(stripped)
    f.SetFeatureAngle(crease_angle)
    f.SetSplitting(crease_angle < 180)
    f.ConsistencyOff()
    f.AutoOrientNormalsOff()
    f.Update()
    return pv.wrap(f.GetOutput())


def pymeshlab_normals(mesh: pv.PolyData, weighting: str) -> np.ndarray:
    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(np.asarray(mesh.points, dtype=np.float64), mesh.regular_faces))
    ms.compute_normal_per_vertex(weightmode=PYMESHLAB[weighting])
    return ms.current_mesh().vertex_normal_matrix()


def error_degrees(normals: np.ndarray, exact: np.ndarray) -> np.ndarray:
    a = np.asarray(normals, dtype=np.float64)
    b = exact / np.linalg.norm(exact, axis=1, keepdims=True)
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), (a * b).sum(1)))


def peak_rss_during(call) -> tuple[object, float]:
    """Run ``call()``; return its result and the process's peak resident memory above what it
    used before (input mesh loaded), in MiB; output included. Linux: /proc/self/clear_refs
    resets the high-water mark."""

    def read(field: str) -> int:
        with open("/proc/self/status") as status:
            return next(int(line.split()[1]) for line in status if line.startswith(field))

    with open("/proc/self/clear_refs", "w") as clear:
        clear.write("5")
    before = read("VmRSS:")
    result = call()
    return result, (read("VmHWM:") - before) / 1024


# ---------------------------------------------------------------- the tables
def accuracy(quick: bool) -> list[str]:
    cases = [
        ("sphere, UV", sphere_regular, (16, 64) if quick else (16, 64, 256)),
        ("sphere, hull of random points", sphere_irregular, (500, 8000) if quick else (500, 8000, 128000)),
        ("torus, grid", lambda n: torus(n, 0.0), (24, 96) if quick else (24, 96, 384)),
        ("torus, jittered grid", lambda n: torus(n, 0.25), (24, 96) if quick else (24, 96, 384)),
    ]
    header = ["mesh", "triangles"] + [f"ours {w}" for w in WEIGHTINGS] + ["VTK"] + [f"pymeshlab {w}" for w in WEIGHTINGS]
    rows = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for label, build, sizes in cases:
        for size in sizes:
            mesh, exact = build(size)
            cells = [
                error_degrees(filters.normals(mesh, 180, w).point_data["Normals"], exact[: mesh.n_points]) for w in WEIGHTINGS
            ]
            cells.append(error_degrees(vtk_normals(mesh, 180).point_data["Normals"], exact))
            cells += [error_degrees(pymeshlab_normals(mesh, w), exact) for w in WEIGHTINGS]
            text = [f"{e.mean():.4f} / {e.max():.3f}" for e in cells]
            rows.append(f"| {label} | {mesh.n_cells:,} | " + " | ".join(text) + " |")
    return rows


def speed_mesh(key: str) -> tuple[pv.PolyData, np.ndarray | None]:
    """The speed meshes by name: ``sphere:RESOLUTION`` or ``nut`` (subdivided, creased)."""
    if key == "nut":
        nut = pv.read(os.path.join(os.path.dirname(pv.__file__), "examples", "nut.ply"))
        return nut.subdivide(5, "linear"), None
    return sphere_regular(int(key.split(":")[1]))


def speed_methods(mesh: pv.PolyData) -> dict[str, object]:
    methods = {"VTK vtkPolyDataNormals": lambda: vtk_normals(mesh, 30)}
    methods.update({f"ours {w}": (lambda w=w: filters.normals(mesh, 30, w)) for w in WEIGHTINGS})
    return methods


def peak_in_fresh_process(key: str, name: str) -> float:
    """Peak memory of one call in a fresh process, so no method reuses another's freed pages."""
    child = subprocess.run([sys.executable, __file__, "--peak", key, name], capture_output=True, text=True, check=True)
    return float(child.stdout.strip())


def speed(quick: bool) -> list[str]:
    sizes = [("sphere:224", 15)] if quick else [("sphere:224", 15), ("sphere:708", 7), ("sphere:1415", 3), ("nut", 7)]
    rows = [
        "| mesh | triangles | method | median ms | min ms | × VTK | peak MiB | mean / max error ° |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for key, repeats in sizes:
        mesh, exact = speed_mesh(key)
        methods = speed_methods(mesh)
        times = {name: [] for name in methods}
        errors = {}
        for name, method in methods.items():  # warm-up and accuracy
            out = method()
            if exact is not None:
                e = error_degrees(out.point_data["Normals"], exact[: out.n_points])
                errors[name] = f"{e.mean():.5f} / {e.max():.4f}"
            del out
        for _ in range(repeats):  # interleaved, so drifts in the machine hit every method alike
            for name, method in methods.items():
                start = time.perf_counter()
                out = method()
                times[name].append(time.perf_counter() - start)
                del out
        reference = statistics.median(times["VTK vtkPolyDataNormals"])
        label = "nut.ply subdivided 5× (creased)" if key == "nut" else f"UV sphere {key.split(':')[1]}"
        for name in methods:
            median = statistics.median(times[name])
            rows.append(
                f"| {label} | {mesh.n_cells:,} | {name} | {median * 1e3:.0f} | {min(times[name]) * 1e3:.0f} | "
                f"{median / reference:.2f} | {peak_in_fresh_process(key, name):.0f} | {errors.get(name, '–')} |"
            )
    return rows


def machine() -> list[str]:
    model = next((line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name")), "?")
    date = subprocess.run(["date"], capture_output=True, text=True).stdout.strip()
    return [
        f"- Machine: `nproc` = {os.cpu_count()}, {model}; Python {platform.python_version()}, NumPy {np.__version__}, "
        f"VTK {vtk.vtkVersion.GetVTKVersion()}, PyVista {pv.__version__}, pymeshlab {metadata.version('pymeshlab')}",
        f"- Date: {date}",
    ]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small sizes only")
    parser.add_argument("--peak", nargs=2, metavar=("MESH", "METHOD"), help="print one call's peak MiB (internal)")
    args = parser.parse_args()
    if args.peak:
        key, name = args.peak
        method = speed_methods(speed_mesh(key)[0])[name]
        print(peak_rss_during(method)[1])
        return
    quick = args.quick
    lines = ["## Vertex normals", "", *machine(), ""]
    lines += ["### Time and peak memory (crease angle 30°, same run, interleaved)", "", *speed(quick), ""]
    lines += ["### Angular error against analytic normals, mean / max degrees (crease angle 180°)", "", *accuracy(quick)]
    print("\n".join(lines))


if __name__ == "__main__":
    main()
