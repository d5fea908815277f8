"""A new user's first hour, as CI runs it: every verb on the examples, with the ``shadepipe``
of a fresh virtual environment that holds the runtime dependencies only (README's install, no
test extras). Run with that environment's Python; fails on a non-zero exit, a traceback, or
any output on stderr; then a PyVista script using each habit docs/python.md describes
(.ci/pyvista_habits.py).

    python .ci/first_hour.py          # from the environment: VENV/bin/python .ci/first_hour.py
"""
from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = sorted((ROOT / "configs").glob("*.yaml"))
SHADEPIPE = str(Path(sys.executable).with_name("shadepipe"))


def commands(out: Path) -> list[list[str]]:
    """Every verb, on every example where it takes one file; the quick look and init on a shipped data file."""
    first = [c for c in CONFIGS if c.stem in ("lambert_sphere", "bunny", "colorchecker", "gooch_nut")]
    runs = [["schema"]]
    runs += [["validate", str(c)] for c in CONFIGS]
    runs += [["render", str(c), "-o", str(out / f"{c.stem}.png")] for c in CONFIGS]
    runs += [["compare", str(c), "-o", str(out / "compare" / c.stem)] for c in first]
    runs += [["compare", str(ROOT / "configs" / "lambert_sphere.yaml"), "--interpolations", "flat,phong",
              "--resolutions", "8,32", "-o", str(out / "compare" / "sweep")]]
    runs += [["tune", str(ROOT / "configs" / "lambert_sphere.yaml"), "--max-error", "2", "-o", str(out / "tuned.yaml"),
              "--report", str(out / "tune")]]
    runs += [["batch", *map(str, CONFIGS), "-o", str(out / "batch"), "--jobs", "2"]]
    runs += [["sweep", str(ROOT / "configs" / "specular_exponents.yaml"), "--set", "objects[0].material.shininess=4,64",
              "-o", str(out / "sweep")]]
    runs += [["lobe", str(ROOT / "configs" / name), "-o", str(out / f"lobe_{Path(name).stem}.png"), "--csv",
              str(out / f"lobe_{Path(name).stem}.csv")] for name in ("metal_vs_plastic.yaml", "measured_vs_analytic.yaml")]
    hexbeam = hexbeam_file()
    runs += [["render", hexbeam, "-o", str(out / "quick_look.png")],
             ["render", hexbeam, "--scalars", "sample_point_scalars", "--view", "xy", "-o", str(out / "quick_scalars.png")],
             ["init", hexbeam, "-o", str(out / "hexbeam.yaml"), "--scalars", "sample_cell_scalars"],
             ["render", str(out / "hexbeam.yaml"), "-o", str(out / "hexbeam_init.png")]]
    return runs


def hexbeam_file() -> str:
    """A data file PyVista ships (an unstructured grid with point and cell arrays)."""
    import pyvista.examples

    return str(Path(pyvista.examples.__file__).with_name("hexbeam.vtk"))


#: The images the quick look and the rendered init file must leave (a zero exit alone could hide none written).
QUICK_LOOK_IMAGES = ("quick_look.png", "quick_scalars.png", "hexbeam_init.png")


def is_png(path: Path) -> bool:
    return path.is_file() and path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def main() -> int:
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        for args in commands(out):
            start = time.perf_counter()
            result = subprocess.run([SHADEPIPE, *args], capture_output=True, text=True, cwd=tmp, timeout=900)
            bad = result.returncode != 0 or result.stderr or "Traceback" in result.stdout
            failures += bool(bad)
            shown = " ".join(Path(a).name if "/" in a else a for a in args)
            print(f"{'FAIL' if bad else 'ok  '} {time.perf_counter() - start:6.1f} s  shadepipe {shown}")
            if bad:
                print(f"    exit {result.returncode}\n    stdout: {result.stdout[-2000:]}\n    stderr: {result.stderr[-2000:]}")
        habits = subprocess.run([sys.executable, str(ROOT / ".ci" / "pyvista_habits.py")], capture_output=True, text=True,
                                cwd=tmp, timeout=900)
        print(habits.stdout, end="")
        if habits.returncode != 0 or habits.stderr:
            failures += 1
            print(f"FAIL the PyVista habits script: exit {habits.returncode}\n    stderr: {habits.stderr[-2000:]}")
        missing = [name for name in QUICK_LOOK_IMAGES if not is_png(out / name)]
        if missing:
            print(f"FAIL quick look images missing or not PNGs: {', '.join(missing)}")
    print(f"first hour: {len(commands(Path('.'))) - failures} commands clean, {failures} not")
    return 1 if failures or missing else 0


if __name__ == "__main__":
    sys.exit(main())
