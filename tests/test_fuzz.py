"""Property: whatever a pipeline file or mesh file holds, ``shadepipe render`` ends in exit 0
with a whole image, lit wherever the float64 reference is lit, or in exit 2 with located lines;
never a traceback, a crash, a hang, a runaway allocation or a partial file. And
whatever the command line and its output paths, run in a scratch folder of inputs,
links to them, FIFOs and other files: exit 0 or 2, and nothing there but a PNG is replaced.

Each example runs the real command in a subprocess, with a timeout and an address-space cap.
The example budget is fixed (10 of each kind besides the fixed examples: about 70 s in all, 2 s a subprocess; more with
``SHADEPIPE_FUZZ_EXAMPLES=N``) and the examples derandomised, so CI time and results are stable.
"""
from __future__ import annotations

import copy
import os
import re
import resource
import subprocess
import sys
import tempfile
from datetime import timedelta
from pathlib import Path

import numpy as np
import pytest
import pyvista as pv
import yaml
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

import pipeline
from pipeline.files.png import read_png
from pipeline.reference import render_reference
from tests.conftest import cli_env, interior

#: Per example: a render of a 48x36 frame takes about 1 s; a hang is anything far beyond.
TIMEOUT_S = 60
#: Address space per example: VTK, llvmpipe and Python need about 1 GiB for small frames.
MEMORY_CAP = 2 * 2**30
FUZZ = settings(
    max_examples=int(os.environ.get("SHADEPIPE_FUZZ_EXAMPLES", 10)),
    deadline=timedelta(seconds=TIMEOUT_S + 30),  # the subprocess timeout fails first
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
SIZE = (48, 36)


def _cap_memory() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP, MEMORY_CAP))


def run_render(folder: Path, scene: Path) -> subprocess.CompletedProcess:
    try:
        return subprocess.run(
            [sys.executable, "-m", "pipeline.cli", "render", str(scene), "-o", str(folder / "out.png")],
            capture_output=True, text=True, timeout=TIMEOUT_S, preexec_fn=_cap_memory, env=cli_env(), cwd=folder,
        )
    except subprocess.TimeoutExpired:
        pytest.fail(f"hung past {TIMEOUT_S} s on:\n{scene.read_text(errors='replace')[:2000]}")


def check_outcome(folder: Path, scene: Path, written: set[str], result: subprocess.CompletedProcess) -> np.ndarray | None:
    """The property; returns the image of a successful render."""
    context = f"\nstdout: {result.stdout[-2000:]}\nstderr: {result.stderr[-2000:]}\nfile:\n{scene.read_text(errors='replace')[:2000]}"
    assert result.returncode in (0, 2), f"exit {result.returncode}" + context
    assert "Traceback" not in result.stderr, context
    left = {p.name for p in folder.iterdir()} - written
    if result.returncode == 2:
        lines = result.stderr.splitlines()
        assert lines, context
        located = re.compile(rf"^{re.escape(str(scene))}(:\d+)?( .+?)?: \S")
        assert all(located.match(line) for line in lines), context
        assert left == set(), f"left {left}" + context  # no image, no temporary file
        return None
    assert result.stderr == "", context
    assert left == {"out.png"}, f"left {left}" + context
    image = read_png(folder / "out.png")
    assert image.shape[:2] in ((SIZE[1], SIZE[0]), tuple(reversed(_size_of(scene)))), context
    return image


def _size_of(scene: Path) -> tuple[int, int]:
    try:
        return tuple(pipeline.load(scene).config.render.size)
    except pipeline.PipelineError:
        return SIZE


# -- pipeline files -------------------------------------------------------------------------

