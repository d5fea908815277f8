"""Names from a file as they are drawn or printed: control characters shown as escapes."""
from __future__ import annotations


def printable(text: str) -> str:
    """``text`` with each character that is not printable (a bell, an escape, a tab, a newline)
    written as its Python escape (``\\x07``, ``\\x1b``, ``\\t``): fonts have no glyph for them
    (matplotlib warns) and a terminal would act on them."""
    return "".join(ch if ch.isprintable() else repr(ch)[1:-1] for ch in text)
