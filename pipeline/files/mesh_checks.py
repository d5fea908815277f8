"""The one entry to a mesh file's checks: regular, not empty, then its format's header checks
(a ``.vtm``'s block files too)."""
from __future__ import annotations

from pathlib import Path

from pipeline.files.checks import FileCheckError, regular_file_size
from pipeline.files.legacy_checks import check_legacy_vtk
from pipeline.files.obj_checks import check_obj
from pipeline.files.off_checks import check_off
from pipeline.files.ply_checks import check_ply
from pipeline.files.xml_checks import XML_SUFFIXES, block_files, check_xml

#: Deepest nesting of multiblock files (a ``.vtm`` naming itself would recurse without end).
MAX_BLOCK_DEPTH = 8
#: Most block files a ``.vtm`` names, nested ones included (each mention counts): 20,000 mentions
#: of one small ``.vtp`` took 46 s to validate on 2 shared cores; 4,096 rendered in 15 s.
MAX_BLOCKS = 4096


def check_mesh_file(path: Path, depth: int = 0, blocks: list[int] | None = None) -> None:
    """Refuse a mesh file a reader would crash on, hang on or allocate without bound for.

    ``blocks``: a one-item count of the block files named so far, shared by a ``.vtm``'s nested checks."""
    what = "mesh file" if depth == 0 else f"block file {path.name}"
    size = regular_file_size(path, what)
    suffix = path.suffix.lower()
    if size == 0:
        raise FileCheckError(f"the {what} is empty")
    if suffix == ".ply":
        check_ply(path.read_bytes())
    elif suffix == ".vtk":
        check_legacy_vtk(path.read_bytes())
    elif suffix in XML_SUFFIXES:
        data = path.read_bytes()
        check_xml(data)
        if suffix == ".vtm":
            _check_blocks(path, data, depth, [0] if blocks is None else blocks)
    elif suffix == ".off":
        check_off(path.read_bytes())
    elif suffix == ".obj":
        check_obj(path.read_bytes())


def _check_blocks(path: Path, data: bytes, depth: int, blocks: list[int]) -> None:
    """Every file a ``.vtm`` names is a regular file (a FIFO would block the reader) that passes its
    own checks, and they are at most :data:`MAX_BLOCKS` in all (``blocks`` counts them)."""
    if depth >= MAX_BLOCK_DEPTH:
        raise FileCheckError(f"multiblock files nest deeper than {MAX_BLOCK_DEPTH} levels (or name themselves)")
    names = block_files(data)
    blocks[0] += len(names)
    if blocks[0] > MAX_BLOCKS:
        raise FileCheckError(f"the multiblock file names {blocks[0]} or more block files (nested ones included); "
                             f"at most {MAX_BLOCKS} are read")
    for name in names:
        block = path.parent / name
        try:
            check_mesh_file(block, depth + 1, blocks)
        except FileCheckError as exc:
            message = str(exc)
            raise type(exc)(message if message.startswith("block file") else f"block file {name}: {message}") from None
