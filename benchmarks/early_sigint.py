"""Ctrl-C in the first moments of ``vislight``: how many runs still print a traceback.

Starts the real console script (``.venv/bin/vislight render ...``) and ``python -m vislight
render ...``, sends SIGINT ``d`` ms after the process was started (``d`` = 0, 1, ... 120 by
default, several runs each) and sorts what came back:

* ``clean``: exit 130 and stderr exactly ``interrupted``;
* ``killed``: death by SIGINT itself (the signal came before Python installed any handler;
  the shell reports 130 too, nothing is printed);
* ``BAD start-up``: Python's own start-up printed a traceback, before any vislight line
  but the import of its handler ran: "Fatal Python error: init_import_site" (``site`` and
  the ``.pth`` files; here setuptools' editable finder), a ``KeyboardInterrupt`` in the
  import machinery or the console script's import line, or "Failed checking if argv[0] is
  an import path entry" (CPython prints it and goes on: the handler then exits 130);
* ``lost at start-up``: the ``KeyboardInterrupt`` hit a weakref callback of importlib's
  module locks, which Python prints as "Exception ignored" and goes on from, or a ``.pth``
  line, where ``site`` prints "Error processing line" and goes on: the command runs to its
  end (Python's, before vislight's first line: nothing there to catch it with);
* ``BAD ours``: anything else: a traceback through vislight's code past its first module,
  another exit code, a lost Ctrl-C (a render that finished).

Usage::

    .venv/bin/python benchmarks/early_sigint.py [--runs 3] [--max-ms 120] [--scene default]

Prints one line per command: the counts, and the delays at which a bad run happened.
"""

from __future__ import annotations

