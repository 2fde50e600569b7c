"""The vislight desktop GUI (PySide6 + pyvistaqt), installed as ``vislight_ui``.

It lives in the repository's ``ui/`` folder. It imports ``vislight``; never the reverse.

The ``vislight`` console script imports this package first (its entry point is
``vislight_ui.main:main``), so its first statement installs the Ctrl-C / SIGTERM handler
when this process is that command, before anything heavy is imported (a Ctrl-C then is
one line, exit 130, at any moment); imported by anything else it installs nothing.
"""

from vislight.core import interrupt as _interrupt

_interrupt.install_for_console()
