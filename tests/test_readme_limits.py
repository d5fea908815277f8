"""The limits README.md and docs/README.md state by hand are the code's: each sentence that
states one is matched here and its numbers compared with the constant that enforces it, found
by name wherever it is defined in pipeline/ or filters/. And every "at most N" / "at least N"
the two pages state is one of them, so a new limit cannot be written without its check."""
from __future__ import annotations

import ast
import importlib
import re
from functools import cache

import pytest

from tests.conftest import ROOT, run_cli

SUPERSCRIPTS = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹", "0123456789")


@cache
def definitions() -> dict[str, list[str]]:
    """Each module-level name of pipeline/ and filters/, with the modules that assign it."""
    found: dict[str, list[str]] = {}
    for path in sorted([*(ROOT / "pipeline").rglob("*.py"), *(ROOT / "filters").rglob("*.py")]):
        module = ".".join(path.relative_to(ROOT).with_suffix("").parts)
        for node in ast.parse(path.read_text()).body:
            targets = node.targets if isinstance(node, ast.Assign) else [node.target] if isinstance(node, ast.AnnAssign) else []
            for name in {n.id for t in targets for n in ast.walk(t) if isinstance(n, ast.Name)}:
                found.setdefault(name, []).append(module)
    return found


def constant(name: str):
    """The value of the module-level constant ``name``, from the one module that defines it."""
    modules = definitions().get(name, [])
    assert len(modules) == 1, f"{name} is defined in {modules or 'no module'}"
    return getattr(importlib.import_module(modules[0]), name)


def schema_bound(definition: str, field: str, bound: str) -> float:
    from pipeline.config.schema import json_schema

    return json_schema()["$defs"][definition]["properties"][field][bound]


@cache
def compare_resolutions() -> tuple[int, int]:
    """How many ``compare --resolutions`` values the command takes, and the largest: its own message."""
    message = run_cli("compare", "scene.yaml", "--resolutions", "1").stderr
    most, largest = re.search(r"at most (\d+) resolutions 3\.\.(\d+)", message).groups()
    return int(most), int(largest)


