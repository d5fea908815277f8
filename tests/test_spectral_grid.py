"""The 1 nm rows of a range, as every spectral sum takes them from the samples at GRID."""
import numpy as np
import pytest

from pipeline.values.spectra import GRID, RANGE_LIMITS, VISIBLE, WAVELENGTHS, Bands, grid_rows


@pytest.mark.parametrize("lo, hi", [RANGE_LIMITS, VISIBLE, (300, 330), (361, 362), (700, 780)])
def test_grid_rows_are_the_range_lo_to_hi_both_included(lo, hi):
    np.testing.assert_array_equal(GRID[grid_rows(lo, hi)], np.arange(lo, hi + 1))


def test_the_visible_rows_are_the_visible_wavelengths_and_a_bands_take():
    np.testing.assert_array_equal(GRID[grid_rows(*VISIBLE)], WAVELENGTHS)
    np.testing.assert_array_equal(Bands(8, 400, 700).take(GRID), Bands(8, 400, 700).wavelengths)
