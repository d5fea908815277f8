"""The pixels an object's ΔE00 is taken over, and the three figures it is summed up in, as
compare, compare's spectral and texture reports and tune count them."""
import numpy as np

from pipeline.reference.metric import MARGIN, ciede2000, delta_e, interior, lab, summary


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


#: Sharma, Wu & Dalal (2005), "The CIEDE2000 color-difference formula: implementation notes,
#: supplementary test data, and mathematical observations", Table 1: L*a*b* pairs and ΔE00.
SHARMA_2005 = [
    ((50.0000, 2.6772, -79.7751), (50.0000, 0.0000, -82.7485), 2.0425),
    ((50.0000, 3.1571, -77.2803), (50.0000, 0.0000, -82.7485), 2.8615),
    ((50.0000, 2.8361, -74.0200), (50.0000, 0.0000, -82.7485), 3.4412),
    ((50.0000, -1.3802, -84.2814), (50.0000, 0.0000, -82.7485), 1.0000),
    ((50.0000, -1.1848, -84.8006), (50.0000, 0.0000, -82.7485), 1.0000),
    ((50.0000, -0.9009, -85.5211), (50.0000, 0.0000, -82.7485), 1.0000),
    ((50.0000, 0.0000, 0.0000), (50.0000, -1.0000, 2.0000), 2.3669),
    ((50.0000, -1.0000, 2.0000), (50.0000, 0.0000, 0.0000), 2.3669),
    ((50.0000, 2.4900, -0.0010), (50.0000, -2.4900, 0.0009), 7.1792),
    ((50.0000, 2.4900, -0.0010), (50.0000, -2.4900, 0.0010), 7.1792),
    ((50.0000, 2.4900, -0.0010), (50.0000, -2.4900, 0.0011), 7.2195),
    ((50.0000, 2.4900, -0.0010), (50.0000, -2.4900, 0.0012), 7.2195),
    ((50.0000, -0.0010, 2.4900), (50.0000, 0.0009, -2.4900), 4.8045),
    ((50.0000, -0.0010, 2.4900), (50.0000, 0.0010, -2.4900), 4.8045),
    ((50.0000, -0.0010, 2.4900), (50.0000, 0.0011, -2.4900), 4.7461),
    ((50.0000, 2.5000, 0.0000), (50.0000, 0.0000, -2.5000), 4.3065),
    ((50.0000, 2.5000, 0.0000), (73.0000, 25.0000, -18.0000), 27.1492),
    ((50.0000, 2.5000, 0.0000), (61.0000, -5.0000, 29.0000), 22.8977),
    ((50.0000, 2.5000, 0.0000), (56.0000, -27.0000, -3.0000), 31.9030),
    ((50.0000, 2.5000, 0.0000), (58.0000, 24.0000, 15.0000), 19.4535),
    ((50.0000, 2.5000, 0.0000), (50.0000, 3.1736, 0.5854), 1.0000),
    ((50.0000, 2.5000, 0.0000), (50.0000, 3.2972, 0.0000), 1.0000),
    ((50.0000, 2.5000, 0.0000), (50.0000, 1.8634, 0.5757), 1.0000),
    ((50.0000, 2.5000, 0.0000), (50.0000, 3.2592, 0.3350), 1.0000),
    ((60.2574, -34.0099, 36.2677), (60.4626, -34.1751, 39.4387), 1.2644),
    ((63.0109, -31.0961, -5.8663), (62.8187, -29.7946, -4.0864), 1.2630),
    ((61.2901, 3.7196, -5.3901), (61.4292, 2.2480, -4.9620), 1.8731),
    ((35.0831, -44.1164, 3.7933), (35.0232, -40.0716, 1.5901), 1.8645),
    ((22.7233, 20.0904, -46.6940), (23.0331, 14.9730, -42.5619), 2.0373),
    ((36.4612, 47.8580, 18.3852), (36.2715, 50.5065, 21.2231), 1.4146),
    ((90.8027, -2.0831, 1.4410), (91.1528, -1.6435, 0.0447), 1.4441),
    ((90.9257, -0.5406, -0.9208), (88.6381, -0.8985, -0.7239), 1.5381),
    ((6.7747, -0.2908, -2.4247), (5.8714, -0.0985, -2.2286), 0.6377),
    ((2.0776, 0.0795, -1.1350), (0.9033, -0.0636, -0.5514), 0.9082),
]


def test_ciede2000_gives_sharma_wu_and_dalals_published_differences():
    a, b, expected = (np.array(column, dtype=np.float64) for column in zip(*SHARMA_2005))
    np.testing.assert_allclose(ciede2000(a, b), expected, atol=5e-5)  # the table's four decimals


def test_lab_of_8_bit_srgb_is_the_published_d65_values():
    """White is L* 100; sRGB red (255, 0, 0) is L*a*b* (53.24, 80.09, 67.20) and mid grey 128
    is L* 53.59 (the sRGB decode, then CIE 1976 L*a*b* under D65: Lindbloom's tables)."""
    got = lab(np.array([[255, 255, 255], [255, 0, 0], [128, 128, 128]]))
    np.testing.assert_allclose(got[0], [100.0, 0.0, 0.0], atol=0.01)
    np.testing.assert_allclose(got[1], [53.24, 80.09, 67.20], atol=0.05)  # colour-science derives its matrix: +0.02
    np.testing.assert_allclose(got[2], [53.59, 0.0, 0.0], atol=0.02)
    assert delta_e(np.array([255, 0, 0]), np.array([255, 0, 0])) == 0.0
