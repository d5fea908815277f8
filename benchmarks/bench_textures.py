"""Texture images: what a 4096² texture costs to render through the command (peak resident
memory, peak address space, wall time), under a 3 GiB address-space cap, and how long the
decoder may work on a hostile JPEG (``validate`` of a 4096² progressive JPEG with the most scans
accepted, and with thousands).

Run: ``python3 benchmarks/bench_textures.py [TREE]`` (TREE: the checkout to measure, default this
one; the numbers go to RESULTS.md, "Texture images").
"""
from __future__ import annotations

import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from PIL import Image

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests._hostile_images import many_scans_jpeg  # noqa: E402

CAP = 3 * 2**30
# Prints the process's peak address space and resident memory (VmPeak, VmHWM) on exit, then runs the command.
PEAK = ("import atexit, runpy, sys\n"
        "atexit.register(lambda: sys.stderr.write(''.join(l for l in open('/proc/self/status') if l.startswith(('VmPeak', 'VmHWM')))))\n"
        "sys.argv = ['shadepipe', *sys.argv[1:]]\nrunpy.run_module('pipeline.cli', run_name='__main__')\n")
SCENE = ("render: {{size: [64, 48]}}\nobjects:\n  - source: {{primitive: plane, resolution: 1}}\n"
         "    material: {{model: lambert, texture: {texture}}}\n")


def run(tree: Path, folder: Path, *args: str) -> tuple[int, float, float, float, str]:
    """(exit status, wall s, peak RSS MiB, peak address space MiB, stderr's last line) of one command."""
    def cap():
        resource.setrlimit(resource.RLIMIT_AS, (CAP, CAP))

    start = time.monotonic()
    result = subprocess.run([sys.executable, "-c", PEAK, *args], capture_output=True, text=True, cwd=folder,
                            preexec_fn=cap, env={**os.environ, "PYTHONPATH": str(tree)})
    wall = time.monotonic() - start
    lines = result.stderr.strip().splitlines()

    def status(key: str) -> float:
        return next((float(l.split()[1]) / 1024 for l in lines if l.startswith(key)), float("nan"))

    last = next((l for l in reversed(lines) if not l.startswith(("VmPeak", "VmHWM"))), "")
    return result.returncode, wall, status("VmHWM"), status("VmPeak"), last[-120:]


def main() -> None:
    tree = Path(sys.argv[1]).resolve() if len(sys.argv) > 1 else ROOT
    texels = np.random.default_rng(0).integers(0, 256, (4096, 4096, 3), dtype=np.uint8)
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        Image.fromarray(texels).save(folder / "big.png", compress_level=1)
        Image.fromarray(texels).save(folder / "big.jpg", quality=90)
        Image.fromarray(texels[:64, :64]).save(folder / "small.png")
        (folder / "scans100.jpg").write_bytes(many_scans_jpeg(4096, 90))
        (folder / "scans3000.jpg").write_bytes(many_scans_jpeg(4096, 3000))
        textures = {"64² PNG (baseline)": "{file: small.png}", "4096² PNG": "{file: big.png}",
                    "4096² JPEG": "{file: big.jpg}", "checker 64×64 squares (4096²)": "{checker: {squares: [64, 64]}}"}
        print("| texture (mipmap) | exit | wall s | peak RSS MiB | peak address space MiB |\n|---|---|---|---|---|")
        for i, (name, texture) in enumerate(textures.items()):
            (folder / f"s{i}.yaml").write_text(SCENE.format(texture=texture))
            code, wall, rss, peak, _ = run(tree, folder, "render", f"s{i}.yaml", "-o", f"o{i}.png")
            print(f"| {name} | {code} | {wall:.1f} | {rss:.0f} | {peak:.0f} |")
        print("\n| `validate` of | bytes | exit | wall s | message |\n|---|---|---|---|---|")
        for name in ("scans100.jpg", "scans3000.jpg"):
            (folder / f"{name}.yaml").write_text(SCENE.format(texture=f"{{file: {name}}}"))
            code, wall, _, _, last = run(tree, folder, "validate", f"{name}.yaml")
            print(f"| {name} | {(folder / name).stat().st_size} | {code} | {wall:.1f} | {last.split(': ', 2)[-1]} |")


if __name__ == "__main__":
    main()
