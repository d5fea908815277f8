"""GLSL the composer emits around the models' and lights' units: the safe ``pow``, the exact
sRGB encode, and GLSL float literals (the decode is :mod:`pipeline.lighting.srgb_glsl`)."""
from __future__ import annotations

import numpy as np

from pipeline.values.colors import encode_output, srgb_to_linear

# GLSL leaves pow(0, p) undefined (NaN on some drivers): make 0^0 = 1 and 0^p = 0 as NumPy does.
SAFE_POW_GLSL = "float sp_pow(float x, float p) { return x > 0.0 ? pow(x, p) : (p == 0.0 ? 1.0 : 0.0); }\n"


def srgb_code_steps() -> np.ndarray:
    """``(256,) float32``: entry j is the smallest float32 linear value whose exact 8-bit code
    (:func:`pipeline.values.colors.encode_output`, float64) is at least j + 1; entry 255 is 2 (none)."""
    j = np.arange(255)
    step = srgb_to_linear((j + 0.5) / 255.0).astype(np.float32)
    code = lambda c: encode_output(c.astype(np.float64), "linear").astype(np.int64)  # noqa: E731
    for _ in range(8):  # the float32 nearest the real step is at most an ulp or two off
        low = code(step) < j + 1
        step = np.where(low, np.nextafter(step, np.float32(2)), step)
        high = code(np.nextafter(step, np.float32(0))) >= j + 1
        step = np.where(high & ~low, np.nextafter(step, np.float32(0)), step)
        if not (low.any() or high.any()):
            break
    return np.append(step, np.float32(2.0))


def glsl_float(x: float) -> str:
    """A GLSL literal that reads back as exactly ``x`` rounded to float32 (9 significant digits);
    ``ValueError`` for one float32 does not hold (GLSL has no literal for NaN or infinity)."""
    if not abs(float(x)) <= float(np.finfo(np.float32).max):
        raise ValueError(f"{x!r} is not a finite float32: it has no GLSL literal")
    text = f"{float(np.float32(x)):.9g}"
    return text if any(ch in text for ch in ".e") else text + ".0"


#: The float32 bit patterns from 2^-14 up to 1.0 in buckets of 2^16 (the exponent and the top
#: 7 mantissa bits): each bucket spans at most 1/128 of its value, which the curve crosses in
#: at most 0.88 of a code (its steepest, 255·1.055/2.4 codes per unit of ln c, is at c = 1), so
#: a bucket holds at most one code step. Below 2^-14 every code is 0 (the first step is 1.5e-4).
SRGB_BUCKET_SHIFT = 16
SRGB_FIRST_BUCKET = 113 << 7  # the exponent field of 2^-14, then 7 mantissa bits
SRGB_BUCKETS = (int(np.float32(1.0).view(np.uint32)) >> SRGB_BUCKET_SHIFT) - SRGB_FIRST_BUCKET + 1


def srgb_code_buckets() -> np.ndarray:
    """``(SRGB_BUCKETS,) int64``: bucket i's exact 8-bit code at its first bit pattern, plus
    ``256 ×`` the low 16 bits of the step inside it (2^16 where none is), where the next code
    starts. Raises ``AssertionError`` if a bucket held two steps or one at its first pattern."""
    mask = (1 << SRGB_BUCKET_SHIFT) - 1
    steps = srgb_code_steps()[:255].view(np.uint32).astype(np.int64)
    first = ((np.arange(SRGB_BUCKETS) + SRGB_FIRST_BUCKET) << SRGB_BUCKET_SHIFT).astype(np.uint32).view(np.float32)
    code = encode_output(first.astype(np.float64), "linear").astype(np.int64)
    bucket = (steps >> SRGB_BUCKET_SHIFT) - SRGB_FIRST_BUCKET
    assert bucket.min() > 0 and np.all(np.diff(bucket) > 0) and np.all(steps & mask), "a bucket holds two steps"
    low = np.full(SRGB_BUCKETS, 1 << SRGB_BUCKET_SHIFT, dtype=np.int64)
    low[bucket] = steps & mask
    return code + (low << 8)


# IEC 61966-2-1 sRGB encoding of a value already clamped to [0, 1], rounded exactly as the
# float64 curve rounds to 8 bits (pow() in float32 does not: near code boundaries it can be
# a level off). The value's bit pattern picks its bucket (one table read), whose entry holds
# the code where the bucket starts and where in it the next code starts: the code is one
# comparison of the pattern's low bits away. No arithmetic on the value itself, so no
# rounding; -0.0 and patterns below 2^-14 fall in bucket 0 (code 0). The result k/255 is
# written to the 8-bit target as exactly k. floatBitsToInt needs GLSL 3.30 or
# SRGB_ENCODE_EXTENSION (VTK writes #version 150). The table is a uniform with an
# initializer, not a const array: Mesa compiles a const int[1793] in 0.35 s more per shader,
# the uniform in no measurable time. It takes 1793 default-block uniform components
# (desktop drivers give 4096 or more when they pack scalar arrays, as Mesa does).
SRGB_ENCODE_EXTENSION = "GL_ARB_shader_bit_encoding"
SRGB_ENCODE_GLSL = (
    f"uniform int sp_srgb_buckets[{SRGB_BUCKETS}] = int[{SRGB_BUCKETS}]("
    + ", ".join(str(int(e)) for e in srgb_code_buckets())
    + ");\n"
    + f"""\
vec3 sp_encode_srgb(vec3 c) {{
  ivec3 b = floatBitsToInt(c);
  ivec3 i = clamp((b >> {SRGB_BUCKET_SHIFT}) - {SRGB_FIRST_BUCKET}, 0, {SRGB_BUCKETS - 1});
  ivec3 e = ivec3(sp_srgb_buckets[i.r], sp_srgb_buckets[i.g], sp_srgb_buckets[i.b]);
  return vec3((e & 255) + ivec3(greaterThanEqual(b & {(1 << SRGB_BUCKET_SHIFT) - 1}, e >> 8))) / 255.0;
}}
"""
)
