"""The ``lesson`` subcommand: ``vislight lesson N [--screenshot OUT.png] [--lang hr|en]``.

The GUI on lesson ``N`` (the same as ``vislight gui --lesson N``); with ``--screenshot`` the
window is rendered (under Xvfb without a screen), saved and closed, for the docs.
"""

from __future__ import annotations

import argparse


def add_arguments(p: argparse.ArgumentParser) -> None:
    """Arguments of ``vislight lesson``."""
    p.add_argument("lesson", type=int, metavar="N", help="the lesson's number (1, 2, ...)")
    p.add_argument("--screenshot", metavar="OUT.png",
                   help="render the window on the lesson, save it to OUT.png and exit")
    p.add_argument("--size", metavar="WxH", default=None, help="window size (default 1400x900)")
    p.add_argument("--lang", choices=("en", "hr"), default=None,
                   help="the language (default: the system locale's, else English)")


def run(args: argparse.Namespace) -> int:
    """Open the GUI on the lesson."""
    from vislight_ui.main import run_gui

    args.scene = None
    return run_gui(args)
