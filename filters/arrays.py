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