BASE = {
    "render": {"size": list(SIZE), "background": "black"},
    "ambient": {"intensity": 0.1},
    "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
    "objects": [{"source": {"primitive": "sphere", "resolution": 24}, "material": {"model": "blinn_phong", "color": "tan"}}],
}
#: Fields a mutation may change, by path.
PATHS = [
    ("version",), ("render",), ("render", "size"), ("render", "size", 0), ("render", "samples"),
    ("render", "background"), ("render", "color_space"), ("camera",), ("camera", "position"),
    ("camera", "view_angle"), ("camera", "projection"), ("camera", "view_up"), ("ambient", "intensity"),
    ("ambient", "color"), ("lights",), ("lights", 0), ("lights", 0, "type"), ("lights", 0, "direction"),
    ("lights", 0, "intensity"), ("lights", 0, "color"), ("lights", 0, "position"), ("lights", 0, "falloff"),
    ("objects",), ("objects", 0), ("objects", 0, "source"), ("objects", 0, "source", "primitive"),
    ("objects", 0, "source", "radius"), ("objects", 0, "source", "size"), ("objects", 0, "source", "resolution"),
    ("objects", 0, "source", "direction"), ("objects", 0, "source", "file"), ("objects", 0, "transform", "scale"),
    ("objects", 0, "transform", "rotate"), ("objects", 0, "transform", "translate"), ("objects", 0, "material", "model"),
    ("objects", 0, "material", "shininess"), ("objects", 0, "material", "specular"), ("objects", 0, "material", "color"),
    ("objects", 0, "interpolation"), ("objects", 0, "two_sided"), ("objects", 0, "filters"),
    ("objects", 0, "edges"), ("objects", 0, "lights"), ("objects", 0, "name"), ("render", "spectral"),
    ("objects", 0, "material", "fluorescence"),
]
NUMBERS = st.one_of(
    st.integers(-(10**30), 10**30),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0, -1, 1, 3, 1e-300, 1e300, 5e-324, -5e-324, 1e308, 1.7e308, 1e15, 16385, 2**31, 2**63, 10**400]),
)
SCALARS = st.one_of(
    NUMBERS, st.booleans(), st.none(), st.text(max_size=12),
    st.sampled_from(["sphere", "cube", "plane", "cone", "torus", "lambert", "phong", "unlit", "gooch", "spot",
                     "point", "camera", "x" * 500, "red", "#ff8800", "\u00e9\u4e2d\U0001f600", "../../etc/passwd"]),
)
#: Sampled spectra as colours, a fluorescent dye and a spectral render's bands, any numbers in them.
SAMPLES = st.fixed_dictionaries({"wavelengths": st.lists(NUMBERS, max_size=4), "values": st.lists(NUMBERS, max_size=4)})
SPECTRA = st.one_of(
    st.dictionaries(st.sampled_from(["spectrum", "reflectance", "illuminant"]), SAMPLES, min_size=1, max_size=1),
    st.fixed_dictionaries({"absorption": SAMPLES, "emission": SAMPLES, "quantum_yield": NUMBERS}),
    st.fixed_dictionaries({"bands": NUMBERS}, optional={"range": st.lists(NUMBERS, max_size=3)}),
)
VALUES = st.one_of(
    SCALARS,
    SPECTRA,
    st.lists(NUMBERS, max_size=4),
    st.lists(SCALARS, max_size=3),
    st.dictionaries(st.sampled_from(["temperature", "type", "primitive", "model", "x", "file"]), SCALARS, max_size=2),
)
#: Valid variations, so that many examples render and their images are checked.
VALID = [
    (("objects", 0, "source"), {"primitive": "cube", "size": 1.5}),
    (("objects", 0, "source"), {"primitive": "plane"}),
    (("objects", 0, "material"), {"model": "lambert", "color": [0.2, 0.8, 0.3]}),
    (("objects", 0, "material"), {"model": "phong", "metal": True, "color": "gold"}),
    (("objects", 0, "interpolation"), "flat"),
    (("objects", 0, "interpolation"), "gouraud"),
    (("objects", 0, "two_sided"), True),
    (("lights", 0), {"type": "point", "position": [2, 2, 3], "falloff": "inverse"}),
    (("lights", 0), {"type": "spot", "position": [0, 0, 4], "direction": [0, 0, -1], "cone_angle": 40}),
    (("lights", 0, "direction"), [1e308, -1e308, -1e308]),
    (("lights", 0, "direction"), [5e-324, 0, -5e-324]),
    (("objects", 0, "transform"), {"scale": [1, 2, 0.5], "rotate": [30, 40, 50]}),
    (("camera",), {"projection": "parallel"}),
    (("render", "color_space"), "display"),
    (("render", "samples"), 4),
    (("lights", 0, "color"), {"spectrum": {"wavelengths": [380, 730], "values": [1e308, 1.7e308]}}),
    (("render", "spectral"), {"bands": 6}),
    (("objects", 0, "material"), {"model": "lambert", "color": "black", "fluorescence": {
        "absorption": {"wavelengths": [380, 420, 460], "values": [0, 0.8, 0]},
        "emission": {"wavelengths": [470, 500, 540, 570], "values": [0, 1.7e308, 1.7e308, 0]}, "quantum_yield": 0.9}}),
]


