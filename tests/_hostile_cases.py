"""The reproducers of the hostile mesh-file classes, as small files written on demand.

Each case is ``name -> (file name, bytes, what the error says)``, built from a valid file VTK's own writer made, then
changed the way a hostile file was. ``tests/test_hostile_grids.py`` renders each.
"""
from __future__ import annotations

import base64
import re
import struct
import zlib

import numpy as np
import pyvista as pv

_TET = pv.UnstructuredGrid({pv.CellType.TETRA: np.array([[0, 1, 2, 3]])},
                           np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]]))


def vtk_xml(data: pv.DataSet, suffix: str, mode: str = "ascii") -> str:
    """``data`` as VTK's XML writer writes it (``mode``: ascii, appended raw, binary); raw
    appended bytes as Latin-1 text (``.encode("latin-1")`` gives the file's bytes)."""
    from vtkmodules.vtkIOXML import (
        vtkXMLImageDataWriter,
        vtkXMLPolyDataWriter,
        vtkXMLRectilinearGridWriter,
        vtkXMLStructuredGridWriter,
        vtkXMLUnstructuredGridWriter,
    )

    writer = {".vtu": vtkXMLUnstructuredGridWriter, ".vti": vtkXMLImageDataWriter, ".vtr": vtkXMLRectilinearGridWriter,
              ".vts": vtkXMLStructuredGridWriter, ".vtp": vtkXMLPolyDataWriter}[suffix]()
    writer.SetInputData(data)
    writer.WriteToOutputStringOn()
    if mode == "ascii":
        writer.SetDataModeToAscii()
    elif mode == "raw":
        writer.SetDataModeToAppended()
        writer.EncodeAppendedDataOff()
        writer.SetCompressorTypeToNone()
    else:
        writer.SetDataModeToBinary()
    writer.Write()
    out = writer.GetOutputString()
    return out if isinstance(out, str) else out.decode("latin-1")  # raw appended data is bytes


def _connectivity(ids: str, types: str | None = None, offsets: str | None = None, grid=_TET) -> bytes:
    text = vtk_xml(grid, ".vtu")
    text = re.sub(r'(Name="connectivity"[^>]*>)\s*[^<]*', rf"\g<1>\n{ids}\n", text)
    if types is not None:
        text = re.sub(r'(Name="types"[^>]*>)\s*[^<]*', rf"\g<1>\n{types}\n", text)
    if offsets is not None:
        text = re.sub(r'(Name="offsets"[^>]*>)\s*[^<]*', rf"\g<1>\n{offsets}\n", text)
    return re.sub(r' Range(Min|Max)="[^"]*"', "", text).encode()


def _every_cell_a_hex() -> bytes:
    """Tetrahedra of a cube's tetrahedralisation, every one typed as a hexahedron."""
    tets = pv.ImageData(dimensions=(3, 3, 3)).triangulate()
    text = re.sub(r' Range(Min|Max)="[^"]*"', "", vtk_xml(tets, ".vtu"))
    return re.sub(r'(Name="types"[^>]*>)\s*[^<]*', lambda m: m[1] + "\n" + "12 " * tets.n_cells + "\n", text).encode()


def _raw_tet() -> bytes:
    return vtk_xml(_TET, ".vtu", "raw").encode("latin-1")


def _appended(offset_change) -> bytes:
    text = _raw_tet()
    offsets = [int(m) for m in re.findall(rb'offset="(\d+)"', text)]
    last = offsets[-1]
    return re.sub(rb'offset="%d"' % last, b'offset="%d"' % offset_change(last), text, count=1)


def _image(extent: str, components: str | None = None) -> bytes:
    img = pv.ImageData(dimensions=(3, 3, 3))
    img.point_data["v"] = np.arange(27.0)
    text = vtk_xml(img, ".vti")
    text = re.sub(r'(WholeExtent|Extent)="[^"]*"', rf'\1="{extent}"', text)
    if components is not None:
        text = text.replace('Name="v"', f'Name="v" NumberOfComponents="{components}"')
    return text.encode()


def _zlib_blocks(blocks: int) -> bytes:
    """A binary (inline, zlib) .vtu whose points' block header claims ``blocks`` blocks."""
    text = vtk_xml(_TET, ".vtu", "binary")
    start = text.index('Name="Points"')
    begin = text.index(">", start) + 1
    payload = text[begin:text.index("<", begin)].strip()
    header = struct.pack("<IIII", blocks, 32768, 96, 20)
    fake = base64.b64encode(header).decode() + base64.b64encode(zlib.compress(b"\0" * 96)).decode()
    return text.replace(payload, fake, 1).encode()


def _vtm(block_file: str, index: str = "0") -> bytes:
    return (f'<?xml version="1.0"?>\n<VTKFile type="vtkMultiBlockDataSet" version="1.0">\n'
            f'<vtkMultiBlockDataSet>\n<DataSet index="{index}" file="{block_file}"/>\n'
            f"</vtkMultiBlockDataSet>\n</VTKFile>\n").encode()


_LEGACY_HEX3 = b"""# vtk DataFile Version 4.2
hex
ASCII
DATASET UNSTRUCTURED_GRID
POINTS 8 float
0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1
CELLS 1 4
3 0 1 2
CELL_TYPES 1
12
"""
_LEGACY_V5_DECREASING = b"""# vtk DataFile Version 5.1
tri
ASCII
DATASET POLYDATA
POINTS 4 float
0 0 0 1 0 0 0 1 0 1 1 0
POLYGONS 4 6
OFFSETS vtktypeint64
0 4 3 6
CONNECTIVITY vtktypeint64
0 1 2 1 3 2
"""
_OFF_NAN = b"OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 inf\n3 0 1 2\n"
_OFF_PAST = b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 99\n"
_OBJ_VT_PAST = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/700000/1 3/99/1\n"
_PLY_FACE_FIRST = (b"ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
                   b"element vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
                   b"3 0 1 2\n0 0 0\n1 0 0\n0 1 0\n")
