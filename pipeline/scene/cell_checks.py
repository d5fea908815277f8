"""Checks of the cells a reader returned, before any filter walks them.

VTK's XML and legacy readers store connectivity as the file gives it: a point id past the
point count, a negative one, offsets that decrease or a hexahedron with 3 ids make the first
filter read out of bounds (segfault, double free; measured 2026-12-17, VTK 9.7.2). These
checks are vectorised over VTK's own arrays and return a sentence saying what is wrong.
"""
from __future__ import annotations

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

#: Ids each fixed-size VTK cell type has (vtkCellType.h; the classes' GetNumberOfPoints()).
FIXED_SIZES = {
    0: 0, 1: 1, 3: 2, 5: 3, 8: 4, 9: 4, 10: 4, 11: 8, 12: 8, 13: 6, 14: 5, 15: 10, 16: 12,
    21: 3, 22: 6, 23: 8, 24: 10, 25: 20, 26: 15, 27: 13, 28: 9, 29: 27, 30: 6, 31: 12, 32: 18,
    33: 24, 34: 7, 35: 4, 37: 19,
}
#: Variable-size types and the fewest ids each needs: poly-vertex, poly-line, strip, polygon,
#: quadratic polygon, convex point set, polyhedron.
VARIABLE_SIZES = {2: 1, 4: 2, 6: 3, 7: 3, 36: 6, 41: 4, 42: 4}
#: Highest Lagrange/Bezier order accepted (VTK's readers derive the order from the id count).
MAX_ORDER = 10
_ORDERS = np.arange(1, MAX_ORDER + 1)
_SHAPES = ("curve", "triangle", "quadrilateral", "tetrahedron", "hexahedron", "wedge")
#: Lagrange (68-73) and Bezier (75-80) cells, shape by shape: the id counts of orders 1..MAX_ORDER.
HIGHER_ORDER_SIZES = {
    base + k: set(sizes.tolist()) | extra
    for base in (68, 75)
    for k, (sizes, extra) in enumerate((
        (_ORDERS + 1, set()),                                          # curve
        ((_ORDERS + 1) * (_ORDERS + 2) // 2, {7}),                     # triangle (7: quadratic with a centre)
        ((_ORDERS + 1) ** 2, set()),                                   # quadrilateral
        ((_ORDERS + 1) * (_ORDERS + 2) * (_ORDERS + 3) // 6, {15}),    # tetrahedron (15: with face centres)
        ((_ORDERS + 1) ** 3, set()),                                   # hexahedron
        ((_ORDERS + 1) ** 2 * (_ORDERS + 2) // 2, {21}),               # wedge (21: with face centres)
    ))
}
TYPE_NAMES = {1: "vertex", 3: "line", 5: "triangle", 9: "quad", 10: "tetrahedron", 12: "hexahedron", 13: "wedge",
              14: "pyramid"}


def cells_problem(data) -> str | None:
    """What is wrong with the cells of a VTK dataset (multiblock leaves included), or None."""
    if data.IsA("vtkMultiBlockDataSet"):
        for i in range(data.GetNumberOfBlocks()):
            block = data.GetBlock(i)
            if block is not None and (problem := cells_problem(block)):
                return f"block {i}: {problem}"
        return None
    n_points = data.GetNumberOfPoints()
    if data.IsA("vtkUnstructuredGrid"):
        return _grid_problem(data, n_points)
    if data.IsA("vtkPolyData"):
        for kind, cells in (("vertex", data.GetVerts()), ("line", data.GetLines()),
                            ("polygon", data.GetPolys()), ("strip", data.GetStrips())):
            if cells is not None and (problem := _array_problem(cells, n_points, kind)):
                return problem
    return None


def _offsets_and_ids(cells) -> tuple[np.ndarray, np.ndarray]:
    return (vtk_to_numpy(cells.GetOffsetsArray()).astype(np.int64, copy=False),
            vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64, copy=False))


def _array_problem(cells, n_points: int, kind: str) -> str | None:
    """Offsets that start at 0, never decrease and end at the id count; ids of existing points."""
    if cells.GetNumberOfCells() == 0 and cells.GetConnectivityArray().GetNumberOfTuples() == 0:
        return None
    offsets, ids = _offsets_and_ids(cells)
    if offsets.size == 0 or offsets[0] != 0 or offsets[-1] != ids.size:
        return f"the {kind} offsets do not span the connectivity ({ids.size} ids)"
    if (step := np.diff(offsets)).size and step.min() < 0:
        cell = int(np.argmax(step < 0))
        return f"the {kind} offsets decrease at {kind} {cell} (offsets must grow)"
    if ids.size and (ids.min() < 0 or ids.max() >= n_points):
        bad = (ids < 0) | (ids >= n_points)
        cell = int(np.searchsorted(offsets, np.argmax(bad), side="right") - 1)
        return (f"{int(bad.sum())} {kind} connectivity id(s) refer to points that do not exist, "
                f"the first {int(ids[bad][0])} in {kind} {cell} (the file has {n_points} points: ids 0..{n_points - 1})")
    return None


def _grid_problem(grid, n_points: int) -> str | None:
    """An unstructured grid's connectivity, and each cell's id count against its type."""
    cells = grid.GetCells()
    if problem := _array_problem(cells, n_points, "cell"):
        return problem
    if grid.GetNumberOfCells() == 0:
        return None
    types = vtk_to_numpy(grid.GetCellTypes()).astype(np.int64)
    offsets, _ = _offsets_and_ids(cells)
    counts = np.diff(offsets)
    if types.size != counts.size:
        return f"the file has {types.size} cell types for {counts.size} cells"
    expected = np.full(256, -1, dtype=np.int64)  # -1: not a fixed-size type
    for cell_type, size in FIXED_SIZES.items():
        expected[cell_type] = size
    fixed = expected[types.clip(0, 255)]
    wrong = (fixed >= 0) & (fixed != counts)
    if wrong.any():
        cell = int(np.argmax(wrong))
        return (f"cell {cell} is a {_name(types[cell])} (type {types[cell]}) with {counts[cell]} point ids; "
                f"that type has {fixed[cell]} ({int(wrong.sum())} such cell(s))")
    other = np.flatnonzero(fixed < 0)
    if other.size:
        for cell_type in np.unique(types[other]):
            cell_type = int(cell_type)
            of_type = other[types[other] == cell_type]
            if cell_type in VARIABLE_SIZES:
                short = of_type[counts[of_type] < VARIABLE_SIZES[cell_type]]
                if short.size:
                    return (f"cell {short[0]} (type {cell_type}) has {counts[short[0]]} point ids; "
                            f"that type needs at least {VARIABLE_SIZES[cell_type]}")
            elif cell_type in HIGHER_ORDER_SIZES:
                sizes = HIGHER_ORDER_SIZES[cell_type]
                bad = of_type[~np.isin(counts[of_type], list(sizes))]
                if bad.size:
                    return (f"cell {bad[0]} is a {_name(cell_type)} (type {cell_type}) with {counts[bad[0]]} point ids; "
                            f"that type has one of {', '.join(map(str, sorted(sizes)[:6]))}, ... ids (orders 1..{MAX_ORDER})")
            else:
                return f"cell {of_type[0]} has type {cell_type}, which is not a VTK cell type shadepipe reads"
    if 42 in types:
        faces = grid.GetPolyhedronFaces()
        if faces is not None and (problem := _array_problem(faces, n_points, "polyhedron face")):
            return problem
    return None


def _name(cell_type: int) -> str:
    if cell_type in HIGHER_ORDER_SIZES:
        return ("Lagrange " if cell_type < 75 else "Bezier ") + _SHAPES[(cell_type - 68) % 7]
    return TYPE_NAMES.get(cell_type, "cell")
