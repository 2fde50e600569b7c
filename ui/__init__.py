"""The vislight desktop GUI (PySide6 + pyvistaqt), installed as ``vislight_ui``.

It lives in the repository's ``ui/`` folder. It imports ``vislight``; never the reverse.

The ``vislight`` console script imports this package first (its entry point is
``vislight_ui.main:main``), so its first statement installs the Ctrl-C / SIGTERM handler
when this process is that command, before anything heavy is imported (a Ctrl-C then is
one line, exit 130, at any moment); imported by anything else it installs nothing.

The core wheel installs this package too (the console script lives here), but the GUI needs
the ``gui`` extra: imported by a program without PySide6 or pyvistaqt, it raises one line
naming the extra (``pip install "vislight[gui]"``). The ``vislight`` command itself runs
its core subcommands without them, and ``vislight gui`` says the same line.
"""

from vislight.core import interrupt as _interrupt

if not _interrupt.install_for_console():  # imported by a program, not run as the command

    def _missing_gui_module() -> str | None:
        from importlib.util import find_spec

        for module in ("PySide6", "pyvistaqt"):
            try:
                if find_spec(module) is None:
                    return module
            except (ImportError, ValueError):  # a finder that refuses it: not importable
                return module
        return None

    if (_missing := _missing_gui_module()) is not None:
        raise ModuleNotFoundError(
            f"vislight_ui is vislight's GUI and needs {_missing}, which is not installed: "
            'pip install "vislight[gui]" (the core, vislight, works without it)',
            name=_missing) from None
