"""The one output policy: what any verb may write where.

Every file shadepipe writes (PNG, CSV, JSON: images, plots, contact sheets, error maps,
reports) passes :func:`output_problem` before any work starts and is written by
:func:`write_bytes`:

- never an input of the scene (its pipeline file, meshes, tables), compared by resolved path
  and by inode, so neither a symbolic nor a hard link to one is written through;
- never a special file (device, FIFO, socket) or a folder, ``--force`` or not;
- only the extension the verb writes (``.png``, ``.csv``, ``.json``, ``.yaml`` / ``.yml``, ``.vtp``);
- an existing regular file is replaced when shadepipe wrote it (its mark,
  :mod:`pipeline.files.marks`); any other one only with ``--force``; a file the user is meant
  to edit (``init``'s starter file) only with ``--force``, whatever it holds;
- names with a NUL byte, a component over 255 bytes or a path over 4096 bytes are refused
  with a message, not an exception;
- written to a temporary file in the same folder, then renamed into place, so an interrupted
  or failed write leaves the old file (or none).
"""
from __future__ import annotations

import os
import secrets
import stat
from pathlib import Path
from typing import Iterable

from pipeline.files.marks import is_ours, marked

#: The longest name of one folder entry, and of a whole path, that Linux takes (NAME_MAX, PATH_MAX).
NAME_MAX, PATH_MAX = 255, 4096


#: What each extension's file holds, for messages (shadepipe's own are recognised by their mark).
KINDS = {".png": "a PNG shadepipe wrote", ".csv": "the lobe's CSV", ".json": "a JSON report shadepipe wrote",
         ".yaml": "a pipeline file shadepipe tune wrote", ".yml": "a pipeline file shadepipe tune wrote",
         ".vtp": "a mesh shadepipe tune wrote"}


class OutputError(OSError):
    """An output that must not be written; the message says why, in a user's words."""


def name_problem(path: str | os.PathLike) -> str | None:
    """Why a path cannot even be named to the OS, or None: a NUL byte, a name too long."""
    text = os.fspath(path)
    raw = os.fsencode(text)
    if b"\0" in raw:
        return "the name contains a NUL byte"
    if len(raw) > PATH_MAX:
        return f"the path is {len(raw)} bytes long; at most {PATH_MAX}"
    longest = max((len(part) for part in raw.split(b"/")), default=0)
    if longest > NAME_MAX:
        return f"a name in the path is {longest} bytes long; at most {NAME_MAX}"
    return None


def _identity(path: str | os.PathLike) -> tuple[str, tuple[int, int] | None] | None:
    """(resolved path, (device, inode) or None when missing); None when it cannot be looked at."""
    if name_problem(path):
        return None
    try:
        resolved = os.path.realpath(path)
        try:
            st = os.stat(resolved)
            return resolved, (st.st_dev, st.st_ino)
        except FileNotFoundError:
            return resolved, None
    except (OSError, ValueError):
        return None


def is_input(path: str | os.PathLike, inputs: Iterable[str | os.PathLike]) -> bool:
    """Whether ``path`` is (or links to, or is a hard link of) one of ``inputs``."""
    mine = _identity(path)
    if mine is None:
        return False
    for item in inputs:
        other = _identity(item)
        if other is not None and (other[0] == mine[0] or (other[1] is not None and other[1] == mine[1])):
            return True
    return False


