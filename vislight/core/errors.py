"""Errors users see: one line naming the file and the field."""

from __future__ import annotations


class VislightError(Exception):
    """An error caused by user input, shown as one line without a traceback.

    Parameters
    ----------
    message : str
        What is wrong and what was expected.
    file : str, optional
        The file the bad input came from.
    field : str, optional
        The field inside that file, written as in the file (``[light].position``).
    """

    def __init__(self, message: str, file: str | None = None, field: str | None = None):
        self.message = message
        self.file = file
        self.field = field
        super().__init__(self.one_line())

    def one_line(self) -> str:
        """Return ``file: field: message`` with the parts that are known."""
        parts = [p for p in (self.file, self.field) if p]
        return ": ".join([*parts, self.message])


class SceneError(VislightError):
    """A scene file that does not parse or validate."""


class MeshError(VislightError):
    """A mesh file that cannot be used."""


class ShaderError(VislightError):
    """A shader that does not compile."""


class OutputError(VislightError, OSError):
    """A file that cannot or must not be written (also an ``OSError``, for callers that catch those)."""