def _set(data, path, value):
    node = data
    for part in path[:-1]:
        if isinstance(node, dict):
            node = node.setdefault(part, {})
        elif isinstance(node, list) and isinstance(part, int) and part < len(node):
            node = node[part]
        else:
            return
    if isinstance(node, dict) or (isinstance(node, list) and isinstance(path[-1], int) and path[-1] < len(node)):
        node[path[-1]] = value


def _delete(data, path):
    node = data
    for part in path[:-1]:
        try:
            node = node[part]
        except (KeyError, IndexError, TypeError):
            return
    if isinstance(node, dict):
        node.pop(path[-1], None)
    elif isinstance(node, list) and isinstance(path[-1], int) and path[-1] < len(node):
        del node[path[-1]]


@st.composite
def pipeline_texts(draw) -> str:
    data = copy.deepcopy(BASE)
    for path, value in draw(st.lists(st.sampled_from(VALID), max_size=2)):
        _set(data, path, copy.deepcopy(value))
    for _ in range(draw(st.integers(0, 3))):
        kind = draw(st.sampled_from(["set", "set", "set", "delete", "unknown", "nest", "share"]))
        path = draw(st.sampled_from(PATHS))
        if kind == "set":
            _set(data, path, draw(VALUES))
        elif kind == "delete":
            _delete(data, path)
        elif kind == "unknown":
            _set(data, path[:-1] + (draw(st.text(min_size=1, max_size=8)),), draw(SCALARS))
        elif kind == "nest":
            value = draw(SCALARS)
            for _ in range(draw(st.integers(1, 300))):
                value = [value] if draw(st.booleans()) else {"a": value}
            _set(data, path, value)
        else:  # one value in two places: the YAML is written with an anchor and an alias
            shared = draw(st.lists(NUMBERS, min_size=3, max_size=3))
            _set(data, path, shared)
            _set(data, draw(st.sampled_from(PATHS)), shared)
    text = yaml.safe_dump(data, allow_unicode=True, width=10**6)
    ending = draw(st.sampled_from(["whole", "whole", "whole", "whole", "truncated", "garbage"]))
    if ending == "truncated":
        text = text[: draw(st.integers(0, len(text)))]
    elif ending == "garbage":
        text = draw(st.text(max_size=200))
    return text


#: The reported value cases, run every time: a lamp near 1e308 in a spectral render (a nan.0 shader
#: before) and a 5,000-digit integer (a traceback before).
HUGE_LAMP = ("render: {size: [40, 30], spectral: {bands: 6}}\nlights: [{type: directional, direction: [0, 0, -1], "
             "color: {spectrum: {wavelengths: [380, 730], values: [1.0e+308, 1.7e+308]}}}]\n"
             "objects: [{source: {primitive: sphere}}]\n")


@FUZZ
@example(text=HUGE_LAMP)
@example(text="objects: [{source: {primitive: sphere, radius: " + "9" * 5000 + "}}]\n")
@given(text=pipeline_texts())
def test_any_pipeline_file(text):
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        scene = folder / "scene.yaml"
        scene.write_text(text, encoding="utf-8")
        image = check_outcome(folder, scene, {"scene.yaml"}, run_render(folder, scene))
        if image is not None:
            _check_lit_where_the_reference_is(scene, image)


def _check_lit_where_the_reference_is(scene: Path, image: np.ndarray) -> None:
    """No black (NaN-driven) pixels inside an object where the float64 reference has light."""
    loaded = pipeline.load(scene)
    ref = render_reference(loaded)
    if ref.pixels.shape != image.shape:
        return
    lit = interior(ref.object_index >= 0, margin=2) & (ref.pixels.max(axis=2) >= 64)
    black = lit & (image.max(axis=2) == 0)
    assert not black.any(), f"{int(black.sum())} black pixels where the reference is lit:\n{scene.read_text()}"


# -- mesh files -----------------------------------------------------------------------------

FORMATS = [".ply", ".ply-binary", ".vtk", ".vtk-binary", ".vtp", ".stl", ".obj", ".off"]


