"""How the example data sets beside this script were made (they are committed, so the examples
render from a fresh clone; run this to make them again):

- ``hills.vtp``: PyVista's random hills, with their height as point array ``height``;
- ``beam.vtu``: a hexahedral cantilever beam (PyVista's ``hexbeam``) with point array
  ``displacement``: Euler–Bernoulli deflection under a tip load, ``w(x) = P x²(3L − x)/(6EI)``
  (vectors along −z, P/(6EI) = 0.01 per unit length³), and the points moved by it;
- ``blobs.vti``: a 64³ image volume of ``field``, a smooth sum of three Gaussian blobs, whose
  isosurface ``configs/isosurface.yaml`` pulls out;
- ``wavelet.vti``: VTK's wavelet source (``pv.Wavelet``, 21³ points, point array ``RTData``)
  with its gradient as point array ``gradient`` (VTK's gradient filter), for
  ``configs/clipped_warped_glyphs.yaml``.

Run: ``python configs/data/make_data.py``.
"""
from pathlib import Path

import numpy as np
import pyvista as pv
from pyvista import examples

HERE = Path(__file__).parent


def hills() -> pv.PolyData:
    mesh = examples.load_random_hills()
    out = pv.PolyData(mesh.points, mesh.faces)
    out.point_data["height"] = np.asarray(mesh.points[:, 2], dtype=np.float64)
    return out


def beam() -> pv.UnstructuredGrid:
    grid = examples.load_hexbeam()
    grid.clear_data()
    x = grid.points[:, 2] - grid.points[:, 2].min()  # the beam runs along z, clamped at z = 0
    length = x.max()
    w = 0.01 * x**2 * (3 * length - x)
    displacement = np.zeros_like(grid.points)
    displacement[:, 0] = -w
    grid.point_data["displacement"] = displacement
    grid.points = grid.points + displacement
    return grid


def blobs() -> pv.ImageData:
    n = 64
    volume = pv.ImageData(dimensions=(n, n, n), spacing=(2 / (n - 1),) * 3, origin=(-1, -1, -1))
    p = volume.points
    centres = np.array([[-0.35, 0.0, 0.0], [0.35, 0.1, 0.05], [0.0, 0.45, -0.1]])
    field = sum(np.exp(-np.sum((p - c) ** 2, axis=1) / 0.08) for c in centres)
    volume.point_data["field"] = field.astype(np.float32)
    return volume


def wavelet() -> pv.ImageData:
    return pv.Wavelet().compute_derivative(scalars="RTData", gradient="gradient")


def main() -> None:
    hills().save(HERE / "hills.vtp")
    beam().save(HERE / "beam.vtu")
    blobs().save(HERE / "blobs.vti")
    wavelet().save(HERE / "wavelet.vti")


if __name__ == "__main__":
    main()
