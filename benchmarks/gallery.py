"""Contact sheet of the example scenes for README.md: every configs/*.yaml, labelled with its file name.

    python3 benchmarks/gallery.py [-o benchmarks/gallery.png] [--columns 5] [--tile 184]

Each scene is shown ``--tile`` pixels wide (its own aspect ratio), centred in a tile on
a light grey sheet, its pipeline file's name beneath it.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from PIL import Image, ImageDraw, ImageFont

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import pipeline  # noqa: E402  (before VTK: chooses the off-screen window)

LABEL_HEIGHT, PAD, SHEET = 18, 6, (236, 236, 240)


def render_tile(config: Path, width: int, height: int) -> Image.Image:
    scene = pipeline.load(config)
    w, h = scene.config.render.size
    scale = min(width / w, height / h)
    size = (max(1, round(w * scale)), max(1, round(h * scale)))
    # rendered at twice the size and scaled down: scalar-bar labels (fixed in pixels) stay legible
    image = Image.fromarray(scene.render((2 * size[0], 2 * size[1]))[..., :3]).resize(size, Image.Resampling.LANCZOS)
    tile = Image.new("RGB", (width, height), SHEET)
    tile.paste(image, ((width - size[0]) // 2, (height - size[1]) // 2))
    return tile


def contact_sheet(configs: list[Path], columns: int, tile: int) -> Image.Image:
    height = tile * 2 // 3
    rows = -(-len(configs) // columns)
    cell_w, cell_h = tile + PAD, height + LABEL_HEIGHT + PAD
    sheet = Image.new("RGB", (columns * cell_w + PAD, rows * cell_h + PAD), SHEET)
    draw = ImageDraw.Draw(sheet)
    font = ImageFont.load_default(size=12)
    for k, config in enumerate(configs):
        x, y = PAD + (k % columns) * cell_w, PAD + (k // columns) * cell_h
        sheet.paste(render_tile(config, tile, height), (x, y))
        label = f"configs/{config.name}"
        text_w = draw.textlength(label, font=font)
        draw.text((x + (tile - text_w) / 2, y + height + 3), label, fill=(40, 40, 48), font=font)
    return sheet


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", type=Path, default=ROOT / "benchmarks" / "gallery.png")
    parser.add_argument("--columns", type=int, default=5)
    parser.add_argument("--tile", type=int, default=184, help="tile width in pixels (the README keeps the sheet under 300 KB)")
    args = parser.parse_args()
    configs = sorted((ROOT / "configs").glob("*.yaml"))
    sheet = contact_sheet(configs, args.columns, args.tile)
    sheet.save(args.output, optimize=True)
    print(f"{args.output}: {len(configs)} scenes, {sheet.size[0]}x{sheet.size[1]}, {args.output.stat().st_size // 1024} KB")


if __name__ == "__main__":
    main()