def output_problem(path: str | os.PathLike, inputs: Iterable[str | os.PathLike] = (), force: bool = False,
                   suffix: str = ".png", folder_made: bool = False, replaces_own: bool = True) -> str | None:
    """Why ``path`` must not receive the verb's ``suffix`` file, or None (see the module's policy).

    ``force`` (the verb's ``--force``) replaces a regular file shadepipe did not write;
    ``folder_made``: the verb makes a missing folder (``-o DIR``), so a missing one is no problem;
    ``replaces_own`` False: an existing file is replaced only with ``force``, even one shadepipe wrote."""
    problem = name_problem(path)
    if problem:
        return problem
    path = Path(path)
    what = KINDS[suffix]
    if path.suffix.lower() != suffix:
        return f"the output must be a {suffix} file, got {path.name!r}"
    if is_input(path, inputs):
        return "the output is an input file; choose another name"
    target = Path(os.path.realpath(path))
    try:
        st = os.stat(target)
    except FileNotFoundError:
        st = None
    except OSError as exc:
        return f"cannot look at the output: {exc.strerror}"
    if st is not None:
        if stat.S_ISDIR(st.st_mode):
            return "the output is a folder"
        if not stat.S_ISREG(st.st_mode):
            return "the output exists and is not a regular file (a device, FIFO or socket); never replaced"
        if not force and not replaces_own:
            return "the output exists; not replaced (use --force to replace it)"
        if not force:
            try:
                ours = is_ours(target, suffix)
            except OSError as exc:
                return f"the output exists and cannot be read: {exc.strerror}"
            if not ours:
                return f"the output exists and is not {what}; not replaced (use --force to replace it)"
    folder = target.parent
    if folder_made and not os.path.lexists(folder):
        return None
    if not folder.is_dir():
        return f"the output folder {folder} does not exist"
    if not os.access(folder, os.W_OK | os.X_OK):
        return f"the output folder {folder} is not writable"
    return None


def output_folder_problem(text: str) -> str | None:
    """Why ``-o DIR`` cannot be a verb's output folder (made if missing), or None; nothing is made."""
    problem = name_problem(text)
    if problem:
        return problem
    folder = Path(text)
    if folder.exists() and not folder.is_dir():
        return "exists and is not a folder"
    return None


def make_folder(text: str) -> Path:
    """The ``-o DIR`` folder, created if missing; :class:`OutputError` with the reason."""
    problem = output_folder_problem(text)
    if problem:
        raise OutputError(problem)
    folder = Path(text)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"cannot create the output folder: {exc.strerror}") from None
    probe = folder / f".shadepipe-{secrets.token_hex(4)}.tmp"
    try:  # root passes os.access everywhere; /proc and read-only mounts refuse only a real file
        os.close(os.open(probe, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600))
        os.unlink(probe)
    except OSError as exc:
        raise OutputError(f"cannot write in the output folder: {exc.strerror}") from None
    return folder


def write_bytes(path: str | os.PathLike, data: bytes, inputs: Iterable[str | os.PathLike] = ()) -> Path:
    """Write ``data`` to ``path``, atomically: to a temporary file beside the target, then
    renamed over it, so a reader never sees half a file and an interrupted write leaves the
    old one. Through a symlink the link's target is replaced. A new file gets the umask's
    permissions, a replaced one keeps its mode. A special file, a folder, or one of
    ``inputs`` is never replaced (:class:`OutputError`). A PNG or JSON file gets shadepipe's
    mark (:func:`pipeline.files.marks.marked`)."""
    problem = name_problem(path)
    if problem:
        raise OutputError(problem)
    if is_input(path, inputs):
        raise OutputError("the output is an input file; not written")
    target = Path(os.path.realpath(path))
    try:
        st = os.stat(target)
    except FileNotFoundError:
        st = None
    if st is not None and not stat.S_ISREG(st.st_mode):
        raise OutputError("the output exists and is not a regular file; never replaced")
    mode = None if st is None else stat.S_IMODE(st.st_mode)
    tmp = target.parent / f".{target.name[:200]}.{secrets.token_hex(4)}.tmp"
    try:
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)  # the umask applies
        with os.fdopen(fd, "wb") as f:
            if mode is not None:
                os.fchmod(f.fileno(), mode)
            f.write(marked(data, target.suffix.lower()))
        os.replace(tmp, target)
    finally:
        if os.path.lexists(tmp):
            os.unlink(tmp)
    return Path(path)
