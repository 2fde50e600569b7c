"""Every file vislight writes goes through here: a temporary file beside the target, then one rename.

The promise (docs/reliability.md, "Outputs"):

- a reader, a crash, a full disk or a signal never leaves half a file: the target is either
  the old file, whole, or the new one, whole; the temporary file is removed;
- an output that is an input of the same command (the scene, its mesh files), also through
  a symlink, a ``../`` path or a hard link, is refused;
- a symlink is written through: its target is replaced (the temporary file is made in the
  target's folder) and the link stays a link;
- an existing target that is not a regular file (a device such as ``/dev/null``, a FIFO, a
  folder, a socket) is refused and left alone;
- a new file gets ``0666 & ~umask``; a replaced file keeps its mode, and its owner and
  group where the process may set them;
- an ``OSError`` while writing (``ENOSPC``, ``EROFS``, ``EACCES``...) becomes one
  :class:`~vislight.core.errors.OutputError` line naming the file and the OS reason.

Temporary files alive at any moment are listed in a registry, so a signal handler can
remove them (:func:`discard_all`) before the process exits.
"""

from __future__ import annotations

import contextlib
import errno
import os
import secrets
import stat
from collections.abc import Iterable, Iterator
from pathlib import Path

from vislight.core.errors import MAX_ECHO, OutputError, show

#: temporary files being written now (str paths); removed on success, failure or signal
_LIVE: set[str] = set()
#: folders an unfinished write created (removed again, when empty, on failure or signal)
_CREATED: list[str] = []

_KINDS = (
    (stat.S_ISDIR, "a folder"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISFIFO, "a FIFO (named pipe)"),
    (stat.S_ISSOCK, "a socket"),
)


def shown(path: str | os.PathLike, limit: int = MAX_ECHO) -> str:
    """``path`` as text for a message (:func:`vislight.core.errors.show`: escaped, clipped)."""
    text = os.fspath(path)
    return show(text if isinstance(text, str) else os.fsdecode(text), limit)


def _where(path, option: str | None) -> str:
    return f"{option} {shown(path)}" if option else shown(path)


def umask() -> int:
    """The process's umask, read without changing it where Linux allows (``/proc``)."""
    try:
        with open("/proc/self/status", encoding="ascii") as f:
            for line in f:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    old = os.umask(0o022)
    os.umask(old)
    return old


def _kind(mode: int) -> str | None:
    for test, name in _KINDS:
        if test(mode):
            return name
    return None


def resolve_output(path: str | os.PathLike, *, inputs: Iterable[str | os.PathLike] = (),
                   option: str | None = None) -> Path:
    """The real file an output path names, after checking that it may be written.

    Symlinks are followed (a dangling one names the file it points to).

    Parameters
    ----------
    path : path
        The output as the user gave it.
    inputs : iterable of paths
        The files the same command reads (scene, mesh files); none of them may be the output.
    option : str, optional
        The option that named the output (``-o``, ``--heatmap``), for messages.

    Returns
    -------
    Path
        The absolute path of the file that will be replaced or created.

    Raises
    ------
    OutputError
        When the output is a symlink loop, an existing non-regular file, or an input.
    """
    where = _where(path, option)
    try:
        target = Path(os.path.realpath(os.fspath(path)))
    except FileNotFoundError:  # a relative path, and the working folder was removed
        from vislight.core.input_files import WORKING_FOLDER_GONE

        raise OutputError(WORKING_FOLDER_GONE, where) from None
    try:
        st = os.lstat(target)
    except (FileNotFoundError, NotADirectoryError):
        st = None  # to be made; a file in the way of a folder shows when it is made
    except OSError as exc:
        raise OutputError(f"cannot write: {exc.strerror}", where) from None
    if st is not None and stat.S_ISLNK(st.st_mode):
        raise OutputError("a symlink loop: cannot find the file it names", where)
    if st is not None:
        kind = _kind(st.st_mode)
        if kind is not None:
            raise OutputError(f"{kind}, not a regular file: it is left alone; "
                              "give the name of a file to write", where)
        for inp in inputs:
            try:
                same = os.path.samefile(target, inp)
            except OSError:
                continue
            if same:
                raise OutputError(f"is {shown(inp)}, an input of this command: it is not "
                                  "overwritten; choose another output name", where)
    return target


def _make_folders(folder: Path, where: str) -> list[str]:
    missing: list[Path] = []
    p = folder
    while not p.exists() and p != p.parent:
        missing.append(p)
        p = p.parent
    made: list[str] = []
    for d in map(str, reversed(missing)):
        _CREATED.append(d)  # listed first: a signal right after mkdir still removes it
        try:
            os.mkdir(d)
        except FileExistsError:
            _CREATED.remove(d)
            continue
        except OSError as exc:
            _CREATED.remove(d)
            _remove_folders(made)
            raise OutputError(f"cannot create the folder {shown(d)}: {exc.strerror}",
                              where) from None
        made.append(d)
    return made


def _remove_folders(folders: list[str]) -> None:
    for d in sorted(set(folders), key=len, reverse=True):
        with contextlib.suppress(OSError):
            os.rmdir(d)  # only when empty
        with contextlib.suppress(ValueError):
            _CREATED.remove(d)


