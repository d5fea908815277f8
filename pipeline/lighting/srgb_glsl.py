"""The sRGB decode in GLSL (IEC 61966-2-1), the twin of
:func:`pipeline.values.colors.srgb_to_linear` with the same threshold, written once for the
models that blend encoded values (gooch's tone space) and the composer's mapped and edge colours."""
from __future__ import annotations

from pipeline.values.colors import DECODE_THRESHOLD

#: ``vec3 sp_decode_srgb(vec3 c)``: guarded, as a model and the composer may both emit it in one stage.
SRGB_DECODE_GLSL = f"""\
#ifndef SP_DECODE_SRGB
#define SP_DECODE_SRGB
vec3 sp_decode_srgb(vec3 c) {{
  vec3 lo = c / 12.92;
  vec3 hi = pow((c + 0.055) / 1.055, vec3(2.4));
  return mix(hi, lo, vec3(lessThanEqual(c, vec3({DECODE_THRESHOLD:.9g}))));
}}
#endif
"""