def _mesh_bytes(kind: str, folder: Path) -> bytes:
    mesh = pv.Icosphere(nsub=1)
    suffix = kind.split("-")[0]
    path = folder / f"base{suffix}"
    if suffix == ".off":
        lines = ["OFF", f"{mesh.n_points} {mesh.n_cells} 0"] + [" ".join(f"{c:.6g}" for c in p) for p in mesh.points]
        path.write_text("\n".join(lines + ["3 " + " ".join(map(str, f)) for f in mesh.regular_faces]) + "\n")
    else:
        mesh.save(path, binary=kind.endswith("binary") or suffix in (".stl", ".vtp"))
    data = path.read_bytes()
    path.unlink()
    return data


@st.composite
def corruptions(draw):
    """How to spoil a good mesh file: (kind, arguments)."""
    return draw(st.one_of(
        st.tuples(st.just("none")),
        st.tuples(st.just("truncate"), st.floats(0, 1)),
        st.tuples(st.just("flip"), st.lists(st.tuples(st.floats(0, 1), st.integers(0, 255)), min_size=1, max_size=8)),
        st.tuples(st.just("lie"), st.integers(0, 20), st.sampled_from(["2000000000", "99999999999", "0", "-1", "3"])),
        st.tuples(st.just("garbage"), st.binary(max_size=300)),
    ))


def _spoil(data: bytes, corruption) -> bytes:
    kind = corruption[0]
    if kind == "truncate":
        return data[: int(corruption[1] * len(data))]
    if kind == "flip":
        out = bytearray(data)
        for where, byte in corruption[1]:
            out[min(int(where * len(out)), len(out) - 1)] = byte
        return bytes(out)
    if kind == "lie":  # replace one of the numbers in the header (the counts)
        head = data[:400]
        numbers = list(re.finditer(rb"\d+", head))
        if not numbers:
            return data
        m = numbers[corruption[1] % len(numbers)]
        return data[: m.start()] + corruption[2].encode() + data[m.end():]
    if kind == "garbage":
        return corruption[1]
    return data


@FUZZ
@given(kind=st.sampled_from(FORMATS), corruption=corruptions())
def test_any_mesh_file(kind, corruption):
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        name = "mesh" + kind.split("-")[0]
        (folder / name).write_bytes(_spoil(_mesh_bytes(kind, folder), corruption))
        scene = folder / "scene.yaml"
        scene.write_text(f"render: {{size: [{SIZE[0]}, {SIZE[1]}]}}\nobjects:\n  - source: {{file: {name}}}\n")
        image = check_outcome(folder, scene, {"scene.yaml", name}, run_render(folder, scene))
        if image is not None:  # every default shows the object: never one flat colour
            assert len(np.unique(image.reshape(-1, image.shape[-1]), axis=0)) > 1, f"a flat image from {kind}, {corruption!r}"


# -- command lines and output paths ---------------------------------------------------------

SMALL = f"render: {{size: [{SIZE[0] // 2}, {SIZE[1] // 2}]}}\nobjects:\n  - source: {{primitive: sphere, resolution: 8}}\n"
MESH_SCENE = f"render: {{size: [{SIZE[0] // 2}, {SIZE[1] // 2}]}}\nobjects:\n  - source: {{file: m.vtp}}\n"
#: What the scratch folder holds before each command: none of it may change, except the PNG.
EXISTING = ["scene.yaml", "mesh.yaml", "m.vtp", "notes.png", "notes.csv", "link.png", "mlink.png", "fifo.png",
            "fifo.csv", "dir.png", "hard.png", "old.png"]
NAMES = st.one_of(
    st.sampled_from(["link.png", "mlink.png", "hard.png", "fifo.png", "fifo.csv", "notes.png"]),  # the hazards, often
    st.sampled_from(EXISTING + ["new.png", "new.csv", "out", "out/x.png", "-", ".", "..", "/proc",
                                "missing/x.png", "a" * 300 + ".png", "scene.png", "report.json"]),
    st.builds(lambda stem, suffix: stem + suffix,
              st.text(st.characters(blacklist_characters="\0/", blacklist_categories=("Cs",)), min_size=1, max_size=20),
              st.sampled_from([".png", ".csv", ".json", ".yaml", ""])),
)
WORDS = st.one_of(st.sampled_from(["0", "-1", "1", "2", "45", "90", "1e9", "nan", "inf", "40x30", "0x0", "99999x1",
                                   "8,16", "4096", "x=1", "objects[0].source.radius=1,2", "render.size=[8,8]",
                                   "x=&a [*a]", "tls://h:1", "local:0", "tcp://h:1"]),
                  st.text(st.characters(blacklist_characters="\0", blacklist_categories=("Cs",)), max_size=12))
