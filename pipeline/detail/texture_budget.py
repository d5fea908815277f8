"""What one texture image may cost before its tables are made: each side within
:data:`~pipeline.files.image.MAX_IMAGE_SIDE` (its levels side by side must fit one GL table,
16384 texels wide), and :data:`BYTES_PER_TEXEL` for each level-0 texel within the memory this
process may still map (:func:`pipeline.files.checks.memory_left`) less :data:`GL_RESERVE`."""
from __future__ import annotations

from pipeline.files.checks import memory_left
from pipeline.files.image import MAX_IMAGE_SIDE

#: Address space a texture takes while it is shaded, per level-0 texel: its 8-bit texels (3),
#: the float32 table with its mip levels (2 × 12) and the driver's copy of the table, rounded up
#: (measured 2026-12-22, llvmpipe: a 4096² mipmapped texture raised the peak by 55 bytes a texel).
BYTES_PER_TEXEL = 64
#: Address space the GL context and its threads map after a pipeline file is validated, which a
#: texture's tables must leave (measured 2026-12-22, llvmpipe: 575 MiB for a small frame).
GL_RESERVE = 640 * 2**20


def check_texture_size(width: int, height: int, what: str) -> None:
    """``ValueError`` saying why a ``width × height`` texture cannot be shaded here."""
    if not (1 <= width <= MAX_IMAGE_SIDE and 1 <= height <= MAX_IMAGE_SIDE):
        raise ValueError(f"the {what} is {width} x {height} texels; each side must be 1 to {MAX_IMAGE_SIDE}")
    need, left = width * height * BYTES_PER_TEXEL, memory_left() - GL_RESERVE
    if need > left:
        raise ValueError(f"the {what} ({width} x {height} texels) needs {need // 2**20} MiB to shade, more than the "
                         f"{max(left, 0) // 2**20} MiB this process has left for it (beside the GL's {GL_RESERVE // 2**20} MiB)")
