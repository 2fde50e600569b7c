"""The ``vislight`` command line: one module per subcommand.

Each module in :data:`COMMANDS` has ``add_arguments(parser)`` and ``run(args) -> int``;
heavy imports (VTK, matplotlib) happen inside ``run`` so ``--help`` stays fast. Errors in
user input print one line (``error: FILE: FIELD: what was expected``) and exit with 2.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import warnings

from vislight import __version__
from vislight.core.errors import VislightError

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


def build_parser(extra: dict[str, tuple[str, str]] | None = None) -> argparse.ArgumentParser:
    """Build the argument parser with every available subcommand."""
    parser = argparse.ArgumentParser(
        prog="vislight",
        description="A lab for the Phong illumination model (VTK + custom GLSL).",
    )
    parser.add_argument("--version", action="version", version=f"vislight {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    table = {**COMMANDS, **(extra or {})}
    for name, (module, help_text) in table.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        mod = importlib.import_module(module)
        mod.add_arguments(p)
        p.set_defaults(_run=mod.run)
    return parser


def main(argv: list[str] | None = None, extra: dict[str, tuple[str, str]] | None = None) -> int:
    """Run the command line; return the exit code."""
    if sys.platform.startswith("linux") and not (
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    ):
        # no display: go straight to EGL, rather than have VTK try X first and print
        # "bad X server connection" on stderr before falling back to it
        os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    parser = build_parser(extra)
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 0
    try:
        with warnings.catch_warnings():
            # numpy's overflow/invalid warnings: the results are checked for NaN/Inf anyway
            warnings.filterwarnings("ignore", category=RuntimeWarning, module=r"vislight\.")
            return int(args._run(args) or 0)
    except VislightError as exc:
        print(f"error: {' '.join(exc.one_line().splitlines())}", file=sys.stderr)
        return 2
    except Exception as exc:  # a bug, not bad input: still one line, unless asked for more
        if os.environ.get("VISLIGHT_TRACEBACK"):
            raise
        what = " ".join(str(exc).splitlines()) or type(exc).__name__
        print(f"error: internal error ({type(exc).__name__}: {what}); "
              "rerun with VISLIGHT_TRACEBACK=1 for the traceback", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
