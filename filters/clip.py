"""Cutting away part of a data set by a plane, a box or a value (PyVista's ``clip``,
``clip_box`` and ``clip_scalar``)."""
from __future__ import annotations

import pyvista as pv

from filters.arrays import array_names, bounds_text, checked_array, point_text


def clip(data: pv.DataSet, plane: dict | None = None, box: dict | None = None, scalar: dict | None = None,
         invert: bool = True, crinkle: bool = False) -> pv.DataSet:
    """Return the part of ``data`` that one cut keeps, with all its arrays: a ``plane`` (PyVista's
    ``clip``; ``invert`` true keeps what lies behind it, against its normal), a ``box``
    (``clip_box``; ``invert`` true keeps what lies outside it) or a ``scalar`` value
    (``clip_scalar``; ``invert`` true keeps where the point array is below it). ``crinkle``
    keeps whole cells instead of cutting them (plane and box). A grid's result is an
    unstructured grid (a scene takes its outer surface), a surface's a surface. Raises
    ``ValueError`` for a missing or non-scalar array and for a cut that keeps nothing.
    """
    given = [name for name, cut in (("plane", plane), ("box", box), ("scalar", scalar)) if cut is not None]
    if len(given) != 1:
        raise ValueError("clip takes exactly one of plane, box, scalar")
    if plane is not None:
        kept = data.clip(normal=plane["normal"], origin=plane.get("origin"), invert=invert, crinkle=crinkle)
        cut = f"the plane {point_text(plane['normal'])} through {point_text(plane.get('origin') or data.center)}"
    elif box is not None:
        kept = data.clip_box(list(box["bounds"]), invert=invert, crinkle=crinkle)
        cut = f"the box {point_text(box['bounds'])}"
    else:
        checked_array(data, scalar["scalars"], (1,), points=True)
        kept = data.clip_scalar(scalars=scalar["scalars"], value=scalar["value"], invert=invert)
        cut = f"{scalar['scalars']!r} {'below' if invert else 'above'} {scalar['value']:g}"
    if kept.n_cells == 0:
        raise ValueError(f"clipping by {cut} keeps no cell of the data (bounds {bounds_text(data)}; "
                         f"{array_names(data)}); flip invert to keep the other side")
    return kept
