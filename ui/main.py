"""The ``vislight`` console script: the core command line plus the Qt commands.

The GUI layer is the outermost one, so the entry point lives here: it adds ``gui`` to the
core's subcommands, and makes ``run`` open the GUI when there is a display.
"""

from __future__ import annotations

import argparse
import sys

from vislight import cli  # the Ctrl-C handler is in already: vislight_ui/__init__.py


def has_display() -> bool:
    """True when an X or Wayland display answers (a window can be opened)."""
    from vislight.core.display import display_problem

    return display_problem() is None


def add_gui_arguments(p: argparse.ArgumentParser) -> None:
    """Arguments of ``vislight gui``."""
    p.add_argument("scene", nargs="?", help="scene file, or a shipped scene's name (a file of "
                   "that name in the working folder wins), to open (default: the default scene)")
    p.add_argument("--screenshot", metavar="OUT.png",
                   help="render the window, save it to OUT.png and exit")
    p.add_argument("--size", metavar="WxH", default=None, help="window size (default 1400x900)")
    p.add_argument("--lesson", metavar="N", type=int, default=None,
                   help="open the Lessons dock on lesson N (Help > Lessons)")
    p.add_argument("--lang", choices=("en", "hr"), default=None,
                   help="the GUI's language (default: the system locale's, else English)")


def check_gui_extra() -> None:
    """Raise one line saying what to install when PySide6 or pyvistaqt is missing.

    Raises
    ------
    VislightError
        Naming the missing package and ``pip install "vislight[gui]"``.
    """
    import importlib

    for module in ("PySide6", "pyvistaqt"):
        try:
            importlib.import_module(module)
        except ImportError:
            from vislight.core.errors import VislightError

            raise VislightError(f'the GUI needs {module}, which is not installed: '
                                f'pip install "vislight[gui]"', "gui") from None


def run_gui(args: argparse.Namespace) -> int:
    """Open the main window (imports Qt only now).

    The scene file is looked at first (a FIFO, a device, a folder, a missing file: one
    line at once), before Qt, VTK and the display are asked about anything.
    """
    if getattr(args, "scene", None):
        from vislight.core.errors import SceneError
        from vislight.core.input_files import check_input_file
        from vislight.core.resources import find_scene
        from vislight.scene.load import MAX_SCENE_BYTES

        check_input_file(find_scene(args.scene), "a scene file (.toml)", MAX_SCENE_BYTES,
                         SceneError)
    check_gui_extra()
    from vislight.core.display import display_problem

    problem = display_problem()  # before Qt, which aborts the process on a dead display
    if problem is not None:
        from vislight.core.errors import VislightError

        raise VislightError(
            f"{problem}: run it on a desktop, under xvfb-run, or use "
            "`vislight run` to render headless", "gui"
        )
    from vislight_ui.app import run_app

    return run_app(args)


def wants_gui(argv: list[str]) -> bool:
    """``vislight run`` opens the GUI when there is a display, unless told otherwise.

    ``--headless`` or an output folder (``-o``/``--out``) asks for the headless renders.
    """
    asked_files = any(a in ("-o", "--out", "--output") or a.startswith(("--out=", "--output="))
                      for a in argv)
    return argv[:1] == ["run"] and has_display() and "--headless" not in argv and not asked_files


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``vislight`` command."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if wants_gui(argv):
        argv = ["gui", *argv[1:2]] if len(argv) > 1 and not argv[1].startswith("-") else ["gui"]
    return cli.main(argv, extra={
        "gui": ("vislight_ui.main_gui_command", "open the desktop GUI"),
        "lesson": ("vislight_ui.lesson_command", "open the GUI on a lesson (or --screenshot it)"),
    })


if __name__ == "__main__":
    sys.exit(main())
