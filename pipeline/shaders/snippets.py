"""GLSL helpers shared by several shader units, each behind an include guard."""
from __future__ import annotations

import numpy as np

from pipeline.colors import ENCODE_THRESHOLD, encode_output, srgb_to_linear

# GLSL leaves pow(0, p) undefined (NaN on some drivers): make 0^0 = 1 and 0^p = 0 as NumPy does.
SAFE_POW_GLSL = """\
#ifndef SP_POW
#define SP_POW
float sp_pow(float x, float p) { return x > 0.0 ? pow(x, p) : (p == 0.0 ? 1.0 : 0.0); }
#endif
"""

#: ``255 · (1.055 · c^(1/2.4) − 0.055) ≈ Σ w_i · c^e_i`` for e = 1, 1/2, 1/4, 1/8 (square roots
#: only), fitted minimax on [ENCODE_THRESHOLD, 1]: at most 0.012 from the curve (in 8-bit
#: units; tests/test_colors.py checks every float32 input), far inside the 0.25 the
#: correction below allows.
SRGB_APPROX_WEIGHTS = (-4.4788777876084485, 163.8043373886548, 181.58680028086852, -85.90124604009812)


def srgb_code_steps() -> np.ndarray:
    """``(256,) float32``: entry j is the smallest float32 linear value whose exact 8-bit code
    (:func:`pipeline.colors.encode_output`, float64) is at least j + 1; entry 255 is 2 (none)."""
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
    """A GLSL literal that reads back as exactly ``x`` rounded to float32 (9 significant digits)."""
    text = f"{float(np.float32(x)):.9g}"
    return text if any(ch in text for ch in ".e") else text + ".0"


# IEC 61966-2-1 sRGB encoding of a value already clamped to [0, 1], rounded exactly as the
# float64 curve rounds to 8 bits (pow() in float32 does not: near code boundaries it can be
# a level off). An estimate `a` of 255·encode(c) within 0.25 gives code floor(a + 0.25) or
# one more; which of the two is one comparison with the float32 where the next code starts.
# The estimate uses square roots only; below the threshold the curve is linear. The result
# k/255 is written to the 8-bit target as exactly k.
SRGB_ENCODE_GLSL = (
    "const float sp_srgb_steps[256] = float[256]("
    + ", ".join(glsl_float(s) for s in srgb_code_steps())
    + ");\n"
    + """\
vec3 sp_encode_srgb(vec3 c) {
  vec3 s1 = sqrt(c);
  vec3 s2 = sqrt(s1);
  vec3 s3 = sqrt(s2);
  vec3 a = %s * c + %s * s1 + %s * s2 + %s * s3;
  a = mix(a, %s * c, lessThanEqual(c, vec3(%s)));
  ivec3 j = clamp(ivec3(a + 0.25), 0, 255);
  vec3 next = vec3(sp_srgb_steps[j.r], sp_srgb_steps[j.g], sp_srgb_steps[j.b]);
  return (vec3(j) + vec3(greaterThanEqual(c, next))) / 255.0;
}
""" % (*(glsl_float(w) for w in SRGB_APPROX_WEIGHTS), glsl_float(255.0 * 12.92), glsl_float(ENCODE_THRESHOLD))
)

# IEC 61966-2-1 sRGB decoding of mapped colours (VTK hands them over encoded, as its colormaps store them).
SRGB_DECODE_GLSL = """\
vec3 sp_decode_srgb(vec3 c) {
  vec3 lo = c / 12.92;
  vec3 hi = pow((c + 0.055) / 1.055, vec3(2.4));
  return mix(hi, lo, vec3(lessThanEqual(c, vec3(0.04045))));
}
"""
