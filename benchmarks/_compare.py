"""What the side-by-side benchmarks share: alternating two contenders and reporting the ratio.

Every benchmark runs contender A (shadepipe) and B (the PyVista/VTK way of doing the same
job) in turns, A B, B A, A B, … in one run, so that load on this shared machine falls on both
alike, and so does going first in a round (measured: a steady frame drawn first in its round
took 8–15 % longer than the same frame drawn second); it reports each side's median, the
ratio of the medians and the spread of the per-round ratios (min–max and the middle half).
"""
from __future__ import annotations

import argparse
import os
import platform
import statistics
import subprocess
import sys
import time
from datetime import datetime, timezone
from pathlib import Path
from typing import Callable

ROOT = Path(__file__).resolve().parents[1]


def parser(doc: str) -> argparse.ArgumentParser:
    """Arguments every benchmark takes: ``--root`` (the shadepipe tree to measure) and ``--rounds``."""
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("--root", type=Path, default=ROOT, help="shadepipe source tree to measure (default: this one)")
    ap.add_argument("--rounds", type=int, default=10, help="rounds of both contenders (an odd count gets one more)")
    return ap


def use_tree(root: Path) -> None:
    """Import ``pipeline`` and ``filters`` from ``root`` (not from whatever is installed)."""
    sys.path.insert(0, str(Path(root).resolve()))
    os.environ["PYTHONPATH"] = os.pathsep.join([str(Path(root).resolve())] + [p for p in [os.environ.get("PYTHONPATH")] if p])


def run_process(cmd: list[str], cwd: Path | None = None) -> dict:
    """Run ``cmd`` to the end; its wall time (s) and peak resident memory (MiB), from ``wait4``."""
    env = dict(os.environ, VTK_DEFAULT_OPENGL_WINDOW="vtkEGLRenderWindow")
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    err = proc.stderr.read().decode()
    proc.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        raise RuntimeError(f"{' '.join(map(str, cmd))} failed:\n{err}")
    return {"s": wall, "MiB": usage.ru_maxrss / 1024, "stderr": err}


def alternate(a: Callable[[], dict | float], b: Callable[[], dict | float], rounds: int, warmup: int = 1) -> tuple[list, list]:
    """Call ``a`` and ``b`` in turns, ``rounds`` times (after ``warmup`` discarded rounds), each
    first in half the counted rounds (an odd ``rounds`` gets one more); their results."""
    ra, rb = [], []
    for i in range(warmup + rounds + rounds % 2):
        if (i - warmup) % 2:
            y = b()
            x = a()
        else:
            x, y = a(), b()
        if i >= warmup:
            ra.append(x if isinstance(x, dict) else {"s": x})
            rb.append(y if isinstance(y, dict) else {"s": y})
    return ra, rb


def summary(ra: list[dict], rb: list[dict], key: str = "s") -> dict:
    """Medians of both sides, the ratio of the medians, and the spread of the per-round ratios."""
    xa, xb = [r[key] for r in ra], [r[key] for r in rb]
    ratios = sorted(x / y for x, y in zip(xa, xb))
    q = statistics.quantiles(ratios, n=4) if len(ratios) > 1 else [ratios[0]] * 3
    return {"a": statistics.median(xa), "b": statistics.median(xb), "ratio": statistics.median(xa) / statistics.median(xb),
            "min": ratios[0], "q1": q[0], "q3": q[2], "max": ratios[-1], "n": len(ratios)}


def line(label: str, s: dict, unit: str = "s", scale: float = 1.0) -> str:
    """One Markdown table row: label | A | B | ratio | middle half | min–max | rounds."""
    return (f"| {label} | {s['a'] * scale:.3g} {unit} | {s['b'] * scale:.3g} {unit} | {s['ratio']:.2f} | "
            f"{s['q1']:.2f}–{s['q3']:.2f} | {s['min']:.2f}–{s['max']:.2f} | {s['n']} |")


HEADER = "| case | shadepipe | peer | ratio of medians | middle half of ratios | min–max | rounds |\n|---|---:|---:|---:|---:|---:|---:|"


def machine() -> str:
    """Where and when: cores, CPU, Python, VTK, PyVista, date (UTC)."""
    import pyvista as pv
    from vtkmodules.vtkCommonCore import vtkVersion

    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.processor())
    load = os.getloadavg()[0]
    return (f"{os.cpu_count()} cores ({cpu}), Python {platform.python_version()}, VTK {vtkVersion.GetVTKVersion()}, "
            f"PyVista {pv.__version__}, {datetime.now(timezone.utc):%Y-%m-%d %H:%M} UTC, load {load:.1f}")


def orbit_frame_time(pl, frames: int, clock: Callable[[], float] = time.perf_counter) -> float:
    """Median time of ``frames`` redraws of plotter ``pl``, the camera orbiting a little before
    each (so that each really redraws), by ``clock``."""
    times = []
    for _ in range(frames):
        pl.camera.Azimuth(360.0 / frames / 3)
        t = clock()
        pl.ren_win.Render()
        pl.ren_win.WaitForCompletion()
        times.append(clock() - t)
    return statistics.median(times)


def vtk_peer(mesh, size: tuple[int, int], case: str):
    """VTK's own Phong on ``mesh`` (k_s 0.5, p 32, tan), seen from (0, 0, 4): lit by one scene
    light from (1, 1, 1) for ``phong``, by VTK's light kit for ``kit``; multisampling off."""
    import pyvista as pv
    from vtkmodules.vtkRenderingCore import vtkLight

    peer = pv.Plotter(off_screen=True, window_size=size, lighting="light_kit" if case == "kit" else None)
    peer.ren_win.SetMultiSamples(0)
    peer.set_background("black")
    peer.add_mesh(mesh, color="tan", smooth_shading=True, specular=0.5, specular_power=32)
    if case == "phong":
        light = vtkLight()
        light.SetLightTypeToSceneLight()
        light.SetPositional(False)
        light.SetPosition(1, 1, 1)
        light.SetFocalPoint(0, 0, 0)
        peer.renderer.AddLight(light)
    peer.camera_position = [(0, 0, 4), (0, 0, 0), (0, 1, 0)]
    peer.render()
    return peer
