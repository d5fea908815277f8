"""Colour by data (docs/pipeline-file.md#colormap): a point or cell array, looked up in a colormap, as ``C_d``.

The scalar is interpolated across each face, then mapped as VTK's lookup table maps it (PyVista's
``add_mesh`` options): ``t = s``, or ``log10 s`` with ``log_scale`` (``s ≤ 0`` is below any
range); entry ``⌊(t − lo)/(hi − lo)·N⌋`` (``lo``, ``hi`` taken as ``t`` is) clamped to
``[0, N − 1]`` of the colormap sampled at N evenly spaced points (matplotlib's names, through
PyVista's lookup tables), 8-bit as VTK stores it; ``s < lo`` takes ``below_color`` and
``s > hi`` ``above_color`` where given; NaN takes ``nan_color``. ``categories``: N is the number
of the array's distinct values.
The entry is sRGB-encoded: the shader decodes it (linear mode) before shading. VTK does the
mapping on the GPU path (its colour texture when interpolating before mapping, its vertex
colours for Gouraud and flat); :func:`map_scalars` is the same lookup in float64 for the
reference.
"""
from __future__ import annotations

import re
from typing import Annotated, Literal, Union

import numpy as np
import pyvista as pv
from pydantic import Discriminator, Field, Tag, field_validator, model_validator

from pipeline.values.colors import parse_color, srgb_to_linear
from pipeline.values.fields import ColorField, StrictModel
from pipeline.values.scalar_bar import ScalarBarField

GRAY = parse_color("gray")
#: Most entries a colormap may have (``n_colors``, or an array's distinct values with ``categories``).
MAX_COLORS = 65536


class ColorMap(StrictModel):
    """``color: {array: NAME, cmap: viridis, ...}``: colour a surface by one of its arrays."""

    array: str = Field(description="point or cell array of the mesh")
    cmap: str = Field("viridis", description="a matplotlib colormap name")
    log_scale: bool = Field(False, description="map log10 of the values (VTK's log scale); the range must be positive")
    range: tuple[float, float] | None = Field(None, strict=False, description="[lo, hi]; omitted = the array's min/max")
    component: Literal["magnitude", 0, 1, 2] = Field("magnitude", description="for vector arrays")
    n_colors: int = Field(256, ge=2, le=MAX_COLORS, description="N, the colormap's number of entries")
    categories: bool = Field(False, description="N = the number of the array's distinct values (PyVista's categories=True)")
    nan_color: ColorField = Field(GRAY, description="the colour of NaN values")
    above_color: ColorField | None = Field(None, description="the colour of values above the range; omitted = the last entry")
    below_color: ColorField | None = Field(None, description="the colour of values below the range; omitted = the first entry")
    annotations: dict[float, str] = Field({}, strict=False, description="value: label, written on the scalar bar")
    scalar_bar: ScalarBarField = Field(False, description="draw PyVista's scalar bar of the unlit colormap")

    @field_validator("cmap")
    @classmethod
    def _known(cls, value: str) -> str:
        try:
            pv.LookupTable(value, n_values=2)
        except (ValueError, KeyError) as exc:
            raise ValueError(f"unknown colormap {value!r} (matplotlib's names, e.g. viridis, coolwarm)") from exc
        except ImportError as exc:  # PyVista's cmocean and colorcet colormaps need their package
            found = re.search(r"`([A-Za-z0-9_.-]+)`", str(exc))
            package = exc.name or (found[1] if found else "its package")
            raise ValueError(f"colormap {value!r} needs the package {package}, which is not installed "
                             f"(pip install {package})") from None
        return value

    @field_validator("range")
    @classmethod
    def _increasing(cls, value, info):
        if value is not None and not (np.isfinite(value).all() and value[0] < value[1]):
            raise ValueError(f"range must be two finite numbers lo < hi, got {list(value)}")
        if value is not None and info.data.get("log_scale") and value[0] <= 0:
            raise ValueError(f"log_scale maps log10 of the values: the range must be positive, got {list(value)}")
        return value

    @model_validator(mode="after")
    def _one_count(self):
        if self.categories and "n_colors" in self.model_fields_set:
            raise ValueError("give n_colors or categories (N = the number of distinct values), not both")
        return self

    def lookup_table(self, scalar_range: tuple[float, float]) -> pv.LookupTable:
        lut = pv.LookupTable(self.cmap, n_values=self.n_colors)
        lut.scalar_range = scalar_range
        lut.log_scale = self.log_scale
        lut.nan_color = self.nan_color.written
        if self.above_color is not None:
            lut.above_range_color = self.above_color.written
        if self.below_color is not None:
            lut.below_range_color = self.below_color.written
        if self.annotations:
            lut.annotations = self.annotations
        if self.component == "magnitude":
            lut.SetVectorModeToMagnitude()
        else:
            lut.SetVectorModeToComponent()
            lut.SetVectorComponent(self.component)
        return lut

    def entries(self) -> np.ndarray:
        """The N sRGB-encoded entries as VTK stores them (8 bits), ``(N, 3)`` in 0..1."""
        return np.asarray(pv.LookupTable(self.cmap, n_values=self.n_colors).values[:, :3], dtype=np.float64) / 255.0


