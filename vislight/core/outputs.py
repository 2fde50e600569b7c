"""Output paths checked before a command does its work.

A folder where a file is asked for, a file where a folder is asked for, a place that
cannot be written, a device or FIFO, an input of the same command, or an image extension
we cannot write is a one-line error (exit 2), not an internal error after the render. The
same checks run again when the file is written (:mod:`vislight.core.atomic_write`).

A command that writes several files plans them all with :class:`OutputPlan`: each checked
against every input and against the others before the work, and removed again (with the
folders made for them) when writing fails or a signal arrives.
"""

from __future__ import annotations

import contextlib
import logging
import os
from pathlib import Path

from vislight.core.atomic_write import atomic_output, discard_all, resolve_output, shown
from vislight.core.errors import OutputError, VislightError

LOG = logging.getLogger(__name__)

#: image formats by extension (Pillow's names)
IMAGE_FORMATS = {".png": "PNG", ".jpg": "JPEG", ".jpeg": "JPEG", ".tif": "TIFF",
                 ".tiff": "TIFF"}


def image_format(path: str | os.PathLike, option: str | None = None) -> str:
    """The image format ``path``'s extension names (``PNG``, ``JPEG``, ``TIFF``).

    Raises
    ------
    OutputError
        For any other extension (or none), listing the supported ones.
    """
    suffix = Path(path).suffix.lower()
    if suffix not in IMAGE_FORMATS:
        where = f"{option} {shown(path)}" if option else shown(path)
        got = f"an unknown extension {shown(suffix, 40)!r}" if suffix else "no extension"
        raise OutputError(f"{got}: the image format comes from the extension, one of "
                          f"{', '.join(IMAGE_FORMATS)}", where)
    return IMAGE_FORMATS[suffix]


def _writable_parent(path: Path, option: str) -> None:
    """The nearest existing folder above ``path`` must be a folder we may write in."""
    anc = path.absolute().parent
    while not anc.exists() and anc != anc.parent:
        anc = anc.parent
    if not anc.is_dir():
        raise VislightError(f"{anc} is a file, not a folder: cannot write {path}", option)
    if not os.access(anc, os.W_OK | os.X_OK):
        raise VislightError(f"no permission to write in {anc}", option)


def check_output_file(path: str | os.PathLike | None, option: str, *, inputs=(),
                      image: bool = True) -> None:
    """Refuse an output file path that cannot be written (``None``: nothing asked for).

    Parameters
    ----------
    path : path or None
        The file the command will write.
    option : str
        The option that named it (``-o``, ``--heatmap``), for the message.
    inputs : iterable of paths
        The files the command reads; the output may not be one of them.
    image : bool
        The output is an image: its extension must be one of :data:`IMAGE_FORMATS`.
    """
    if path is None:
        return
    p = Path(path)
    if p.is_dir():
        raise VislightError(f"{p} is a folder; expected a file name such as {p / 'out.png'}",
                            option)
    target = resolve_output(p, inputs=inputs, option=option)
    if image:
        image_format(p, option)
    _writable_parent(target, option)


def check_output_dir(path: str | os.PathLike, option: str) -> None:
    """Refuse an output folder that is an existing file or cannot be created."""
    p = Path(path)
    if p.exists():
        if not p.is_dir():
            raise VislightError(f"{p} is a file; expected a folder", option)
        if not os.access(p, os.W_OK | os.X_OK):
            raise VislightError(f"no permission to write in {p}", option)
        return
    _writable_parent(p, option)


