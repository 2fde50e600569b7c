"""Ctrl-C and SIGTERM from the process's first moments: one line, exit 130 or 143.

Python's own SIGINT handler raises ``KeyboardInterrupt`` wherever the program happens to
be: in an import (a 40-line traceback), or inside a VTK observer callback, where VTK's
wrapper catches it, prints "Caught a Ctrl-C within python, exiting program." and exits
with 1, skipping every ``finally``. SIGTERM's default kills the process at once, leaving
the atomic writer's temporary files. :func:`handler` does not unwind the stack: it runs
the registered hooks (the GUI keeps unsaved work), removes every temporary file being
written (:func:`vislight.core.atomic_write.discard_all`), prints one line and leaves with
``os._exit``: 130 for SIGINT, 143 for SIGTERM (128 + the signal's number).

This module imports nothing but ``os``, ``sys`` and ``_signal`` (the C module behind
``signal``, which the interpreter has loaded already), so the ``vislight`` command's first
module can install the handler before anything else is imported
(:func:`install_for_console`); :func:`vislight.cli.main` and the GUI install it for the time
of a command. ``import vislight`` installs nothing: a program using the API keeps its own handlers.
"""

from __future__ import annotations

import _signal
import os
import sys

SIGINT = _signal.SIGINT
SIGTERM = _signal.SIGTERM

#: signal number -> (exit code, the line printed)
EXITS = {
    SIGINT: (130, "interrupted"),
    SIGTERM: (143, "interrupted (SIGTERM)"),
}

_hooks: list = []


def on_signal(hook) -> object:
    """Run ``hook()`` when a signal ends the process (before the temporary files go).

    Returns a function that unregisters it. A hook that raises is skipped.
    """
    _hooks.append(hook)

    def remove() -> None:
        if hook in _hooks:
            _hooks.remove(hook)

    return remove


def leave(signum: int) -> None:
    """Run the hooks, remove the temporary files, print one line, ``os._exit`` (no return)."""
    for s in EXITS:  # a second Ctrl-C while cleaning up does not cut the cleanup short
        try:
            _signal.signal(s, _signal.SIG_IGN)
        except (ValueError, OSError):  # not the main thread (the excepthook of a thread)
            pass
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


def handler(signum, _frame) -> None:
    """The signal handler: :func:`leave`."""
    leave(signum)


def installed() -> bool:
    """True when :func:`handler` is the one for SIGINT."""
    return _signal.getsignal(SIGINT) is handler


def install() -> dict | None:
    """Install :func:`handler` for SIGINT and SIGTERM (main thread only).

    A signal ignored when the process started (nohup, a background job of a script) stays
    ignored, as Python itself does for SIGINT.

    Returns
    -------
    dict or None
        The previous handlers, for :func:`restore`; ``None`` where nothing changed (not the
        main thread, or already installed).
    """
    if installed():
        return None
    previous = {s: h for s in EXITS if (h := _signal.getsignal(s)) is not _signal.SIG_IGN}
    try:
        for s in previous:
            _signal.signal(s, handler)
    except ValueError:  # "signal only works in main thread of the main interpreter"
        return None
    return previous


def restore(previous: dict | None) -> None:
    """Put back the handlers :func:`install` replaced."""
    for s, h in (previous or {}).items():
        _signal.signal(s, h if h is not None else _signal.SIG_DFL)


def excepthook(exc_type, exc, tb) -> None:
    """``sys.excepthook`` of the command: a ``KeyboardInterrupt`` that escapes is one line too.

    With :func:`handler` installed no Ctrl-C raises one; this is for a library that puts
    Python's own handler back, or raises it itself. Anything else goes to the previous hook.
    """
    if exc_type is not None and issubclass(exc_type, KeyboardInterrupt):
        leave(SIGINT)
    _previous_excepthook(exc_type, exc, tb)


_previous_excepthook = sys.excepthook


def is_console() -> bool:
    """True when this process is the ``vislight`` command (or ``python -m vislight``)."""
    path = sys.argv[0] if sys.argv and sys.argv[0] else ""
    if path == "-m":  # runpy is still importing the package: is it ``python -m vislight``?
        return _module_run() == "vislight"
    if os.path.basename(path) == "__main__.py":  # python -m vislight (runpy sets the path)
        return os.path.basename(os.path.dirname(path)) == "vislight"
    return os.path.basename(path) == "vislight"  # the console script


def _module_run() -> str | None:
    """The module of ``python [options] -m MODULE`` in ``sys.orig_argv``, else ``None``."""
    argv = getattr(sys, "orig_argv", [])
    i = 1
    while i < len(argv):
        a = argv[i]
        if a == "-m":
            return argv[i + 1] if i + 1 < len(argv) else None
        if a.startswith("-m"):
            return a[2:]
        if a in ("-X", "-W"):  # an option with its own argument
            i += 2
            continue
        if not a.startswith("-") or a in ("-c", "-"):  # a script, -c or stdin: not -m
            return None
        i += 1
    return None


def install_for_console() -> bool:
    """Install the handler and the excepthook when this process is the ``vislight`` command.

    Called as the first statement of the command's first module (``vislight_ui/__init__.py``
    for the console script; ``vislight/__init__.py``, where runpy has set ``sys.argv[0]``
    to ``"-m"``, and ``vislight/__main__.py`` for ``python -m vislight``), so a
    Ctrl-C during the imports is one line too; a program that merely imports them (pytest,
    a user's script) keeps its own handlers. Returns whether it installed anything.
    """
    global _previous_excepthook
    if not is_console():
        return False
    install()
    if isinstance(getattr(sys, "last_exc", None) or getattr(sys, "last_value", None),
                  KeyboardInterrupt):
        # a Ctrl-C during the interpreter's start-up that it printed and then went on from
        # ("Failed checking if argv[0] is an import path entry"): honour it now
        leave(SIGINT)
    if sys.excepthook is not excepthook:
        _previous_excepthook = sys.excepthook
        sys.excepthook = excepthook
    return True