_PLY_ODD_LIST = (b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                 b"element face 1\nproperty list uchar int corners\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 99\n")
_PLY_NAN_COUNT = _PLY_ODD_LIST.replace(b"element vertex 3", b"element vertex nan").replace(b"corners", b"vertex_indices")


def cases() -> dict[str, tuple[str, bytes, str]]:
    """Every reproducer: name -> (file name, contents, a part of the message it must give)."""
    return {
        "id-past-points": ("g.vtu", _connectivity("0 1 2 99"),
            'the first 99 in cell 0 (the file has 4 points: ids 0..3)'),
        "id-negative": ("g.vtu", _connectivity("0 1 -2 3"),
            'the first -2 in cell 0'),
        "hex-with-3-ids": ("g.vtu", _connectivity("0 1 2", types="12", offsets="3"),
            'cell 0 is a hexahedron (type 12) with 3 point ids; that type has 8'),
        "wedge-with-4-ids": ("g.vtu", _connectivity("0 1 2 3", types="13"),
            'cell 0 is a wedge (type 13) with 4 point ids; that type has 6'),
        "lagrange-hex-with-4-ids": ("g.vtu", _connectivity("0 1 2 3", types="72"),
            'cell 0 is a Lagrange hexahedron (type 72) with 4 point ids; that type has one of 8, 27, 64'),
        "every-cell-a-hex": ("g.vtu", _every_cell_a_hex(),
            'cell 0 is a hexahedron (type 12) with 4 point ids; that type has 8 (40 such cell(s))'),
        "appended-truncated": ("g.vtu", _raw_tet()[: len(_raw_tet()) - 40],
            "DataArray 'offsets': its header says 8 bytes, more than the 3 after it (truncated)"),
        "appended-offset-negative": ("g.vtu", _appended(lambda last: -8),
            "DataArray 'types' offset=-8 must be at least 0"),
        "appended-offset-past-end": ("g.vtu", _appended(lambda last: 10**9),
            "DataArray 'types' offset=1000000000 is past the end of the appended data"),
        "zlib-billions-of-blocks": ("g.vtu", _zlib_blocks(3_000_000_000),
            "DataArray 'Points': its compression header claims 3000000000 blocks"),
        "components-1e8": ("g.vti", _image("0 2 0 2 0 2", "100000000"),
            "the header promises 100000000x27 values (DataArray 'v')"),
        "components-2^32": ("g.vti", _image("0 2 0 2 0 2", "4294967296"),
            "DataArray 'v' NumberOfComponents=4294967296 must be between 1 and 2147483647"),
        "extent-1e9": ("g.vti", _image("0 1000000000 0 2 0 2"),
            'points (ImageData WholeExtent), more than'),
        "extent-overflows-int32": ("g.vti", _image("0 2 0 2 0 4294967300"),
            'ImageData WholeExtent=4294967300 must be between -2147483648 and 2147483647'),
        "extent-negative": ("g.vti", _image("0 -2 0 2 0 2"),
            "ImageData WholeExtent's x range 0..-2 is empty"),
        "vtm-piece-1e9": ("m.vtm", _vtm("g.vtu", "1000000000"),
            'DataSet index=1000000000 must be between 0 and 100000'),
        "vtm-names-fifo": ("m.vtm", _vtm("fifo.vtu"),
            'block file fifo.vtu: the block file fifo.vtu is not a regular file'),
        "vtm-block-lies": ("m.vtm", _vtm("lie.vtu"),
            'block file lie.vtu: the header promises 400000000 points (Piece NumberOfPoints)'),
        "legacy-hex-with-3-points": ("g.vtk", _LEGACY_HEX3,
            'cell 0 is a hexahedron (type 12) with 3 point ids; that type has 8'),
        "legacy-v5-offsets-decrease": ("g.vtk", _LEGACY_V5_DECREASING,
            'the polygon offsets decrease at polygon 1'),
        "off-index-past-end": ("m.off", _OFF_PAST,
            'the first 99 in polygon 0 (the file has 3 points'),
        "off-nan-coordinates": ("m.off", _OFF_NAN,
            '2 OFF vertex line(s) have non-finite coordinates (NaN or infinity), the first vertex 1'),
        "obj-vt-past-end": ("m.obj", _OBJ_VT_PAST,
            '2 face corner(s) name a texture coordinate that does not exist, the first 700000 (the file has 1 texture coordinates'),
        "ply-face-before-vertex": ("m.ply", _PLY_FACE_FIRST,
            'declares its face element before its vertex element'),
        "ply-odd-index-list-name": ("m.ply", _PLY_ODD_LIST,
            'the PLY face element has no list named vertex_indices or vertex_index (it has corners)'),
        "ply-vertex-count-nan": ("m.ply", _PLY_NAN_COUNT,
            "PLY header line 3 is not understood: 'element vertex nan'"),
    }


def companions() -> dict[str, bytes]:
    """Files some cases' multiblock files name: a valid block and one that lies."""
    lie = vtk_xml(_TET, ".vtu").replace('NumberOfPoints="4"', 'NumberOfPoints="400000000"')
    return {"g.vtu": vtk_xml(_TET, ".vtu").encode(), "lie.vtu": lie.encode()}