def _new_temp(target: Path, where: str) -> str:
    for _ in range(100):
        tmp = str(target.parent / f".{target.stem}.{secrets.token_hex(4)}.tmp{target.suffix}")
        _LIVE.add(tmp)  # listed before it exists: a signal in between removes nothing wrong
        try:
            os.close(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600))
            return tmp
        except FileExistsError:
            _LIVE.discard(tmp)
        except OSError as exc:
            _LIVE.discard(tmp)
            raise OutputError(f"cannot write: {exc.strerror}", where) from None
    raise OutputError("cannot make a temporary file beside it", where)


def _discard(tmp: str) -> None:
    with contextlib.suppress(FileNotFoundError):
        os.unlink(tmp)
    _LIVE.discard(tmp)


def discard_all() -> None:
    """Remove every temporary file being written and the folders made for them (signals)."""
    for tmp in list(_LIVE):
        with contextlib.suppress(OSError):
            os.unlink(tmp)
    _LIVE.clear()
    _remove_folders(list(_CREATED))


def live_temporaries() -> list[str]:
    """The temporary files being written now (for tests)."""
    return sorted(_LIVE)


def _chmod(path: str, mode: int) -> None:
    """chmod, where the filesystem keeps modes (vfat, some network mounts refuse or ignore)."""
    try:
        os.chmod(path, mode)
    except OSError as exc:
        if exc.errno not in (errno.EPERM, errno.ENOTSUP, errno.EOPNOTSUPP, errno.EINVAL):
            raise


def _finish(tmp: str, target: Path, where: str) -> None:
    """Give ``tmp`` the mode (and owner) it should have, sync it, rename it over ``target``."""
    try:
        st = os.stat(target)
    except FileNotFoundError:
        st = None
    if st is not None:
        kind = _kind(st.st_mode)
        if kind is not None:  # it changed under us since the check
            raise OutputError(f"{kind}, not a regular file: it is left alone", where)
        with contextlib.suppress(OSError):
            os.chown(tmp, st.st_uid if os.geteuid() == 0 else -1, st.st_gid)
        _chmod(tmp, stat.S_IMODE(st.st_mode))
    else:
        _chmod(tmp, 0o666 & ~umask())
    fd = os.open(tmp, os.O_RDONLY)
    try:
        os.fsync(fd)  # a full disk shows here at the latest, while the old file is whole
    finally:
        os.close(fd)
    os.replace(tmp, target)


def _os_reason(exc: OSError) -> str:
    if exc.errno == errno.ENOSPC:
        return "no space left on the device"
    return exc.strerror or str(exc)


@contextlib.contextmanager
def atomic_output(path: str | os.PathLike, *, inputs: Iterable[str | os.PathLike] = (),
                  option: str | None = None, mkdir: bool = True) -> Iterator[Path]:
    """Yield a temporary path beside the real target; move it into place only on success.

    The temporary file keeps the target's suffix, so writers that choose a format by the
    name (PIL, matplotlib, VTK, Qt) see the right one. It is made in the folder of the
    file ``path`` names after symlinks, so the rename never crosses filesystems and a
    symlink stays a link.

    Parameters
    ----------
    path : str or os.PathLike
        The file to write.
    inputs : iterable of paths
        Files the same command reads: the output may not be one of them.
    option : str, optional
        The option that named ``path``, for messages (``-o``).
    mkdir : bool
        Create missing parent folders (removed again if the write fails).

    Raises
    ------
    OutputError
        Before writing: see :func:`resolve_output`. While writing: any ``OSError`` (a full
        disk, a read-only filesystem, no permission), one line naming the file and the
        reason; the old file is untouched and no temporary file is left.
    """
    inputs = list(inputs)
    where = _where(path, option)
    target = resolve_output(path, inputs=inputs, option=option)
    made = _make_folders(target.parent, where) if mkdir else []
    tmp = None
    done = False
    try:
        tmp = _new_temp(target, where)
        try:
            yield Path(tmp)
            resolve_output(path, inputs=inputs, option=option)  # still fine to replace?
            _finish(tmp, target, where)
        except OSError as exc:
            if isinstance(exc, OutputError) or exc.errno is None:
                raise
            raise OutputError(f"cannot write: {_os_reason(exc)}", where) from None
        done = True
    finally:
        if tmp is not None:
            _discard(tmp)
        if done:
            for d in made:
                with contextlib.suppress(ValueError):
                    _CREATED.remove(d)
        else:
            _remove_folders(made)


def write_bytes_atomic(path: str | os.PathLike, data: bytes, **kwargs) -> None:
    """Write ``data`` to ``path`` through :func:`atomic_output` (same keywords)."""
    with atomic_output(path, **kwargs) as tmp, open(tmp, "wb") as f:
        f.write(data)


def write_text_atomic(path: str | os.PathLike, text: str, **kwargs) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically; the folder must exist.

    Parameters
    ----------
    path : str or os.PathLike
        The file to write.
    text : str
        Its whole new content.
    **kwargs
        ``inputs`` and ``option``, as for :func:`atomic_output`.
    """
    kwargs.setdefault("mkdir", False)
    write_bytes_atomic(path, text.encode("utf-8"), **kwargs)