def scalars(values: np.ndarray, component) -> np.ndarray:
    """The scalar of each row: the value itself, a vector's magnitude, or one component."""
    values = np.asarray(values, dtype=np.float64)
    if values.ndim == 1:
        return values
    if component == "magnitude":
        return np.linalg.norm(values, axis=1)
    return values[:, component]


def map_scalars(cmap: ColorMap, s: np.ndarray, scalar_range: tuple[float, float], color_space: str) -> np.ndarray:
    """``C_d`` ``(N, 3)`` in the shading colour space for scalars ``s`` (float64 reference lookup)."""
    s = np.asarray(s, dtype=np.float64)
    t, (lo, hi) = (_log10(s), np.log10(scalar_range)) if cmap.log_scale else (s, scalar_range)
    n = cmap.n_colors
    beyond = ((cmap.below_color, t < lo), (cmap.above_color, t > hi))
    t = np.nan_to_num(t, nan=lo, posinf=hi, neginf=lo)
    index = np.clip(np.floor((t - lo) / (hi - lo) * n), 0, n - 1).astype(int)
    encoded = cmap.entries()[index]
    for color, beyond in beyond:
        if color is not None:
            encoded[beyond] = color.pixel() / 255.0
    encoded[np.isnan(s)] = cmap.nan_color.pixel() / 255.0
    return srgb_to_linear(encoded) if color_space == "linear" else encoded


def _log10(s: np.ndarray) -> np.ndarray:
    """``log10 s``, and −∞ where ``s ≤ 0`` (below any positive range, as VTK's log scale takes it)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(s > 0, np.log10(np.where(s > 0, s, 1.0)), np.where(np.isnan(s), np.nan, -np.inf))


def array_problem(cmap: ColorMap, mesh: pv.DataSet) -> str | None:
    """Why ``mesh`` cannot be coloured by ``cmap`` (missing array, wrong component, no values), or None."""
    if cmap.array not in mesh.point_data and cmap.array not in mesh.cell_data:
        point, cell = (", ".join(arrays.keys()) or "none" for arrays in (mesh.point_data, mesh.cell_data))
        return f"the mesh has no point or cell array {cmap.array!r}; it has point arrays: {point}; cell arrays: {cell}"
    values = np.asarray(mesh.point_data[cmap.array] if cmap.array in mesh.point_data else mesh.cell_data[cmap.array])
    if values.dtype.kind not in "fiub":
        return f"array {cmap.array!r} is not numeric ({values.dtype})"
    width = 1 if values.ndim == 1 else values.shape[1]
    if cmap.component != "magnitude" and cmap.component >= width:
        return f"array {cmap.array!r} has {width} component(s); component {cmap.component} does not exist"
    s = scalars(values, cmap.component)
    finite = s[np.isfinite(s)]
    if finite.size == 0:
        return f"array {cmap.array!r} has no finite values"
    if cmap.range is None and finite.min() == finite.max():
        return f"array {cmap.array!r} is {finite.min():g} everywhere: give range: [lo, hi]"
    if cmap.range is None and cmap.log_scale and finite.min() <= 0:
        return (f"array {cmap.array!r} has values down to {finite.min():g}, and log_scale needs a positive range: "
                "give range: [lo, hi] with lo > 0")
    if cmap.categories and np.unique(s).size > MAX_COLORS:
        return f"array {cmap.array!r} has {np.unique(s).size} distinct values; categories colours at most {MAX_COLORS}"
    return None


def fitted(cmap: ColorMap, mesh: pv.DataSet) -> ColorMap:
    """``cmap`` with its range (given, or the finite min/max of the array's scalars on ``mesh``)
    and, with ``categories``, its N (the scalars' distinct values, NaN one of them as in
    PyVista's ``np.unique``) taken from ``mesh``."""
    values = mesh.point_data[cmap.array] if cmap.array in mesh.point_data else mesh.cell_data[cmap.array]
    s = scalars(values, cmap.component)
    finite = s[np.isfinite(s)]
    scalar_range = cmap.range if cmap.range is not None else (float(finite.min()), float(finite.max()))
    n_colors = int(np.unique(s).size) if cmap.categories else cmap.n_colors
    return cmap.model_copy(update={"range": scalar_range, "n_colors": n_colors})


def _diffuse_tag(value) -> str:
    return "map" if isinstance(value, (dict, ColorMap)) and (isinstance(value, ColorMap) or "array" in value) else "color"


#: A material's diffuse colour: a colour, or a colormap of one of the mesh's arrays.
DiffuseColor = Annotated[
    Union[Annotated[ColorMap, Tag("map")], Annotated[ColorField, Tag("color")]],
    Discriminator(_diffuse_tag),
]
