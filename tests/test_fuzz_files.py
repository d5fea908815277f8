"""Property: whatever a VTK XML file (``.vtu .vts .vtr .vti .vtp``), a multiblock
``.vtm`` with its blocks, an OBJ/OFF, a MERL file or a texture image (PNG, JPEG) holds, ``shadepipe render`` ends in exit 0
with an image that is not one flat colour, or in exit 2 with located lines; never a signal, a
traceback, a hang or a partial file.

Valid files come from VTK's own writers (ASCII, raw appended, zlib binary), then are mutated
the way hostile files were: counts, offsets, ids, types, header attributes,
truncations, byte flips. Each example runs the real command in a subprocess under
``test_fuzz``'s address-space cap and timeout. The budget is fixed (6 examples and 3 explicit ones, about 3 s
each; ``SHADEPIPE_FUZZ_EXAMPLES=N`` for more) and the examples derandomised.
"""
from __future__ import annotations

import os
import re
import tempfile
from pathlib import Path

import numpy as np
import pyvista as pv
from hypothesis import example, given, settings
from hypothesis import strategies as st

from pipeline.lighting import merl
from tests._brdfs import lambert_table
from tests._hostile_images import good_jpeg, good_png
from tests._hostile_cases import vtk_xml
from tests.test_fuzz import FUZZ, SIZE, check_outcome, run_render

FUZZ_FILES = settings(FUZZ, max_examples=int(os.environ.get("SHADEPIPE_FUZZ_EXAMPLES", 6)))
XML_KINDS = [".vtu-ascii", ".vtu-raw", ".vtu-binary", ".vts-ascii", ".vtr-raw", ".vti-ascii", ".vtp-binary",
             ".vtm", ".obj", ".off", ".merl", ".png", ".jpg"]


def _dataset(suffix: str) -> pv.DataSet:
    if suffix == ".vtu":  # hexahedra and tetrahedra, with a cell array
        grid = pv.ImageData(dimensions=(3, 3, 2)).cast_to_unstructured_grid()
        grid = grid.merge(pv.ImageData(dimensions=(2, 2, 2), origin=(0, 0, 1.5)).triangulate())
        grid.cell_data["id"] = np.arange(grid.n_cells, dtype=float)
        return grid
    if suffix == ".vts":
        return pv.ImageData(dimensions=(4, 3, 3)).cast_to_structured_grid()
    if suffix == ".vtr":
        return pv.RectilinearGrid(np.array([0, 1, 3.0]), np.array([0, 2.0]), np.array([0, 1, 2.0]))
    if suffix == ".vti":
        image = pv.ImageData(dimensions=(4, 4, 4))
        image.point_data["d"] = np.linalg.norm(image.points - 1.5, axis=1)
        return image
    return pv.Icosphere(nsub=1)


def _xml_bytes(kind: str) -> bytes:
    suffix, mode = kind.split("-")
    return vtk_xml(_dataset(suffix), suffix, mode).encode("latin-1")


def _files(kind: str) -> tuple[str, dict[str, bytes]]:
    """The file a scene names and every file it needs, all valid."""
    if kind == ".vtm":
        vtm = (b'<?xml version="1.0"?>\n<VTKFile type="vtkMultiBlockDataSet" version="1.0">\n<vtkMultiBlockDataSet>\n'
               b'<DataSet index="0" file="m/a.vtu"/>\n<Block index="1">\n<DataSet index="0" file="m/b.vtp"/>\n</Block>\n'
               b"</vtkMultiBlockDataSet>\n</VTKFile>\n")
        return "m.vtm", {"m.vtm": vtm, "m/a.vtu": _xml_bytes(".vtu-ascii"), "m/b.vtp": _xml_bytes(".vtp-binary")}
    if kind == ".obj":
        mesh = pv.Icosphere(nsub=1)
        lines = [f"v {x:.6g} {y:.6g} {z:.6g}" for x, y, z in mesh.points] + [f"vt {u:.3g} 0.5" for u in np.linspace(0, 1, 5)]
        lines += [f"vn {x:.4g} {y:.4g} {z:.4g}" for x, y, z in mesh.points]
        lines += ["f " + " ".join(f"{i + 1}/{i % 5 + 1}/{i + 1}" for i in face) for face in mesh.regular_faces]
        return "m.obj", {"m.obj": ("\n".join(lines) + "\n").encode()}
    if kind == ".off":
        mesh = pv.Icosphere(nsub=1)
        lines = ["OFF", f"{mesh.n_points} {mesh.n_cells} 0"] + [" ".join(f"{c:.6g}" for c in p) for p in mesh.points]
        lines += ["3 " + " ".join(map(str, f)) for f in mesh.regular_faces]
        return "m.off", {"m.off": ("\n".join(lines) + "\n").encode()}
    if kind in (".png", ".jpg"):
        return "t" + kind, {"t" + kind: good_png() if kind == ".png" else good_jpeg()}
    if kind == ".merl":
        with tempfile.TemporaryDirectory() as tmp:
            merl.write(Path(tmp) / "t.binary", lambert_table([0.8, 0.6, 0.3]))
            return "t.binary", {"t.binary": (Path(tmp) / "t.binary").read_bytes()}
    return "m" + kind.split("-")[0], {"m" + kind.split("-")[0]: _xml_bytes(kind)}