INPUTS = st.sampled_from(["scene.yaml", "mesh.yaml", "m.vtp", "fifo.png", "dir.png", "missing.yaml", "notes.png"])


@st.composite
def command_lines(draw) -> list[str]:
    verb = draw(st.sampled_from(["render", "render", "lobe", "batch", "sweep", "compare", "validate"]))
    argv = [verb, draw(INPUTS)]
    if verb == "batch":
        argv += draw(st.lists(INPUTS, max_size=2))
    if verb == "sweep":
        argv += ["--set", draw(WORDS)]
    if verb != "validate":
        argv += ["-o", draw(NAMES)]
    options = {"render": ["--force", "--size"], "lobe": ["--force", "--csv", "--incident", "--step", "--log"],
               "batch": ["--jobs", "--timeout", "--size", "--dask"], "sweep": ["--jobs", "--size"],
               "compare": ["--resolutions", "--interpolations"], "validate": []}[verb]
    if verb in ("render", "lobe") and draw(st.booleans()):
        argv.append("--force")
        options.remove("--force")
    for option in draw(st.lists(st.sampled_from(options), max_size=2, unique=True)) if options else []:
        argv.append(option)
        if option == "--csv":
            argv.append(draw(NAMES))
        elif option not in ("--force", "--log"):
            argv.append(draw(WORDS))
    return argv


def _scratch(folder: Path) -> None:
    (folder / "scene.yaml").write_text(SMALL)
    (folder / "mesh.yaml").write_text(MESH_SCENE)
    pv.Sphere(theta_resolution=6, phi_resolution=6).save(folder / "m.vtp")
    (folder / "notes.png").write_text("my notes")
    (folder / "notes.csv").write_text("a,b\n")
    os.symlink("scene.yaml", folder / "link.png")
    os.symlink("m.vtp", folder / "mlink.png")
    os.mkfifo(folder / "fifo.png")
    os.mkfifo(folder / "fifo.csv")
    (folder / "dir.png").mkdir()
    os.link(folder / "m.vtp", folder / "hard.png")
    (folder / "old.png").write_bytes(b"\x89PNG\r\n\x1a\n old")


def _state(folder: Path) -> dict:
    out = {}
    for name in EXISTING:
        st_ = os.lstat(folder / name)
        kind = st_.st_mode & 0o170000
        content = os.readlink(folder / name) if os.path.islink(folder / name) else \
            (folder / name).read_bytes() if kind == 0o100000 else None
        out[name] = (st_.st_ino, kind, content)
    return out


@FUZZ
@given(argv=command_lines())
@example(argv=["render", "mesh.yaml", "-o", "mlink.png", "--force"])  # the reported cases, run every time
@example(argv=["render", "mesh.yaml", "-o", "hard.png", "--force"])
@example(argv=["lobe", "scene.yaml", "-o", "new.png", "--csv", "fifo.csv", "--force"])
@example(argv=["batch", "mesh.yaml", "-o", "out/../mlink.png/.."])
def test_any_command_line_and_output_path(argv):
    """Exit 0 or 2, never a traceback; nothing of the scratch folder's but a PNG is ever
    replaced (inputs, links to them, FIFOs, folders, other files), and no temporary file stays."""
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        _scratch(folder)
        before = _state(folder)
        try:
            result = subprocess.run([sys.executable, "-m", "pipeline.cli", *argv], capture_output=True, text=True,
                                    timeout=TIMEOUT_S, preexec_fn=_cap_memory, env=cli_env(), cwd=folder)
        except subprocess.TimeoutExpired:
            pytest.fail(f"hung past {TIMEOUT_S} s on: {argv!r}")
        context = f"\nargv: {argv!r}\nstdout: {result.stdout[-1500:]}\nstderr: {result.stderr[-1500:]}"
        assert result.returncode in (0, 2), f"exit {result.returncode}" + context
        assert "Traceback" not in result.stderr, context
        if result.returncode == 2:
            assert result.stderr.strip(), context
        after = _state(folder)
        changed = {name for name in EXISTING if after[name] != before[name]}
        replaceable = {"old.png"} | ({"notes.png", "notes.csv"} if "--force" in argv else set())  # regular files
        assert changed <= replaceable, f"changed {changed}" + context
        left = list(folder.rglob("*.tmp"))
        assert not left, f"left {left}" + context
