r"""vislight's diagnostics through :mod:`logging`: warnings, errors, and what ``--verbose`` adds.

Every module logs to the ``vislight`` logger (``log = logging.getLogger(__name__)``);
what a command *prints* on stdout is its result (a report, JSON), never a diagnostic.
:func:`configure` (the command line calls it once) writes the logger's records to stderr
as one line each, ``warning: FILE: what`` and ``error: ...``, the way the command line
always has. The level:

=====================================  ==========  =====================================
how                                    level       shows
=====================================  ==========  =====================================
default                                WARNING     warnings and errors
``-v`` / ``--verbose``                 INFO        + what is read, chosen, written
``-vv``, or ``VISLIGHT_TRACEBACK=1``   DEBUG       + timings, and a bug's traceback
``VISLIGHT_LOG=debug|info|warning``    that level  (an environment variable beats ``-v``)
=====================================  ==========  =====================================

A library user (``import vislight``) gets Python's defaults: the ``vislight`` logger has a
:class:`logging.NullHandler` and propagates, so ``logging.basicConfig`` shows its records.

>>> import io
>>> out = io.StringIO()
>>> configure(0, stream=out)   # the level set: WARNING
30
>>> logging.getLogger("vislight.scene").warning("%s: mesh has 2 open edges", "part.stl")
>>> logging.getLogger("vislight.scene").info("read part.stl")   # not shown at WARNING
>>> out.getvalue()
'warning: part.stl: mesh has 2 open edges\n'
>>> reset()
"""

from __future__ import annotations

import logging
import os
import sys
from typing import TextIO

LOGGER = logging.getLogger("vislight")
LOGGER.addHandler(logging.NullHandler())
ENV_LEVEL = "VISLIGHT_LOG"
ENV_TRACEBACK = "VISLIGHT_TRACEBACK"
_HANDLER_NAME = "vislight-cli"


class OneLineFormatter(logging.Formatter):
    """``warning: message``: the level in lower case, the message on one line.

    At DEBUG a record's traceback (``exc_info``) follows it; at any other level a
    multi-line message is joined into one line (a user's file name with a newline in it
    stays one line of the log).
    """

    def __init__(self, show_tracebacks: bool = False):
        super().__init__()
        self.show_tracebacks = show_tracebacks

    def format(self, record: logging.LogRecord) -> str:  # noqa: D102 - logging's
        text = " ".join(record.getMessage().splitlines()) or record.levelname.lower()
        line = f"{record.levelname.lower()}: {text}"
        if record.exc_info and self.show_tracebacks:
            line += "\n" + self.formatException(record.exc_info)
        return line


def level_for(verbosity: int = 0) -> int:
    """The log level for ``-v`` given ``verbosity`` times, after the environment's say."""
    named = os.environ.get(ENV_LEVEL, "").strip().upper()
    if named in ("DEBUG", "INFO", "WARNING", "ERROR"):
        return getattr(logging, named)
    if os.environ.get(ENV_TRACEBACK):
        return logging.DEBUG
    return {0: logging.WARNING, 1: logging.INFO}.get(verbosity, logging.DEBUG)


def configure(verbosity: int = 0, stream: TextIO | None = None) -> int:
    """Send the ``vislight`` logger's records to ``stream`` (stderr), one line each.

    Idempotent: a second call replaces the first one's handler. Returns the level set.
    """
    level = level_for(verbosity)
    reset()
    handler = logging.StreamHandler(stream if stream is not None else sys.stderr)
    handler.set_name(_HANDLER_NAME)
    handler.setFormatter(OneLineFormatter(show_tracebacks=level <= logging.DEBUG))
    LOGGER.addHandler(handler)
    LOGGER.setLevel(level)
    LOGGER.propagate = False  # the command line's lines, not also the root logger's
    return level


def reset() -> None:
    """Take :func:`configure`'s handler away again (the library's defaults)."""
    for h in list(LOGGER.handlers):
        if h.get_name() == _HANDLER_NAME:
            LOGGER.removeHandler(h)
    LOGGER.setLevel(logging.NOTSET)
    LOGGER.propagate = True


def tracebacks_on() -> bool:
    """Whether a bug's traceback is wanted (DEBUG: ``-vv`` or ``VISLIGHT_TRACEBACK``)."""
    return LOGGER.isEnabledFor(logging.DEBUG) and any(
        h.get_name() == _HANDLER_NAME for h in LOGGER.handlers)
