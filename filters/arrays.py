"""Looking up a dataset's arrays by name, with errors that list what the dataset has."""
from __future__ import annotations

import numpy as np
import pyvista as pv


def array_names(data: pv.DataSet) -> str:
    """What arrays ``data`` has, point and cell arrays apart: ``point arrays: a, b; cell arrays: none``."""
    point = ", ".join(data.point_data.keys()) or "none"
    cell = ", ".join(data.cell_data.keys()) or "none"
    return f"point arrays: {point}; cell arrays: {cell}"


def point_array(data: pv.DataSet, name: str) -> np.ndarray:
    """The point array ``name`` (a cell array is first averaged to the points); ``ValueError``
    listing the dataset's arrays when there is none."""
    if name in data.point_data:
        return np.asarray(data.point_data[name])
    if name in data.cell_data:
        return np.asarray(data.cell_data_to_point_data().point_data[name])
    raise ValueError(f"no point or cell array {name!r}; the data has {array_names(data)}")


def checked_array(data: pv.DataSet, name: str, components: tuple[int, ...], points: bool = False) -> np.ndarray:
    """The array ``name`` of ``data`` (a point array only, with ``points``) with one of
    ``components`` components; ``ValueError`` listing the dataset's arrays when it is missing,
    a cell array where a point array is needed, or of another component count."""
    if name in data.point_data:
        array = np.asarray(data.point_data[name])
    elif name in data.cell_data and not points:
        array = np.asarray(data.cell_data[name])
    elif name in data.cell_data:
        raise ValueError(f"{name!r} is a cell array and a point array is needed (a cell_data_to_point_data step "
                         f"before makes one); the data has {array_names(data)}")
    else:
        raise ValueError(f"no {'point' if points else 'point or cell'} array {name!r}; the data has {array_names(data)}")
    count = 1 if array.ndim == 1 else array.shape[1]
    if count not in components:
        need = " or ".join(map(str, components))
        raise ValueError(f"{name!r} has {count} component{'s' * (count != 1)}, and {need} are needed; "
                         f"the data has {array_names(data)}")
    return array


def bounds_text(data: pv.DataSet) -> str:
    """``data``'s bounds as a user reads them: ``x -10..10, y -10..10, z -10..10``."""
    b = data.bounds
    return ", ".join(f"{axis} {b[2 * i]:g}..{b[2 * i + 1]:g}" for i, axis in enumerate("xyz"))


def point_text(value) -> str:
    """A point or direction as a user reads it, ``(7, 0, 0)``; a name (``x``) as it is."""
    return value if isinstance(value, str) else "(" + ", ".join(f"{float(c):g}" for c in value) + ")"
