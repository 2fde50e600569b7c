"""Ctrl-C and SIGTERM: one line on stderr, exit 130 or 143, nothing half-written left behind.

The handler is :mod:`vislight.core.interrupt` (standard library only, so the ``vislight``
command installs it as its very first statement, before any import: see
:func:`install_for_console`); this module is the command line's and the GUI's face of it.
:func:`vislight.cli.main` installs it for the time of a command (in-process callers, such
as the tests, get their own handlers back afterwards).
"""

from __future__ import annotations

from vislight.core.interrupt import EXITS, install, install_for_console, installed, on_signal, restore
from vislight.core.interrupt import handler as _handler

__all__ = ["EXITS", "_handler", "install", "install_for_console", "installed", "on_signal", "restore"]
