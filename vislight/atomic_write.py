"""Writing text files atomically: a temporary file in the same folder, then one rename.

A reader (or a crash) never sees half a file: the target is either the old file or the
whole new one. (Binary outputs of the CLI use :func:`vislight.cli.common.atomic_output`.)
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def write_text_atomic(path: str | os.PathLike, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically; the folder must exist.

    Parameters
    ----------
    path : str or os.PathLike
        The file to write.
    text : str
        Its whole new content.
    """
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
