"""The ``gui`` subcommand, registered by :mod:`ui.main`."""

from ui.main import add_gui_arguments as add_arguments
from ui.main import run_gui as run

__all__ = ["add_arguments", "run"]
