"""What every check of a user file shares: regular files only, bounded reads, and a header's
promise held against the file's size and this machine's memory.

VTK's PLY, legacy and XML readers (and pymeshlab's OFF reader) trust their headers: a header
claiming 2e9 faces aborts (``bad_alloc``) and a legacy ``.vtk`` declaring 2e9 points allocates
them (measured 2026-12-14, VTK 9.7.2). The format checks (``*_checks`` modules) read the file
themselves, bounded by its real size, and raise :class:`FileCheckError` saying what is wrong.
"""
from __future__ import annotations

import os
import resource
import stat
from pathlib import Path


#: Largest pipeline file read (a scene description; meshes live in their own files).
MAX_PIPELINE_FILE_BYTES = 4 * 2**20
#: zlib's largest compression ratio: an XML file's compressed data cannot hold more than this.
MAX_COMPRESSION_RATIO = 1032
#: A reader needs several times the bytes a header promises (its arrays, then VTK's copies).
READER_MEMORY_FACTOR = 4


class FileCheckError(ValueError):
    """A file that must not be handed to a reader; the message says why (the caller names the file)."""


class FileMissing(FileCheckError):
    """The file does not exist."""


def regular_file_size(path: Path, what: str = "file") -> int:
    """The size of ``path``, a regular file (symlinks followed); else :class:`FileCheckError`.

    Refuses directories, devices (``/dev/zero`` would be read without end), FIFOs (a read
    would block) and symlink loops.
    """
    try:
        st = os.stat(path)
    except FileNotFoundError:
        raise FileMissing(f"{what} not found") from None
    except OSError as exc:  # ELOOP (a symlink loop), EACCES, ENAMETOOLONG, ...
        raise FileCheckError(f"cannot open the {what}: {exc.strerror or exc}") from None
    except UnicodeEncodeError:  # a lone surrogate that is no undecodable byte (os.fsencode fails)
        raise FileCheckError(f"the {what}'s name holds a character this file system cannot encode") from None
    except ValueError:  # the OS cannot even be asked
        raise FileCheckError(f"the {what}'s name contains a NUL byte") from None
    if stat.S_ISDIR(st.st_mode):
        raise FileCheckError(f"the {what} is a directory")
    if not stat.S_ISREG(st.st_mode):
        raise FileCheckError(f"the {what} is not a regular file (a device, FIFO or socket)")
    return st.st_size


def shown(name: str) -> str:
    """``name`` as text every stream can write: bytes the file system's encoding could not decode
    (lone surrogates, as ``os.fsdecode`` makes them) escaped as ``\\xff``, other surrogates as ``\\udXXX``."""
    try:
        return os.fsencode(name).decode("utf-8", "backslashreplace")
    except UnicodeError:
        return name.encode("utf-8", "backslashreplace").decode("utf-8")


def read_bounded(path: Path, limit: int, what: str) -> bytes:
    """The bytes of regular file ``path``, refusing one larger than ``limit``."""
    size = regular_file_size(path, what)
    if size > limit:
        raise FileCheckError(f"the {what} is {size} bytes; at most {limit} are read")
    try:
        with open(path, "rb") as f:
            return f.read(limit + 1)[:limit]
    except OSError as exc:
        raise FileCheckError(f"cannot read the {what}: {exc.strerror or exc}") from None


def check_promise(values: int, bytes_each: float, size: int, what: str) -> None:
    """``values`` promised by a header, at least ``bytes_each`` bytes each, must fit in ``size``
    bytes and (as the reader's arrays) in the memory this process may use."""
    if values * bytes_each > size:
        raise FileCheckError(f"the header promises {what}, more than the file's {size} bytes can hold (truncated or corrupt)")
    if values * 8 * READER_MEMORY_FACTOR > memory_limit():
        raise FileCheckError(f"the header promises {what}, more than this machine's memory can hold")


def memory_left() -> int:
    """Bytes of address space this process may still map: :func:`memory_limit` less what it maps now."""
    with open("/proc/self/statm") as f:
        mapped = int(f.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
    return memory_limit() - mapped


def memory_limit() -> int:
    """Bytes this process may allocate: physical memory, or less under ``RLIMIT_AS``."""
    physical = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    return physical if soft == resource.RLIM_INFINITY else min(physical, soft)
