"""Input files checked before they are opened: regular files only, of a bounded size.

A FIFO given as a scene blocks ``open`` forever, ``/dev/zero`` reads until memory runs
out, a symlink loop or a 300-character name fails with an ``OSError`` whose text is not
the user's mistake. :func:`check_input_file` looks at the path with ``stat`` (symlinks
followed) before anything reads it, and turns each case into one line naming the file.
"""

from __future__ import annotations

import errno
import os
import stat

from vislight.core.errors import VislightError

#: what ``stat`` says a path is, when it is not a regular file
KINDS = (
    (stat.S_ISDIR, "a folder"),
    (stat.S_ISFIFO, "a FIFO (named pipe)"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISSOCK, "a socket"),
)

#: OS reasons, in words a user can act on
REASONS = {
    errno.ENOENT: "no such file",
    errno.ELOOP: "a symlink loop (the links point at each other)",
    errno.ENAMETOOLONG: "the path is too long for the file system "
                        "(at most 255 bytes a name, 4096 in all)",
    errno.ENOTDIR: "a part of the path is a file, not a folder",
    errno.EACCES: "no permission to read it",
    errno.EPERM: "no permission to read it",
}


#: what a relative path meets when the process's working folder has been removed
WORKING_FOLDER_GONE = ("the working folder no longer exists (deleted or moved away), so a "
                       "relative path names nothing; cd to a folder that exists, or give "
                       "absolute paths")


def working_folder_gone() -> bool:
    """True when the process's working folder has been removed (``os.getcwd`` fails)."""
    try:
        os.getcwd()
    except FileNotFoundError:
        return True
    except OSError:  # EACCES on a parent: the folder is there
        return False
    return False


def os_reason(exc: OSError) -> str:
    """The reason of an ``OSError`` in words (``REASONS``, else the OS's own text)."""
    return REASONS.get(exc.errno, exc.strerror or type(exc).__name__)


def check_input_file(path: str | os.PathLike, what: str, max_bytes: int | None = None,
                     error: type[VislightError] = VislightError, file: str | None = None) -> int:
    """Refuse a path that is not a readable regular file of at most ``max_bytes``.

    Parameters
    ----------
    path : path
        The file to be read.
    what : str
        What it should be, for the message (``"a scene file (.toml)"``).
    max_bytes : int, optional
        The largest size accepted.
    error : type
        The :class:`~vislight.core.errors.VislightError` subclass raised.
    file : str, optional
        The name used in the message (default ``str(path)``).

    Returns
    -------
    int
        The file's size in bytes.

    Raises
    ------
    VislightError
        (of type ``error``) naming the file and the reason; nothing has been opened.
    """
    name = str(path) if file is None else file
    try:
        st = os.stat(path)
    except OSError as exc:
        if exc.errno == errno.ENOENT and os.path.islink(path):
            raise error("a broken symlink (its target does not exist)", name) from None
        if exc.errno == errno.ENOENT and not os.path.isabs(path) and working_folder_gone():
            raise error(WORKING_FOLDER_GONE, name) from None
        raise error(os_reason(exc), name) from None
    except ValueError:  # a NUL byte in the path
        raise error("the path holds a NUL byte", name) from None
    if not stat.S_ISREG(st.st_mode):
        kind = next((k for test, k in KINDS if test(st.st_mode)), "not a regular file")
        raise error(f"is {kind}, not a regular file; expected {what}", name)
    if max_bytes is not None and st.st_size > max_bytes:
        raise error(f"{st.st_size:,} bytes is larger than the limit of {max_bytes:,} for {what}",
                    name)
    if not os.access(path, os.R_OK):
        raise error("no permission to read it", name)
    return st.st_size


def read_input_bytes(path: str | os.PathLike, what: str, max_bytes: int | None = None,
                     error: type[VislightError] = VislightError, file: str | None = None) -> bytes:
    """The bytes of a regular file, opened so that nothing else can block the read.

    :func:`check_input_file` looked at the path; between that ``stat`` and the ``open``
    the name may have become a FIFO (a plain ``open`` of one waits for a writer forever).
    The file is opened with ``O_NONBLOCK`` (a FIFO opens at once, a device does not wait
    for a carrier), checked again with ``fstat`` on what was opened, and read only if it is
    a regular file, at most ``max_bytes`` of it.

    Raises
    ------
    VislightError
        (of type ``error``) naming the file: not a regular file, too large, unreadable.
    """
    name = str(path) if file is None else file
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0)
    try:
        fd = os.open(path, flags | getattr(os, "O_CLOEXEC", 0))
    except OSError as exc:
        raise error(f"cannot read ({os_reason(exc)})", name) from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            kind = next((k for test, k in KINDS if test(st.st_mode)), "not a regular file")
            raise error(f"is {kind}, not a regular file; expected {what}", name)
        if max_bytes is not None and st.st_size > max_bytes:
            raise error(f"{st.st_size:,} bytes is larger than the limit of {max_bytes:,} for "
                        f"{what}", name)
        with os.fdopen(fd, "rb", closefd=True) as f:
            fd = -1  # the file object closes it
            data = f.read()  # a regular file: it ends (its size was checked on this fd)
    except OSError as exc:
        raise error(f"cannot read ({os_reason(exc)})", name) from None
    finally:
        if fd >= 0:
            os.close(fd)
    if max_bytes is not None and len(data) > max_bytes:  # it grew since fstat
        raise error(f"more than the limit of {max_bytes:,} bytes for {what}", name)
    return data
