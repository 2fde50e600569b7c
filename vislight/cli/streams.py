"""Standard output that cannot be written: a closed pipe ends quietly, a full one is one line.

``vislight compare --json | head -c 10`` closes the pipe under the command, and ``> /dev/full``
fills it: either was ``error: internal error (BrokenPipeError)`` (or ``OSError``), exit 1,
and Python's "Exception ignored ... BrokenPipeError" at exit. Following the recipe of
Python's documentation (the ``signal`` module, "Note on SIGPIPE"), :func:`guarded` tags
every failed write or flush of ``sys.stdout`` during a command as a :class:`StdoutError`,
and :func:`exit_code` turns it into the command's exit:

* a closed pipe (``EPIPE``): nothing is printed, the rest of the output goes to
  ``/dev/null`` (so Python's flush at exit has nowhere to fail), exit 141, what ``cat``,
  ``yes`` or ``seq`` report in a shell when ``head`` closes their pipe (128 + SIGPIPE);
* anything else (``ENOSPC`` on ``/dev/full`` or a full disk, ``EIO``...): one line on
  stderr, ``error: stdout: cannot write: no space left on the device``, exit 1.
"""

from __future__ import annotations

import contextlib
import errno
import os
import sys

#: the exit of a command whose reader closed its standard output (128 + SIGPIPE, as a
#: shell reports ``cat`` or ``yes`` that the signal ended)
EXIT_BROKEN_PIPE = 141
#: the exit of a command whose standard output could not be written otherwise
EXIT_STDOUT_FAILED = 1

_REASONS = {errno.ENOSPC: "no space left on the device", errno.EIO: "an input/output error",
            errno.EDQUOT: "the disk quota is used up", errno.EFBIG: "the file is too large"}


class StdoutError(OSError):
    """A write to (or a flush of) standard output failed; ``errno`` is the OS's."""


class _Guarded:
    """``sys.stdout`` as it was, whose ``write`` and ``flush`` raise :class:`StdoutError`."""

    def __init__(self, stream):
        self._stream = stream

    def write(self, text):
        try:
            return self._stream.write(text)
        except OSError as exc:
            raise StdoutError(exc.errno, exc.strerror) from None

    def flush(self):
        try:
            return self._stream.flush()
        except OSError as exc:
            raise StdoutError(exc.errno, exc.strerror) from None

    def __getattr__(self, name):  # fileno, isatty, encoding, buffer...: the stream's own
        return getattr(self._stream, name)


@contextlib.contextmanager
def guarded():
    """For the time of a command: failed writes to ``sys.stdout`` raise :class:`StdoutError`.

    The stream is flushed before the block ends (inside the guard), so output buffered for
    a pipe fails here, not in Python's flush at exit.
    """
    previous = sys.stdout
    if previous is None:  # pythonw, a closed stream: nothing to guard
        yield
        return
    sys.stdout = _Guarded(previous)
    try:
        yield
    finally:
        try:
            sys.stdout.flush()  # also after --help's SystemExit
        finally:
            if isinstance(sys.stdout, _Guarded):
                sys.stdout = previous


def _silence_fd1() -> None:
    """Point file descriptor 1 at ``/dev/null``: what is still buffered goes nowhere.

    Only when ``sys.stdout`` is the process's own (fd 1); an in-process caller's captured
    stream is left alone.
    """
    with contextlib.suppress(Exception):
        if sys.stdout is not None and sys.stdout.fileno() == 1:
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, 1)
            os.close(devnull)


def exit_code(exc: StdoutError) -> int:
    """Say what a :class:`StdoutError` needs to (nothing for a closed pipe); the exit code."""
    _silence_fd1()
    if exc.errno == errno.EPIPE:
        return EXIT_BROKEN_PIPE
    why = _REASONS.get(exc.errno, exc.strerror or "error")
    with contextlib.suppress(Exception):
        print(f"error: stdout: cannot write: {why}", file=sys.stderr)
    return EXIT_STDOUT_FAILED
