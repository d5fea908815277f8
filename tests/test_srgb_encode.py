"""The shader's sRGB encoding gives exactly the 8-bit codes of the float64 IEC 61966-2-1 curve.

The GLSL estimates 255·encode(c) with square roots, then settles each code with one
comparison against the float32 where the next code starts. It is exact when (1) those
steps are the true code boundaries and (2) the estimate is within 0.25 of the curve.
"""
import numpy as np

import pipeline
from pipeline.colors import ENCODE_THRESHOLD, encode_output, linear_to_srgb, srgb_to_linear
from pipeline.shaders.snippets import SRGB_APPROX_WEIGHTS, srgb_code_steps


def code(c: np.ndarray) -> np.ndarray:
    return encode_output(np.asarray(c, dtype=np.float64), "linear").astype(np.int64)


def glsl_estimate(c: np.ndarray) -> np.ndarray:
    """sp_encode_srgb's estimate of 255·encode(c), step by step in float32."""
    w = np.array(SRGB_APPROX_WEIGHTS, dtype=np.float32)
    s1 = np.sqrt(c)
    s2 = np.sqrt(s1)
    s3 = np.sqrt(s2)
    a = w[0] * c + w[1] * s1 + w[2] * s2 + w[3] * s3
    return np.where(c <= np.float32(ENCODE_THRESHOLD), np.float32(255 * 12.92) * c, a)


def test_steps_are_where_the_exact_codes_change():
    steps = srgb_code_steps()
    j = np.arange(255)
    assert code(steps[:255]).tolist() == (j + 1).tolist()
    assert code(np.nextafter(steps[:255], np.float32(0))).tolist() == j.tolist()
    assert steps[255] > 1


def test_estimate_and_codes_over_float32_inputs():
    """Every 61st float32 in [0, 1] (17 million values, every binade): the estimate is within
    0.25 of the curve and the shader's code is the float64 curve's. (The whole range, all
    1.07e9 values, gives the same: 0 differences, worst estimate error 0.0114.)"""
    steps = srgb_code_steps()
    last = int(np.float32(1.0).view(np.uint32))
    for start in range(0, last + 1, 1 << 26):
        c = np.arange(start, min(start + (1 << 26), last + 1), 61, dtype=np.uint32).view(np.float32)
        a = glsl_estimate(c)
        exact = 255.0 * linear_to_srgb(c.astype(np.float64))
        assert np.abs(a - exact).max() < 0.25
        j = np.clip((a + np.float32(0.25)).astype(np.int64), 0, 255)
        assert np.array_equal(j + (c >= steps[j]), code(c))


def test_gpu_writes_the_exact_code_on_both_sides_of_every_step():
    """Unlit squares whose linear colours are each step and the float32 just below it."""
    steps = srgb_code_steps()[:255]
    targets = np.concatenate([steps, np.nextafter(steps, np.float32(0))])
    targets = np.concatenate([targets, np.zeros(-len(targets) % 3, np.float32)])
    written = linear_to_srgb(targets.astype(np.float64))  # as a user writes the colour
    for i, want in enumerate(targets):  # nudge until the decoded float32 is exactly the target
        while np.float32(srgb_to_linear(written[i])) != want:
            written[i] = np.nextafter(written[i], 2.0 if np.float32(srgb_to_linear(written[i])) < want else -1.0)
    colours, n, cols = written.reshape(-1, 3), len(targets) // 3, 20
    rows = -(-n // cols)
    centre = [(cols - 1) / 2, -(rows - 1) / 2]
    scene = pipeline.load({
        "render": {"size": [cols * 8, rows * 8], "background": "black"},
        "camera": {"position": centre + [10], "focal_point": centre + [0], "projection": "parallel", "parallel_scale": rows / 2},
        "objects": [{"source": {"primitive": "plane", "size": 0.9, "resolution": 1},
                     "transform": {"translate": [i % cols, -(i // cols), 0]},
                     "material": {"model": "unlit", "color": [float(x) for x in colours[i]]}} for i in range(n)],
    })
    image = scene.render()
    got = np.array([image[(i // cols) * 8 + 4, (i % cols) * 8 + 4] for i in range(n)])
    assert np.array_equal(got, code(targets.reshape(-1, 3)))