class OutputPlan:
    """Every file one command writes, checked together before its work, removed on failure.

    A command that writes several files lists them all first. Each one is checked as
    :func:`check_output_file` checks one (not an input of the command, through a symlink, a
    ``../`` path or a hard link; not a folder, device or FIFO; in a folder that can be
    written), its folder as :func:`check_output_dir` checks one, and no two of them may be
    the same file (a symlink from one to another). Then the command does its work (a sweep,
    renders) and writes them inside :meth:`writing`: an exception or a signal there removes
    the files this run created and the folders it made; files that were there before keep
    their old content or their new, each whole (the atomic writer).

    Parameters
    ----------
    files : iterable of paths
        The files the command will write.
    inputs : iterable of paths
        The files the command reads (scene files, mesh files): no output may be one of them.
    option : str
        The option that named the outputs (``-o``), for messages.
    image : bool
        The files are images whose format comes from the extension.

    Raises
    ------
    VislightError
        (an :class:`~vislight.core.errors.OutputError` for most) naming the first file
        refused, before anything is written.

    Examples
    --------
    >>> plan = OutputPlan([out / "a.png", out / "b.json"], inputs=scene_files)  # doctest: +SKIP
    >>> result = long_work()  # doctest: +SKIP
    >>> with plan.writing():  # doctest: +SKIP
    ...     write_a(out / "a.png"); write_b(out / "b.json")
    """

    def __init__(self, files, *, inputs=(), option: str = "-o", image: bool = False):
        self.files = [Path(f) for f in files]
        self.inputs = [Path(f) for f in inputs]
        self.option = option
        self.image = image
        self.check()

    def check(self) -> None:
        """Check every planned file (again: call it just before writing after long work)."""
        for folder in dict.fromkeys(f.parent for f in self.files):
            check_output_dir(folder, self.option)
        seen: dict[str, Path] = {}
        for f in self.files:
            check_output_file(f, self.option, inputs=self.inputs, image=self.image)
            target = os.path.realpath(f)
            other = seen.get(target) or next(
                (p for p in seen.values() if _same_file(p, f)), None)
            if other is not None:
                raise OutputError(f"is the same file as {shown(other)}, another output of "
                                  "this command: it would be written twice; remove the "
                                  "link or choose another output", f"{self.option} {shown(f)}")
            seen[target] = f

    def _missing_folders(self) -> list[Path]:
        missing: list[Path] = []
        for f in self.files:
            p = f.absolute().parent
            while not p.exists() and p != p.parent:
                missing.append(p)
                p = p.parent
        return list(dict.fromkeys(missing))

    @contextlib.contextmanager
    def writing(self):
        """Make the folders, run the block, and on failure or a signal undo what it made.

        Yields
        ------
        OutputPlan
            This plan (its ``files`` and ``inputs`` for the writers).
        """
        from vislight.core.interrupt import on_signal

        new = [t for t in (Path(os.path.realpath(f)) for f in self.files) if not t.exists()]
        folders = self._missing_folders()

        def undo() -> None:
            discard_all()  # a signal mid-write: its temporary file, before the folders go
            for t in new:
                with contextlib.suppress(OSError):
                    t.unlink()
            for d in sorted(folders, key=lambda p: len(p.parts), reverse=True):
                with contextlib.suppress(OSError):
                    d.rmdir()  # only when empty: what others put there stays

        forget = on_signal(undo)
        try:
            for d in sorted(folders, key=lambda p: len(p.parts)):
                try:
                    d.mkdir(exist_ok=True)
                except OSError as exc:
                    raise OutputError(f"cannot create the folder {shown(d)}: {exc.strerror}",
                                      self.option) from None
            yield self
        except BaseException:  # a full disk, Ctrl-C where Python unwinds: nothing of this run
            undo()
            raise
        finally:
            forget()


def _same_file(a: Path, b: Path) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return False


def save_image(path: str | os.PathLike, image, *, inputs=(), option: str | None = None) -> None:
    """Write an RGB uint8 array atomically, in the format the name's extension says.

    ``.png``, ``.jpg``/``.jpeg`` and ``.tif``/``.tiff``; another extension is refused with
    one line listing these (:func:`image_format`).
    """
    from PIL import Image

    resolve_output(path, inputs=inputs, option=option)  # a device or an input: say so first
    fmt = image_format(path, option)
    extra = {"quality": 95} if fmt == "JPEG" else {}
    with atomic_output(path, inputs=inputs, option=option) as tmp:
        Image.fromarray(image).save(tmp, format=fmt, **extra)
    LOG.info("wrote %s (%dx%d %s)", path, image.shape[1], image.shape[0], fmt)


def save_png(path: str | os.PathLike, image, **kwargs) -> None:
    """Write an RGB uint8 array (PNG, or what the extension names), atomically."""
    save_image(path, image, **kwargs)
