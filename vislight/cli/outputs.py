"""Output paths checked before a command does its work.

A folder where a file is asked for, a file where a folder is asked for, a place that
cannot be written, a device or FIFO, an input of the same command, or an image extension
we cannot write is a one-line error (exit 2), not an internal error after the render. The
same checks run again when the file is written (:mod:`vislight.core.atomic_write`).
"""

from __future__ import annotations

import os
from pathlib import Path

from vislight.core.atomic_write import resolve_output, shown
from vislight.core.errors import OutputError, VislightError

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
