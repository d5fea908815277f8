"""Argument types more than one verb takes."""
from __future__ import annotations

import argparse
import re


def size(text: str) -> tuple[int, int]:
    """``--size WIDTHxHEIGHT`` in pixels (render, batch, sweep)."""
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not m or not (0 < int(m[1]) <= 16384 and 0 < int(m[2]) <= 16384):
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT in pixels (1..16384), e.g. 640x480; got {text!r}")
    return int(m[1]), int(m[2])


def add_force(p: argparse.ArgumentParser) -> None:
    """``--force``, which every verb that writes files takes."""
    p.add_argument("--force", action="store_true",
                   help="replace existing regular output files that shadepipe did not write (never an input, a link to "
                   "one, or a special file)")


def number(text: str) -> float:
    """``text`` as a float; NaN when it is none, so that every range check refuses it."""
    try:
        return float(text)
    except ValueError:
        return float("nan")
