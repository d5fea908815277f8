"""The shader's sRGB encoding gives exactly the 8-bit codes of the float64 IEC 61966-2-1 curve.

The GLSL reads the entry of the value's bit-pattern bucket: the code where the bucket starts
and where in it the next code starts. It is exact when (1) the steps are the true code
boundaries, (2) no bucket holds two of them and (3) each entry's code is the curve's at its
bucket's first pattern: the curve is monotone, so every pattern in the bucket then has the
entry's code or, from the step on, one more. The emulation below is the GLSL's integer
arithmetic, bit for bit.
"""
import numpy as np

import pipeline
from pipeline.shaders.snippets import (
    SRGB_BUCKET_SHIFT,
    SRGB_BUCKETS,
    SRGB_FIRST_BUCKET,
    srgb_code_buckets,
    srgb_code_steps,
)
from pipeline.values.colors import encode_output, linear_to_srgb, srgb_to_linear


def code(c: np.ndarray) -> np.ndarray:
    return encode_output(np.asarray(c, dtype=np.float64), "linear").astype(np.int64)


def glsl_codes(c: np.ndarray) -> np.ndarray:
    """sp_encode_srgb's code for float32 values ``c``, in the GLSL's int32 arithmetic."""
    b = np.asarray(c, dtype=np.float32).view(np.int32).astype(np.int64)
    entry = srgb_code_buckets()[np.clip((b >> SRGB_BUCKET_SHIFT) - SRGB_FIRST_BUCKET, 0, SRGB_BUCKETS - 1)]
    return (entry & 255) + ((b & ((1 << SRGB_BUCKET_SHIFT) - 1)) >= (entry >> 8))


def test_steps_are_where_the_exact_codes_change():
    steps = srgb_code_steps()
    j = np.arange(255)
    assert code(steps[:255]).tolist() == (j + 1).tolist()
    assert code(np.nextafter(steps[:255], np.float32(0))).tolist() == j.tolist()
    assert steps[255] > 1


def test_each_bucket_holds_at_most_one_step_and_starts_at_the_curves_code():
    steps = srgb_code_steps()[:255].view(np.uint32).astype(np.int64)
    buckets = (steps >> SRGB_BUCKET_SHIFT) - SRGB_FIRST_BUCKET
    assert buckets.min() > 0 and len(set(buckets.tolist())) == 255
    first = ((np.arange(SRGB_BUCKETS) + SRGB_FIRST_BUCKET) << SRGB_BUCKET_SHIFT).astype(np.uint32).view(np.float32)
    assert np.array_equal(srgb_code_buckets() & 255, code(first))
    assert np.float32(1.0).view(np.uint32) >> SRGB_BUCKET_SHIFT == SRGB_FIRST_BUCKET + SRGB_BUCKETS - 1
    assert srgb_code_buckets().max() < 2**31  # an int literal


def test_codes_over_float32_inputs():
    """Every 61st float32 in [0, 1] (17 million values, every binade), both sides of every
    step, -0.0, the smallest subnormal and 1.0: the shader's code is the float64 curve's."""
    last = int(np.float32(1.0).view(np.uint32))
    steps = srgb_code_steps()[:255]
    special = np.array([-0.0, np.float32(1e-45), 2.0**-14, 1.0], dtype=np.float32)
    assert np.array_equal(glsl_codes(steps), code(steps))
    assert np.array_equal(glsl_codes(np.nextafter(steps, np.float32(0))), code(np.nextafter(steps, np.float32(0))))
    assert glsl_codes(special).tolist() == [0, 0, 0, 255]
    for start in range(0, last + 1, 1 << 26):
        c = np.arange(start, min(start + (1 << 26), last + 1), 61, dtype=np.uint32).view(np.float32)
        assert np.array_equal(glsl_codes(c), code(c))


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