NUMBERS = st.sampled_from([b"0", b"-1", b"1", b"3", b"7", b"12", b"72", b"99", b"255", b"2147483648", b"4294967296",
                           b"1000000000", b"-2147483649", b"nan", b"", b"1e9", b"18446744073709551616"])


@st.composite
def mutations(draw):
    """How to spoil a valid file: (kind, arguments), each aimed at what the readers trust."""
    return draw(st.one_of(
        st.tuples(st.just("none")),
        st.tuples(st.just("attribute"), st.sampled_from(
            [b"NumberOf\\w+", b"offset", b"NumberOfComponents", b"WholeExtent", b"Extent", b"index", b"header_type",
             b"compressor", b"byte_order", b"format", b"type", b"file", b"encoding"]), st.integers(0, 20), NUMBERS),
        st.tuples(st.just("number"), st.integers(0, 10**6), NUMBERS),  # ids, types, counts, offsets in the data
        st.tuples(st.just("truncate"), st.floats(0, 1)),
        st.tuples(st.just("flip"), st.lists(st.tuples(st.floats(0, 1), st.integers(0, 255)), min_size=1, max_size=6)),
        st.tuples(st.just("binary-number"), st.floats(0, 1),
                  st.sampled_from([b"\xff\xff\xff\x7f", b"\x00\x00\x00\x80", b"\x00\xca\x9a\x3b", b"\x00\x00\xf8\x7f"])),
    ))


def _mutate(data: bytes, mutation) -> bytes:
    kind = mutation[0]
    if kind == "attribute":
        found = list(re.finditer(rb'\b(' + mutation[1] + rb')="[^"]*"', data[:1 << 16]))
        if found:
            m = found[mutation[2] % len(found)]
            return data[:m.start()] + m[1] + b'="' + mutation[3] + b'"' + data[m.end():]
        return data
    if kind == "number":
        found = list(re.finditer(rb"-?\d+", data[:1 << 16]))
        if found:
            m = found[mutation[1] % len(found)]
            return data[:m.start()] + mutation[2] + data[m.end():]
        return data
    if kind == "truncate":
        return data[: int(mutation[1] * len(data))]
    if kind == "flip":
        out = bytearray(data)
        for where, byte in mutation[1]:
            out[min(int(where * len(out)), len(out) - 1)] = byte
        return bytes(out)
    if kind == "binary-number":
        at = min(int(mutation[1] * len(data)), max(len(data) - 4, 0))
        return data[:at] + mutation[2] + data[at + 4:]
    return data


@FUZZ_FILES
@given(kind=st.sampled_from(XML_KINDS), target=st.integers(0, 2), mutation=mutations())
@example(kind=".vtm", target=0, mutation=("none",))  # the valid files render, run every time
@example(kind=".vtu-raw", target=0, mutation=("none",))
@example(kind=".off", target=0, mutation=("number", 0, b"0"))  # found: an OFF of 0 vertices was a traceback
@example(kind=".png", target=0, mutation=("truncate", 0.6))  # texture images too
@example(kind=".jpg", target=0, mutation=("flip", [(0.5, 255), (0.51, 217)]))
def test_any_grid_multiblock_obj_off_or_merl_file(kind, target, mutation):
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        name, files = _files(kind)
        spoiled = sorted(files)[target % len(files)]  # a .vtm or one of its blocks
        for path, data in files.items():
            (folder / path).parent.mkdir(exist_ok=True)
            (folder / path).write_bytes(_mutate(data, mutation) if path == spoiled else data)
        if kind == ".merl":
            body = f"  - source: {{primitive: sphere, resolution: 16}}\n    material: {{model: measured, file: {name}}}\n"
        elif kind in (".png", ".jpg"):
            body = f"  - source: {{primitive: plane}}\n    material: {{model: lambert, texture: {{file: {name}}}}}\n"
        else:
            body = f"  - source: {{file: {name}}}\n" + ("    filters: [{extract_surface: {}}]\n" if kind[:4] in (".vti", ".vtr") else "")
        scene = folder / "scene.yaml"
        scene.write_text(f"render: {{size: [{SIZE[0]}, {SIZE[1]}]}}\nobjects:\n{body}")
        written = {"scene.yaml"} | {path.split("/")[0] for path in files}
        image = check_outcome(folder, scene, written, run_render(folder, scene))
        if image is not None:
            colours = np.unique(image.reshape(-1, image.shape[-1]), axis=0)
            assert len(colours) > 1, f"exit 0 with a flat image ({colours[0]}) for {kind}, {mutation!r}"
