"""The ``vislight`` command line: one module per subcommand.

Each module in :data:`COMMANDS` has ``add_arguments(parser)`` and ``run(args) -> int``;
heavy imports (VTK, matplotlib) happen inside ``run`` so ``--help`` stays fast. Errors in
user input print one line (``error: FILE: FIELD: what was expected``) and exit with 2; a
removed working folder too. A closed stdout pipe ends the command quietly with 141, a
stdout that cannot be written is one line and 1 (:mod:`vislight.cli.streams`).
"""

from __future__ import annotations

import argparse
import importlib
import logging
import os
import re
import sys
import warnings

from vislight._version import __version__
from vislight.cli.streams import StdoutError
from vislight.core import log
from vislight.core.errors import VislightError

LOG = logging.getLogger(__name__)

#: subcommand -> (module, one-line help)
COMMANDS: dict[str, tuple[str, str]] = {
    "render": ("vislight.cli.render", "render a scene offscreen to a PNG"),
    "compare": ("vislight.cli.compare", "render through VTK and the exact reference; print the error"),
    "normals": ("vislight.cli.normals", "normals diagnostics and a render with the normals as arrows"),
    "transforms": ("vislight.cli.transforms", "normal-matrix error against anisotropy and shear"),
    "bench": ("vislight.cli.bench", "sweep shapes x shading x resolution: frame time against error"),
    "paraview": ("vislight.cli.paraview", "write a pvbatch script: the scene in ParaView, our lighting"),
    "run": ("vislight.cli.run", "the main job without a display: render the shipped scenes to out/"),
}


VERBOSE_HELP = ("say more on stderr: -v what is read, chosen and written; -vv also timings "
                "and a bug's traceback (VISLIGHT_TRACEBACK=1 is -vv; VISLIGHT_LOG=LEVEL)")


class OneLineParser(argparse.ArgumentParser):
    """argparse, with usage errors on one line like every other error (exit 2).

    ``error: --frames: invalid int value: 'abc' (see vislight render --help)`` instead of
    the usage block; a value that starts with a minus sign and a digit (``--size -5x10``)
    is taken as the option's value, so the check of that value says what is wrong.
    """

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        # argparse takes "-5x10" for an option ("expected one argument"); no option of
        # ours starts with a digit, so anything like "-5..." is a value
        self._negative_number_matcher = re.compile(r"^-\.?\d")

    def _print_message(self, message, file=None):
        """Write ``--help`` / ``--version`` text; a write that fails is not swallowed.

        argparse ignores an ``OSError`` here, so ``vislight --help > /dev/full`` printed
        nothing and exited 0; the failure goes to :mod:`vislight.cli.streams` instead (a
        closed pipe: quiet 141, a full disk: one line and 1), as every command's output does.
        """
        if message:
            (file or sys.stderr).write(message)

    def error(self, message: str):
        """Print one line, ``error: FIELD: what``, and exit with 2."""
        m = re.match(r"argument ([^:]+): (.*)", " ".join(message.split()), re.S)
        field, what = (m.group(1), m.group(2)) if m else (self.prog, " ".join(message.split()))
        if len(what) > 300:  # an argument's value is echoed: keep the line a line
            what = f"{what[:150]}...{what[-140:]}"
        self.exit(2, f"error: {field}: {what} (see {self.prog} --help)\n")


def build_parser(extra: dict[str, tuple[str, str]] | None = None) -> argparse.ArgumentParser:
    """Build the argument parser with every available subcommand."""
    parser = OneLineParser(
        prog="vislight",
        description="A lab for the Phong illumination model (VTK + custom GLSL).",
    )
    parser.add_argument("--version", action="version", version=f"vislight {__version__}")
    parser.add_argument("-v", "--verbose", action="count", default=0, help=VERBOSE_HELP)
    # -v after the command too (``vislight render x.toml -v``), as users type it
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("-v", "--verbose", action="count", default=argparse.SUPPRESS,
                        help=VERBOSE_HELP)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    table = {**COMMANDS, **(extra or {})}
    for name, (module, help_text) in table.items():
        p = sub.add_parser(name, help=help_text, description=help_text, parents=[common])
        mod = importlib.import_module(module)
        mod.add_arguments(p)
        p.set_defaults(_run=mod.run)
    return parser


def main(argv: list[str] | None = None, extra: dict[str, tuple[str, str]] | None = None) -> int:
    """Run the command line; return the exit code."""
    from vislight.cli import streams
    from vislight.core import interrupt as signals
    from vislight.core.display import display_problem

    if sys.platform.startswith("linux") and display_problem() is not None:
        # no display, or one that does not answer: go straight to EGL, rather than have
        # VTK try X first and print "bad X server connection" before falling back to it
        os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

    previous = signals.install()  # Ctrl-C / SIGTERM: one line, 130 / 143, no temp files
    try:
        with streams.guarded():  # a closed or full stdout: quiet 141, or one line and 1
            return _main(argv, extra)
    except streams.StdoutError as exc:
        return streams.exit_code(exc)
    finally:
        signals.restore(previous)


def _main(argv: list[str] | None, extra: dict[str, tuple[str, str]] | None) -> int:
    parser = build_parser(extra)
    args = parser.parse_args(argv)
    log.configure(getattr(args, "verbose", 0))
    if not getattr(args, "_run", None):
        parser.print_help()
        return 0
    try:
        with warnings.catch_warnings():
            # numpy's overflow/invalid warnings: the results are checked for NaN/Inf anyway
            warnings.filterwarnings("ignore", category=RuntimeWarning, module=r"vislight\.")
            return int(args._run(args) or 0)
    except StdoutError:
        raise  # not a bug: main says it (a closed pipe: nothing; a full stdout: one line)
    except VislightError as exc:
        LOG.error("%s", exc.one_line(), exc_info=log.tracebacks_on())
        return 2
    except Exception as exc:  # a bug, not bad input: still one line, unless asked for more
        from vislight.core.input_files import WORKING_FOLDER_GONE, working_folder_gone

        if isinstance(exc, OSError) and working_folder_gone():  # the user's doing, not a bug
            LOG.error("%s", WORKING_FOLDER_GONE)
            return 2
        what = " ".join(str(exc).splitlines()) or type(exc).__name__
        if log.tracebacks_on():  # -vv or VISLIGHT_TRACEBACK=1: the traceback, then the line
            LOG.error("internal error (%s: %s)", type(exc).__name__, what, exc_info=True)
        else:
            LOG.error("internal error (%s: %s); rerun with -vv (or VISLIGHT_TRACEBACK=1) "
                      "for the traceback", type(exc).__name__, what)
        return 1
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
