"""Output paths checked before a command does its work.

A folder where a file is asked for, a file where a folder is asked for, or a place that
cannot be written is a one-line error (exit 2), not an internal error after the render.
"""

from __future__ import annotations

import os
from pathlib import Path

from vislight.core.errors import VislightError


def _writable_parent(path: Path, option: str) -> None:
    """The nearest existing folder above ``path`` must be a folder we may write in."""
    anc = path.absolute().parent
    while not anc.exists() and anc != anc.parent:
        anc = anc.parent
    if not anc.is_dir():
        raise VislightError(f"{anc} is a file, not a folder: cannot write {path}", option)
    if not os.access(anc, os.W_OK | os.X_OK):
        raise VislightError(f"no permission to write in {anc}", option)


def check_output_file(path: str | os.PathLike | None, option: str) -> None:
    """Refuse an output file path that cannot be written (``None``: nothing asked for).

    Parameters
    ----------
    path : path or None
        The file the command will write.
    option : str
        The option that named it (``-o``, ``--heatmap``), for the message.
    """
    if path is None:
        return
    p = Path(path)
    if p.is_dir():
        raise VislightError(f"{p} is a folder; expected a file name such as {p / 'out.png'}",
                            option)
    _writable_parent(p, option)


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
