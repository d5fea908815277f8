"""Colour conventions (docs/README.md#colours) against values computed here from the IEC 61966-2-1 formulas."""
import numpy as np
import pytest

from pipeline.values.colors import (
    encode_output,
    linear_to_srgb,
    parse_color,
    srgb_to_linear,
)


def iec_decode(c):
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def iec_encode(c):
    return 12.92 * c if c <= 0.0031308 else 1.055 * c ** (1 / 2.4) - 0.055


@pytest.mark.parametrize("value", [0.0, 0.02, 0.04045, 0.2, 0.5, 0.735, 1.0])
def test_srgb_curve_matches_iec_formula(value):
    # 2e-9 apart at exactly 0.04045, where colour-science takes the power branch.
    assert srgb_to_linear(value) == pytest.approx(iec_decode(value), abs=1e-8)
    assert linear_to_srgb(value) == pytest.approx(iec_encode(value), abs=1e-12)


def test_names_hex_and_triples_are_srgb_encoded():
    tan = parse_color("tan")  # CSS tan = #d2b48c
    assert tan.encoded == pytest.approx((210 / 255, 180 / 255, 140 / 255))
    assert tan.linear == pytest.approx(tuple(iec_decode(c / 255) for c in (210, 180, 140)))
    assert parse_color("#ff8800").encoded == pytest.approx((1.0, 136 / 255, 0.0))
    assert parse_color([0.5, 0.5, 0.5]).linear == pytest.approx((0.21404114,) * 3, abs=1e-8)


def test_blackbody_has_unit_luminance_and_warm_is_red():
    warm = np.array(parse_color({"temperature": 2000}).linear)
    cool = np.array(parse_color({"temperature": 12000}).linear)
    rec709_y = np.array([0.2126, 0.7152, 0.0722])  # sRGB primaries' luminance weights
    assert warm @ rec709_y == pytest.approx(1.0, abs=2e-3)
    assert cool @ rec709_y == pytest.approx(1.0, abs=2e-3)
    assert warm[0] > warm[1] > warm[2]
    assert cool[2] > cool[0]


@pytest.mark.parametrize("bad, words", [
    ("notacolour", "unknown colour"),
    ([1, 2, 3], "0..1"),
    ([0.1, 0.2], "three numbers"),
    ({"temperature": 10}, "between"),
    ({"kelvin": 3000}, "temperature"),
    ("#12345", r"six digits, '#rrggbb', got '#12345' \(5 digits\)"),  # PyVista would read '#123450'
    ("#1234567", r"six digits.*7 digits"),  # and '#123456' at alpha 7
    ("#12345678", r"six digits.*8 digits"),  # an alpha the surface would drop
])
def test_bad_colours_say_what_was_expected(bad, words):
    with pytest.raises(ValueError, match=words):
        parse_color(bad)


def test_output_is_clamped_encoded_and_rounded():
    out = encode_output(np.array([[-0.5, 0.3, 7.0]]), "linear")
    assert out.tolist() == [[0, round(iec_encode(0.3) * 255), 255]]
    assert encode_output(np.array([[0.5, 0.2, np.nan]]), "display").tolist() == [[128, 51, 0]]


def test_srgb_curve_equals_colour_science_over_a_dense_sweep():
    """Independent check of the NumPy curve: colour-science's cctf, bit for bit, on 2M values
    across both branches, their thresholds and the odd extension below 0."""
    from pipeline.values.lazy_colour import colour_science

    colour = colour_science()
    values = np.concatenate([np.linspace(-0.1, 1.2, 2_000_001), np.nextafter(0.0031308, [-1, 0, 2]),
                             np.nextafter(0.04045, [-1, 0, 2]), np.nextafter(12.92 * 0.0031308, [-1, 0, 2])])
    assert np.array_equal(linear_to_srgb(values), colour.cctf_encoding(values, function="sRGB"))
    assert np.array_equal(srgb_to_linear(values), colour.cctf_decoding(values, function="sRGB"))


def test_a_hex_typo_in_a_file_is_a_located_error_from_the_cli(tmp_path, capsys):
    from pipeline.cli import main

    (tmp_path / "scene.yaml").write_text("objects:\n  - source: {primitive: sphere}\n    material: {model: lambert, color: '#12345'}\n")
    assert main(["validate", str(tmp_path / "scene.yaml")]) == 2
    err = capsys.readouterr().err
    assert "objects[0].material.color" in err and "six digits" in err and err.count("\n") == 1


def test_an_out_of_gamut_blackbody_is_encoded_from_its_clipped_linear_value():
    """1000 K lies outside sRGB (negative blue in linear): its encoded form is IEC's encode of
    the clipped value, 0 for that channel, never a negative display value."""
    color = parse_color({"temperature": 1000})
    assert min(color.linear) < 0
    expected = [iec_encode(max(c, 0.0)) for c in color.linear]
    np.testing.assert_allclose(color.encoded, expected, atol=1e-12)
