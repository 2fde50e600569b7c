"""The ``gui`` subcommand, registered by :mod:`vislight_ui.main`."""

from vislight_ui.main import add_gui_arguments as add_arguments
from vislight_ui.main import run_gui as run

__all__ = ["add_arguments", "run"]
