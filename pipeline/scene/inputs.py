"""The files a scene reads, which no output may replace: its pipeline file, the
meshes its sources name (inside a package too), its measured tables and the files its surface
inputs read (each kind says which: :meth:`pipeline.detail.kind.SurfaceInput.files`).

Found from the file's data as written, validated or not, so a batch knows the inputs of a
scene that will fail as well; what cannot be resolved is left out (nothing reads it either).
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from pipeline.config.lines import load_yaml_with_lines
from pipeline.config.load import LoadedConfig
from pipeline.detail.registry import SURFACE_INPUTS
from pipeline.files.checks import MAX_PIPELINE_FILE_BYTES, read_bounded
from pipeline.files.mesh_checks import MAX_BLOCK_DEPTH
from pipeline.files.xml_checks import block_files
from pipeline.scene.sources import SourceError, package_file


def data_inputs(data: Any, base_dir: Path) -> list[Path]:
    """Mesh files (``objects[i].source.file``, with its ``package``) and tables
    (``objects[i].material.file``) named in a pipeline file's ``data``, resolved."""
    found: list[Path] = []
    objects = data.get("objects") if isinstance(data, dict) else None
    for obj in objects if isinstance(objects, list) else []:
        if not isinstance(obj, dict):
            continue
        source, material = obj.get("source"), obj.get("material")
        if isinstance(source, dict) and isinstance(source.get("file"), str):
            package = source.get("package")
            try:
                found += mesh_files(package_file(package, source["file"]) if isinstance(package, str)
                                    else Path(os.path.abspath(base_dir / source["file"])))
            except (SourceError, ValueError, OSError):
                pass
        if isinstance(material, dict) and isinstance(material.get("file"), str):
            found.append(Path(os.path.abspath(base_dir / material["file"])))
        if isinstance(material, dict):
            found += surface_input_files(material.get, base_dir)
    return found


def mesh_files(path: Path, depth: int = 0) -> list[Path]:
    """``path`` and, for a multiblock file (``.vtm``), every file its blocks name, nested ones too
    (as deep as the reader's checks go, :data:`~pipeline.files.mesh_checks.MAX_BLOCK_DEPTH`)."""
    found = [path]
    if path.suffix.lower() != ".vtm" or depth >= MAX_BLOCK_DEPTH:
        return found
    try:
        with open(path, "rb") as f:
            data = f.read(MAX_PIPELINE_FILE_BYTES)
    except OSError:
        return found
    for name in block_files(data):
        found += mesh_files(Path(os.path.abspath(path.parent / name)), depth + 1)
    return found


def surface_input_files(field_of, base_dir: Path) -> list[Path]:
    """The files the surface inputs of a material read, resolved; ``field_of(name)``: the
    material's field ``name`` (as written, or validated: then already absolute)."""
    found = []
    for kind in SURFACE_INPUTS:
        value = field_of(kind.field)
        if value is not None:
            found += [Path(os.path.abspath(base_dir / f)) for f in kind.files(value)]
    return found


def file_inputs(file: str | os.PathLike) -> list[Path]:
    """A pipeline file and the files it names (as far as it can be read)."""
    path = Path(file)
    try:
        data, _ = load_yaml_with_lines(read_bounded(path, MAX_PIPELINE_FILE_BYTES, "pipeline file").decode("utf-8-sig"))
    except Exception:  # unreadable, not YAML, refused: such a file names nothing we could protect
        data = None
    return [path] + data_inputs(data, Path(os.path.abspath(path)).parent)


def loaded_inputs(loaded: LoadedConfig) -> list[Path]:
    """The inputs of a validated pipeline file: the file itself and what it names."""
    own = [Path(loaded.source)] if loaded.source != "<dict>" else []
    found = list(own)
    for obj in loaded.config.objects:
        file, package = getattr(obj.source, "file", None), getattr(obj.source, "package", None)
        if file is not None:
            try:
                found += mesh_files(package_file(package, file) if package else Path(os.path.abspath(loaded.base_dir / file)))
            except SourceError:
                pass
        table = getattr(obj.material, "file", None)
        if isinstance(table, str):
            found.append(Path(os.path.abspath(loaded.base_dir / table)))
        found += surface_input_files(lambda name, material=obj.material: getattr(material, name, None), loaded.base_dir)
    return found
