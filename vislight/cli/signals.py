"""Ctrl-C and SIGTERM: one line on stderr, exit 130 or 143, nothing half-written left behind.

Python's own SIGINT handler raises ``KeyboardInterrupt`` wherever the program happens to
be: in an import (a 40-line traceback), or inside a VTK observer callback, where VTK's
wrapper catches it, prints "Caught a Ctrl-C within python, exiting program." and exits
with 1, skipping every ``finally``. SIGTERM's default kills the process at once, leaving
the atomic writer's temporary files. The handler here does not unwind the stack: it runs
the registered hooks (the GUI keeps unsaved work), removes every temporary file being
written (:func:`vislight.core.atomic_write.discard_all`), prints one line and leaves with
``os._exit``: 130 for SIGINT, 143 for SIGTERM (128 + the signal's number).

This module uses the standard library only, so the ``vislight`` entry point can install
the handler before anything heavy is imported.
"""

from __future__ import annotations

import os
import signal
import sys
from collections.abc import Callable

#: signal -> (exit code, the line printed)
EXITS = {
    signal.SIGINT: (130, "interrupted"),
    signal.SIGTERM: (143, "interrupted (SIGTERM)"),
}

_hooks: list[Callable[[], object]] = []


def on_signal(hook: Callable[[], object]) -> Callable[[], None]:
    """Run ``hook()`` when a signal ends the process (before the temporary files go).

    Returns a function that unregisters it. A hook that raises is skipped.
    """
    _hooks.append(hook)

    def remove() -> None:
        if hook in _hooks:
            _hooks.remove(hook)

    return remove


def _handler(signum, _frame) -> None:
    for s in EXITS:  # a second Ctrl-C while cleaning up does not cut the cleanup short
        signal.signal(s, signal.SIG_IGN)
    for hook in reversed(_hooks):
        try:
            hook()
        except BaseException:  # noqa: BLE001 - leaving anyway; the rest must still run
            pass
    writer = sys.modules.get("vislight.core.atomic_write")  # not imported: nothing to remove
    if writer is not None:
        try:
            writer.discard_all()
        except BaseException:  # noqa: BLE001
            pass
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except BaseException:  # noqa: BLE001 - a closed pipe: nothing more to say there
            pass
    code, line = EXITS.get(signum, (128 + int(signum), "interrupted"))
    try:
        os.write(2, (line + "\n").encode())
    except OSError:
        pass
    os._exit(code)


def installed() -> bool:
    """True when our handler is the one for SIGINT."""
    return signal.getsignal(signal.SIGINT) is _handler


def install() -> dict | None:
    """Install the handler for SIGINT and SIGTERM (main thread only).

    Returns the previous handlers, for :func:`restore`; ``None`` where nothing changed
    (not the main thread, or already installed).
    """
    import threading

    if threading.current_thread() is not threading.main_thread() or installed():
        return None
    # a signal ignored when the process started (nohup, a background job of a script) stays
    # ignored, as Python itself does for SIGINT
    previous = {s: h for s in EXITS if (h := signal.getsignal(s)) is not signal.SIG_IGN}
    for s in previous:
        signal.signal(s, _handler)
    return previous


def restore(previous: dict | None) -> None:
    """Put back the handlers :func:`install` replaced."""
    for s, h in (previous or {}).items():
        signal.signal(s, h if h is not None else signal.SIG_DFL)


def install_for_console() -> None:
    """Install the handler at once when this process is the ``vislight`` command itself.

    Called at the top of the entry modules, so a Ctrl-C during the first imports is one
    line too; a program that merely imports them (pytest) keeps its own handlers.
    """
    if os.path.basename(sys.argv[0] if sys.argv else "") == "vislight":
        install()