import argparse
import collections
import importlib.util
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _as_from_a_terminal() -> None:
    """In the child: SIGINT and SIGTERM at their defaults. Started from a script's
    background job (``cmd &``) this script inherits an ignored SIGINT, which the command
    rightly keeps: every run then 'lost' its Ctrl-C and the figures measured nothing."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


def one_run(cmd: list[str], delay_s: float, cwd: str) -> tuple[str, str, str]:
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            preexec_fn=_as_from_a_terminal)
    t0 = time.perf_counter()
    while time.perf_counter() - t0 < delay_s:  # busy wait: sleep() is too coarse at 1 ms
        pass
    proc.send_signal(signal.SIGINT)
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        return "BAD ours", "hung", ""
    text = err.decode(errors="replace")
    if proc.returncode == -signal.SIGINT and text == "":
        return "killed", "", text
    if proc.returncode == 130 and text == "interrupted\n":
        return "clean", "", text
    lines = text.strip().splitlines()
    why = f"rc={proc.returncode} {lines[:1]} ... {lines[-3:]}"
    if text.startswith(STARTUP_FAILURES) or (proc.returncode == 1 and text == "KeyboardInterrupt\n"):
        # (the second: no frame at all, CPython reading or compiling the console script)
        return "BAD start-up", why, text
    if text.startswith(SITE_SWALLOWED):
        # site.py runs each .pth line under "except Exception": a KeyboardInterrupt that
        # Python wrapped (a RuntimeError from __set_name__) is printed and skipped, the rest
        # of the .pth (here the editable finder) ignored; the command then runs on
        return ("lost at start-up" if proc.returncode == 0 else "BAD start-up"), why, text
    if text.startswith(IMPORTLIB_SWALLOWED):
        # the KeyboardInterrupt hit a weakref callback of the import machinery, which Python
        # reports as "ignored" and goes on: the Ctrl-C is lost (before vislight's handler)
        return "lost at start-up", why, text
    if text.startswith(CPYTHON_WENT_ON):  # Python printed the Ctrl-C and went on
        return ("BAD start-up" if proc.returncode == 130 and text.endswith("interrupted\n")
                else "BAD ours"), why, text
    if text.startswith("Traceback") and text.rstrip().endswith("KeyboardInterrupt"):
        files = [ln.split('"')[1] for ln in lines if ln.startswith('  File "')]
        # a late Ctrl-C has a frame in one of vislight's modules (the import that was
        # running): judge by those; the standard library's and the import machinery's
        # frames alone are Python's start-up
        ours = [f for f in files if f.startswith(OUR_FOLDERS) and not f.endswith(BOOTSTRAP_FILES)]
        return ("BAD ours" if ours else "BAD start-up"), why, text
    return "BAD ours", why, text


#: the files a traceback may pass through when Ctrl-C lands before vislight's handler is
#: in, without any of vislight's code but the way to the handler having run (the same list
#: as tests/test_signals.py)
BOOTSTRAP_FILES = ("ui/__init__.py", "vislight/__init__.py", "vislight/core/__init__.py",
                   "vislight/core/interrupt.py", "runpy.py", "_finder.py")  # (the last:
# setuptools' editable finder, part of the import machinery of a ``pip install -e``)
#: where the measured vislight's own modules are (this interpreter's: run the script with
#: another checkout's python to measure that one)
_CODE = Path(importlib.util.find_spec("vislight").origin).parents[1]
OUR_FOLDERS = (str(_CODE / "vislight") + os.sep, str(_CODE / "ui") + os.sep)
#: Python's own start-up failing on the KeyboardInterrupt
STARTUP_FAILURES = ("Fatal Python error: init_", "python: failed to set __main__.__loader__",
                    "Could not import runpy module")
#: a KeyboardInterrupt in importlib's module-lock weakref callback: "ignored" (unraisable)
IMPORTLIB_SWALLOWED = "Exception ignored in: <function _get_module_lock.<locals>.cb"
#: site.py reporting a .pth line that raised (a wrapped KeyboardInterrupt) and going on
SITE_SWALLOWED = "Error processing line "
#: Python's start-up printing the KeyboardInterrupt and going on (CPython's main.c)
CPYTHON_WENT_ON = "Failed checking if argv[0] is an import path entry"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3, help="runs per delay")
    ap.add_argument("--max-ms", type=int, default=120)
    ap.add_argument("--step-ms", type=int, default=1)
    ap.add_argument("--scene", default="default")
    ap.add_argument("--only", choices=("script", "module"), default=None)
    a = ap.parse_args()
    venv_bin = Path(sys.executable).parent
    scene = str(ROOT / "data" / "scenes" / f"{a.scene}.toml")
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "x.png")
        commands = {
            "script": [str(venv_bin / "vislight"), "render", scene, "-o", out],
            "module": [sys.executable, "-m", "vislight", "render", scene, "-o", out],
        }
        load = " ".join(f"{x:.2f}" for x in os.getloadavg())
        print(f"code: {_CODE}; load: {load}; "
              f"delays 0..{a.max_ms} ms step {a.step_ms}, {a.runs} runs each")
        for name, cmd in commands.items():
            if a.only and name != a.only:
                continue
            counts: collections.Counter = collections.Counter()
            bad: dict[int, list[str]] = collections.defaultdict(list)
            at: dict[str, list[int]] = collections.defaultdict(list)
            for _ in range(a.runs):
                for ms in range(0, a.max_ms + 1, a.step_ms):
                    kind, why, text = one_run(cmd, ms / 1000, tmp)
                    counts["traceback"] += "Traceback" in text
                    counts["multi-line"] += len(text.splitlines()) > 1
                    counts[kind] += 1
                    at[kind].append(ms)
                    if kind == "BAD ours":
                        bad[ms].append(why)
                    leftover = [p for p in os.listdir(tmp)]
                    if leftover:
                        counts["files left"] += 1
                        print(f"       left at {ms} ms: {leftover}")
                        for p in leftover:
                            os.remove(os.path.join(tmp, p))
            total = sum(counts[k] for k in ("clean", "killed", "BAD start-up", "lost at start-up",
                                             "BAD ours"))
            def seen(kind, counts=counts, at=at):
                return f"{counts[kind]}" + (f" (at {min(at[kind])}..{max(at[kind])} ms)"
                                            if at[kind] else "")

            print(f"{name:6s} {' '.join(cmd[:2])} ...: {total} runs: clean {seen('clean')}, "
                  f"killed by SIGINT {seen('killed')}, BAD start-up {seen('BAD start-up')}, "
                  f"lost at start-up {seen('lost at start-up')}, "
                  f"BAD ours {seen('BAD ours')}; stderr with 'Traceback' {counts['traceback']}, "
                  f"with more than one line {counts['multi-line']}, "
                  f"files left {counts['files left']}")
            if bad:
                print(f"       bad at ms: {sorted(bad)[:40]}{' ...' if len(bad) > 40 else ''}; "
                      f"e.g. {next(iter(bad.values()))[0]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
