"""GLSL helpers shared by several shader units, each behind an include guard."""

# GLSL leaves pow(0, p) undefined (NaN on some drivers): make 0^0 = 1 and 0^p = 0 as NumPy does.
SAFE_POW_GLSL = """\
#ifndef SP_POW
#define SP_POW
float sp_pow(float x, float p) { return x > 0.0 ? pow(x, p) : (p == 0.0 ? 1.0 : 0.0); }
#endif
"""

# IEC 61966-2-1 sRGB encoding of a value already clamped to [0, 1].
SRGB_ENCODE_GLSL = """\
vec3 sp_encode_srgb(vec3 c) {
  vec3 lo = 12.92 * c;
  vec3 hi = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return mix(hi, lo, vec3(lessThanEqual(c, vec3(0.0031308))));
}
"""

# IEC 61966-2-1 sRGB decoding of mapped colours (VTK hands them over encoded, as its colormaps store them).
SRGB_DECODE_GLSL = """\
vec3 sp_decode_srgb(vec3 c) {
  vec3 lo = c / 12.92;
  vec3 hi = pow((c + 0.055) / 1.055, vec3(2.4));
  return mix(hi, lo, vec3(lessThanEqual(c, vec3(0.04045))));
}
"""
