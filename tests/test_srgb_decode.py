"""The shader's one sRGB decode (mapped colours, Gooch's tone space) takes the straight segment
up to the decode threshold (encoded 0.04045), not the encode one (linear 0.0031308): an
encoded value between the two decodes to ``c / 12.92`` on screen."""
import numpy as np
import pytest

import pipeline

#: Encoded values between the two thresholds: a gray colormap's entry 5 and a Gooch yellow.
GRAY_ENTRY, YELLOW = 5, 0.02
assert 0.0031308 < GRAY_ENTRY / 255 < 0.04045 and 0.0031308 < YELLOW < 0.04045


def decode(c: float) -> float:
    """IEC 61966-2-1, written out."""
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def code(linear: float) -> int:
    encoded = 12.92 * linear if linear <= 0.0031308 else 1.055 * linear ** (1 / 2.4) - 0.055
    return int(np.rint(255 * min(encoded, 1.0)))


def plane(material: dict, **obj) -> dict:
    """A unit plane facing the camera, filling the view, lit head-on."""
    return {"render": {"size": [48, 48], "background": "black"},
            "camera": {"position": [0, 0, 2], "focal_point": [0, 0, 0], "projection": "parallel", "parallel_scale": 0.25},
            "lights": [{"type": "directional", "direction": [0, 0, -1], "intensity": obj.pop("intensity", 1.0)}],
            "objects": [{"source": {"primitive": "plane", "size": 1}, "edges": {"silhouette": False, "crease": False},
                         "material": material, **obj}]}


def gray_entry(model: str, **material) -> dict:
    """Colour by a constant array that every point maps to entry ``GRAY_ENTRY`` of 256 gray ones."""
    lo = -(GRAY_ENTRY + 0.5) * 2  # the array's 0..1 lies in [5.5, 6) entries of a 512-wide range
    return {"model": model, "color": {"array": "elevation", "cmap": "gray", "range": [lo, lo + 512]}, **material}


ELEVATION = [{"elevation": {"low": [0, 0, 0], "high": [0, 0, 1]}}]


@pytest.mark.parametrize("model, intensity", [("unlit", 1.0), ("lambert", 100.0)])
def test_a_mapped_colour_between_the_thresholds_decodes_on_the_straight_segment(model, intensity):
    image = pipeline.load(plane(gray_entry(model), filters=ELEVATION, intensity=intensity)).render()
    expected = code(intensity * decode(GRAY_ENTRY / 255))
    assert expected != code(intensity * ((GRAY_ENTRY / 255 + 0.055) / 1.055) ** 2.4)  # the power branch differs
    assert np.abs(image[..., :3].astype(int) - expected).max() <= (0 if model == "unlit" else 1)


def test_a_gooch_tone_between_the_thresholds_decodes_on_the_straight_segment():
    """Black C_d, head-on (t = 1): the pixel is the warm tone (y, y, 0) decoded from the tone space."""
    material = {"model": "gooch", "color": "black", "blue": 0.0, "yellow": YELLOW, "tone_space": "display"}
    image = pipeline.load(plane(material)).render()
    expected = code(decode(YELLOW))
    assert expected != code(((YELLOW + 0.055) / 1.055) ** 2.4)
    assert (image[..., 0] == expected).all() and (image[..., 1] == expected).all() and (image[..., 2] == 0).all()
