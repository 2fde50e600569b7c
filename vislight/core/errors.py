"""Errors users see: one line naming the file and the field."""

from __future__ import annotations

import unicodedata

#: the most characters of user text (a path, a key, a value) an error line echoes
MAX_ECHO = 200


def clip(text: str, limit: int = MAX_ECHO) -> str:
    """Shorten ``text`` to about ``limit`` characters, keeping its start and its end.

    Examples
    --------
    >>> clip("a" * 10, 8)
    'aaa…aaaa'
    """
    text = str(text)
    if len(text) <= limit:
        return text
    head = (limit - 1) // 2
    return f"{text[:head]}…{text[len(text) - (limit - 1 - head):]}"


def visible(text: str) -> str:
    r"""``text`` with invisible and control characters written as escapes (``\u200b``).

    A key holding a zero-width space prints as ``position\u200b``, so a message does not
    read ``unknown key "position"; did you mean "position"?``.

    Examples
    --------
    >>> print(visible("posi\u200btion\t"))
    posi\u200btion\t
    """
    out = []
    for ch in str(text):
        cat = unicodedata.category(ch)
        if ch == " " or not (cat.startswith("C") or cat in ("Zs", "Zl", "Zp")):
            out.append(ch)
        else:
            esc = ch.encode("unicode_escape").decode("ascii")
            out.append(esc if esc != ch else f"\\u{ord(ch):04x}")
    return "".join(out)


def show(text: object, limit: int = MAX_ECHO) -> str:
    """User text as an error line shows it: invisible characters escaped, then clipped."""
    return clip(visible(str(text)), limit)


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

    Notes
    -----
    The file and field are shown with :func:`show` (at most :data:`MAX_ECHO` characters,
    invisible characters escaped); the message is clipped to twice that, so an error line
    never echoes a 50 MB path or value.
    """

    def __init__(self, message: str, file: str | None = None, field: str | None = None):
        self.message = clip(" ".join(str(message).splitlines()), 2 * MAX_ECHO)
        self.file = None if file is None else show(file)
        self.field = None if field is None else show(field)
        super().__init__(self.one_line())

    def one_line(self) -> str:
        """Return ``file: field: message`` with the parts that are known."""
        parts = [p for p in (self.file, self.field) if p]
        return ": ".join([*parts, self.message])


class SceneError(VislightError, ValueError):
    """A scene file that does not parse or validate (also a ``ValueError``: a bad value)."""


class MeshError(VislightError):
    """A mesh file that cannot be used."""


class ShaderError(VislightError):
    """A shader that does not compile."""


class OutputError(VislightError, OSError):
    """A file that cannot or must not be written (also an ``OSError``, for callers that catch those)."""
