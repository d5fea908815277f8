"""The pixels an object's ΔE00 is taken over, and the three figures it is summed up in, as
compare, compare's spectral and texture reports and tune count them."""
import numpy as np

from pipeline.reference.metric import MARGIN, interior, summary


def test_interior_is_two_pixels_inside_the_object_and_off_the_overlays():
    owner = np.full((20, 30), -1)
    owner[2:12, 3:13] = 0  # a 10 x 10 square
    owner[2:12, 13:23] = 1  # its neighbour, sharing an edge
    overlay = np.zeros(owner.shape, dtype=bool)
    overlay[5, 6] = True  # one edge-line pixel over object 0
    assert MARGIN == 2
    inside = interior(owner, 0, overlay)
    expected = np.zeros(owner.shape, dtype=bool)
    expected[4:10, 5:11] = True  # 6 x 6: two pixels in from each side, the shared one too
    expected[5, 6] = False
    np.testing.assert_array_equal(inside, expected)
    assert interior(owner, 1, overlay).sum() == 36
    assert not interior(owner, 2, overlay).any()


def test_summary_is_mean_p95_max_and_zeros_for_no_pixels():
    assert summary(np.arange(21.0)) == (10.0, 19.0, 20.0)
    assert summary(np.zeros(0)) == (0.0, 0.0, 0.0)