#: (page, the sentence that states the limit, its numbers as groups, the code's values).
LIMITS = [
    ("README.md", r"N equal bands over (\d+)–(\d+) nm, (\d+) ≤ N ≤ (\d+)",
     lambda: (*constant("VISIBLE"), *constant("BAND_RANGE"))),
    ("README.md", r"a scene with spectra at (\d+) bands", lambda: (constant("BAND_LADDER")[-1],)),
    ("README.md", r"a mesh file's faces halved down to (\d+)", lambda: (constant("FEWEST_FACES"),)),
    ("README.md", r"for scenes with spectra RGB and (\d+)…(\d+) bands",
     lambda: (constant("BAND_LADDER")[1], constant("BAND_LADDER")[-1])),
    ("README.md", r"a pipeline file is at most (\d+) MiB", lambda: (constant("MAX_PIPELINE_FILE_BYTES") / 2**20,)),
    ("README.md", r"YAML may nest at most (\d+) levels and its aliases expand to at most ([\d,]+) values",
     lambda: (constant("MAX_DEPTH"), constant("MAX_EXPANDED_VALUES"))),
    ("README.md", r"the radius in decades, (\d+) below the peak", lambda: (constant("LOG_DECADES"),)),
    ("README.md", r"a scene has at most (\d+) lights and ([\d,]+) objects",
     lambda: (constant("MAX_LIGHTS"), constant("MAX_OBJECTS"))),
    ("README.md", r"a sweep at most ([\d,]+) variants", lambda: (constant("MAX_VARIANTS"),)),
    ("README.md", r"`compare --resolutions` at most (\d+) values of at most (\d+)",
     lambda: (compare_resolutions()[0], constant("MAX_COMPARE_RESOLUTION"))),
    ("README.md", r"at most `--timeout` seconds \(default (\d+)\)", lambda: (constant("SCENE_TIMEOUT_S"),)),
    ("README.md", r"a scene's estimated work at most (\d+) s", lambda: (constant("MAX_SCENE_SECONDS"),)),
    ("README.md", r"`Scene.render\(size\)` takes `\(width, height\)`, each 1\.\.(\d+)", lambda: (constant("MAX_PIXELS"),)),
    ("docs/README.md", r"a blackbody of luminance 1, (\d+)–(\d+) K\)", lambda: constant("TEMPERATURE_RANGE")),
    ("docs/README.md", r"zero beyond them, (\d+)–(\d+) nm\)", lambda: constant("RANGE_LIMITS")),
    ("docs/README.md", r"\(default (\d+)–(\d+); (\d+) <= lo < hi <= (\d+)\)",
     lambda: (*constant("VISIBLE"), *constant("RANGE_LIMITS"))),
    ("docs/README.md", r"below (\d+) % of D65's", lambda: (constant("DARK_EFFICACY") * 100,)),
    ("docs/README.md", r"> 1` anywhere in (\d+)–(\d+) nm", lambda: constant("RANGE_LIMITS")),
    ("docs/README.md", r"at most (\d+) texels a side", lambda: (constant("MAX_IMAGE_SIDE"),)),
    ("README.md", r"a JPEG at most (\d+) scans and (\d+) segments",
     lambda: (constant("MAX_JPEG_SCANS"), constant("MAX_JPEG_SEGMENTS"))),
    ("docs/README.md", r"a PNG has at most (\d+) chunks", lambda: (constant("MAX_PNG_CHUNKS"),)),
    ("docs/README.md", r"a JPEG has at most (\d+) scans \(each one more pass of the decoder over the image\) and (\d+) segments",
     lambda: (constant("MAX_JPEG_SCANS"), constant("MAX_JPEG_SEGMENTS"))),
    ("docs/README.md", r"needs (\d+) bytes a texel of memory to shade, besides (\d+) MiB for the GL context",
     lambda: (constant("BYTES_PER_TEXEL"), constant("GL_RESERVE") / 2**20)),
    ("docs/README.md", r"\((\d+) texels a square;", lambda: (constant("CHECKER_TEXELS"),)),
    ("docs/README.md", r"against the exact texture \((\d+) samples a pixel\)", lambda: (constant("SUPERSAMPLE") ** 2,)),
    ("docs/README.md", r"face count halved down to (\d+)", lambda: (constant("FEWEST_FACES"),)),
    ("docs/README.md", r"RGB and band counts (\d+)…(\d+)", lambda: (constant("BAND_LADDER")[1], constant("BAND_LADDER")[-1])),
    ("docs/README.md", r"G-buffers, (\d+) bands\)", lambda: (constant("BAND_LADDER")[-1],)),
    ("docs/README.md", r"at most (\d+) lights and (\d+) objects in a scene",
     lambda: (constant("MAX_LIGHTS"), constant("MAX_OBJECTS"))),
    ("docs/README.md", r"`resolution` at most (\d+) \(8 million triangles\), a torus's (\d+)",
     lambda: (constant("MAX_SURFACE_RESOLUTION"), constant("MAX_TORUS_RESOLUTION"))),
    ("docs/README.md", r"`smooth` at most (10[⁰¹²³⁴⁵⁶⁷⁸⁹]+) point-iterations", lambda: (constant("MAX_WORK"),)),
    ("docs/README.md", r"a `pass_band` of at least ([\d.e-]+)", lambda: (schema_bound("SmoothParams", "pass_band", "minimum"),)),
    ("docs/README.md", r"`decimate` at most (\d+) s of estimated work \(([\d.e-]+) s per face it reads plus ([\d.e-]+) s per "
     r"face it removes\), and a target it cannot come within ([\d.]+) times of",
     lambda: (constant("MAX_SECONDS"), constant("SECONDS_PER_FACE"), constant("SECONDS_PER_REMOVED"), constant("SLACK"))),
    ("docs/README.md", r"at most (\d+) s of estimated work: ([\d.e-]+) s per triangle drawn, ([\d.]+) s per object, smooth's "
     r"([\d.e-]+) s per point-iteration",
     lambda: (constant("MAX_SCENE_SECONDS"), constant("SECONDS_PER_TRIANGLE"), constant("SECONDS_PER_OBJECT"),
              constant("SECONDS_PER_POINT_ITERATION"))),
    ("docs/README.md", r"and at most (\d+) block files in all", lambda: (constant("MAX_BLOCKS"),)),
    ("docs/README.md", r"A mesh smaller than ([\d.e-]+) across", lambda: (constant("MIN_EXTENT"),)),
    ("docs/README.md", r"a compressed file may expand at most (\d+) times", lambda: (constant("MAX_COMPRESSION_RATIO"),)),
    ("docs/README.md", r"Lagrange and Bezier cells of orders (\d+) to (\d+)", lambda: (1, constant("MAX_ORDER"))),
    ("docs/README.md", r"nested at most (\d+) deep, with block indices up to (\d+)",
     lambda: (constant("MAX_BLOCK_DEPTH"), constant("MAX_BLOCK_INDEX"))),
    ("docs/README.md", r"with a time limit \((\d+) s plus (\d+) s per (\d+) MB\)",
     lambda: (constant("TIME_BASE_S"), constant("TIME_PER_BYTE_S") * 10e6, 10)),
]


def page(name: str) -> str:
    """A page's text with its line breaks and runs of spaces as single spaces."""
    return " ".join((ROOT / name).read_text().split())


def number(text: str) -> float:
    """A number as the pages write it: ``3,000``, ``10⁹``, ``1e-12``."""
    if re.fullmatch(r"10[⁰¹²³⁴⁵⁶⁷⁸⁹]+", text):
        return 10.0 ** int(text[2:].translate(SUPERSCRIPTS))
    return float(text.replace(",", ""))


@pytest.mark.parametrize("name, sentence, values", LIMITS, ids=[f"{p}: {s[:40]}" for p, s, _ in LIMITS])
def test_a_stated_limit_is_the_codes(name, sentence, values):
    found = re.findall(sentence, page(name))
    assert found, f"{name} no longer says {sentence!r}: say the limit again, and update this test"
    expected = tuple(values())
    for stated in found:
        stated = tuple(map(number, stated if isinstance(stated, tuple) else (stated,)))
        assert stated == pytest.approx(expected, rel=1e-12), f"{name} says {stated}, the code {expected}: {sentence!r}"


@pytest.mark.parametrize("name", ["README.md", "docs/README.md"])
def test_every_at_most_on_the_page_is_checked(name):
    text = page(name)
    checked = [m.span() for n, sentence, _ in LIMITS if n == name for m in re.finditer(sentence, text)]
    unchecked = [text[max(m.start() - 40, 0): m.end() + 20] for m in re.finditer(r"\bat (?:most|least) [\d,.]+", text)
                 if not any(lo <= m.start() < hi for lo, hi in checked)]
    assert not unchecked, f"{name} states limits tests/test_readme_limits.py does not check:\n" + "\n".join(unchecked)
