"""Atomic file writes: a reader sees the old file or the new one, never a mix.

The data goes to a temporary file in the target's directory, which is
flushed and synced to disk, then renamed over the target with
:func:`os.replace` (atomic on POSIX and Windows), and the directory is synced
so that the rename itself survives a crash. If anything fails before the
rename, the temporary file is removed and the old file is untouched.
"""

from __future__ import annotations

import contextlib
import os
import secrets
import stat
from pathlib import Path

__all__ = ["atomic_write"]

_FLAGS = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_BINARY", 0)


def _temporary(directory: Path, name: str) -> tuple[int, Path]:
    for _ in range(100):
        candidate = directory / f".{name}.{secrets.token_hex(4)}.tmp"
        try:
            return os.open(candidate, _FLAGS, 0o666), candidate
        except FileExistsError:
            continue
    raise FileExistsError(f"cannot create a temporary file in {directory}")


def _sync_directory(directory: Path) -> None:
    if os.name != "posix":
        return
    fd = os.open(directory, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def atomic_write(path: str | os.PathLike[str], data: str | bytes) -> None:
    """Write ``data`` (text as UTF-8) to ``path`` atomically.

    A symbolic link is followed: its target is replaced, the link stays. An
    existing file keeps its permission bits; a new one gets the usual ones
    (``0o666`` less the umask).

    Raises:
        OSError: the file could not be written; the old file is unchanged.
            One raised on creating the temporary file names ``path`` (its
            ``filename``), not the temporary file the user never asked for.
    """
    target = Path(os.path.realpath(path))
    payload = data.encode("utf-8") if isinstance(data, str) else bytes(data)
    try:
        fd, temporary = _temporary(target.parent, target.name)
    except FileExistsError:
        raise
    except OSError as error:
        raise OSError(error.errno, error.strerror, os.fspath(path)) from None
    try:
        with os.fdopen(fd, "wb") as stream:
            stream.write(payload)
            stream.flush()
            os.fsync(stream.fileno())
        with contextlib.suppress(FileNotFoundError):
            os.chmod(temporary, stat.S_IMODE(os.stat(target).st_mode))
        os.replace(temporary, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(temporary)
        raise
    _sync_directory(target.parent)
