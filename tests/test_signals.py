"""Ctrl-C and SIGTERM at several moments: one line, exit 130 / 143, nothing half-written.

Every test runs ``vislight`` (or a small script using its handler) as a real subprocess and
sends it a real signal.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

VISLIGHT = Path(sys.executable).parent / "vislight"
SCENE = '[window]\nsize = [160, 120]\n[[objects]]\nresolution = 24\n'
CODES = {signal.SIGINT: (130, "interrupted\n"), signal.SIGTERM: (143, "interrupted (SIGTERM)\n")}


def handler_installed(pid: int) -> bool:
    """True once the process catches SIGTERM (which Python itself never does): ours is in."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("SigCgt:"):
                    return bool(int(line.split()[1], 16) & (1 << (signal.SIGTERM - 1)))
    except FileNotFoundError:
        pass
    return False


def wait_for(test, timeout: float = 60.0, step: float = 0.002) -> None:
    deadline = time.monotonic() + timeout
    while not test():
        if time.monotonic() > deadline:
            raise AssertionError("timed out waiting")
        time.sleep(step)


def start(args, cwd, **kwargs) -> subprocess.Popen:
    return subprocess.Popen([str(a) for a in args], cwd=cwd, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, **kwargs)


def finish(proc: subprocess.Popen, sig, timeout: float = 60.0) -> tuple[int, str]:
    proc.send_signal(sig)
    try:
        _, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        raise
    return proc.returncode, err


def assert_clean(folder: Path) -> None:
    """No temporary file, no partial output: the folder holds what it held before."""
    names = sorted(p.name for p in folder.rglob("*")) if folder.exists() else []
    assert names == [], f"left behind: {names}"


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["INT", "TERM"])
@pytest.mark.parametrize("moment", ["imports", 0.6, 2.5])
def test_render_interrupted_at_any_moment(tmp_path, sig, moment):
    (tmp_path / "s.toml").write_text(SCENE)
    out = tmp_path / "out"
    proc = start([VISLIGHT, "render", "s.toml", "--frames", "10000", "-o", out / "x.png"],
                 tmp_path)
    if moment == "imports":  # the handler is in and the heavy imports have just begun
        wait_for(lambda: handler_installed(proc.pid) or proc.poll() is not None)
    else:
        time.sleep(moment)
    assert proc.poll() is None, "it ended before the signal"
    rc, err = finish(proc, sig)
    assert (rc, err) == CODES[sig]
    assert_clean(out)


# --- the first moments: before, while and after the handler goes in ------------------------

#: the files a KeyboardInterrupt's traceback may pass through when Ctrl-C lands before the
#: handler is in: the console script's own import line, the import machinery, and the
#: modules on the way to the handler (vislight_ui/__init__.py's first statement imports
#: vislight.core.interrupt and installs it; for ``python -m vislight``, vislight/__init__.py
#: does). A frame anywhere else (ui/main.py, vislight/cli/...) means it went in too late.
BOOTSTRAP_FILES = ("ui/__init__.py", "vislight/__init__.py", "vislight/core/__init__.py",
                   "vislight/core/interrupt.py", "runpy.py", "_finder.py")  # (the last:
# setuptools' editable finder, part of the import machinery of a ``pip install -e``)
#: where our modules are
OUR_FOLDERS = tuple(str(Path(__file__).resolve().parents[1] / d) + os.sep for d in ("vislight", "ui"))
#: Python's own start-up failing on the KeyboardInterrupt, before any vislight line runs
#: (while ``site`` imports the .pth files: setuptools' editable finder is one)
STARTUP_FAILURES = ("Fatal Python error: init_", "python: failed to set __main__.__loader__",
                    "Could not import runpy module")
#: a KeyboardInterrupt with no frame at all, exit 1: raised while CPython read or compiled
#: the console script, before its first line ran (any line of ours, the script's own
#: import line included, would show as a frame; and once the handler is in it says
#: "interrupted"); seen once at 40 ms under load
FRAMELESS = "KeyboardInterrupt\n"
#: CPython's start-up printing a KeyboardInterrupt and going on (Modules/main.c, checking the
#: console script's path as an import path entry); a render would then finish, the Ctrl-C lost
CPYTHON_WENT_ON = "Failed checking if argv[0] is an import path entry"
#: a KeyboardInterrupt in a weakref callback of importlib's module locks, before any vislight
#: line: Python prints "Exception ignored" and goes on (nothing can catch it; about 1 in 300
#: early signals under load): the command then runs to its end
IMPORTLIB_SWALLOWED = "Exception ignored in: <function _get_module_lock.<locals>.cb"
#: the same in ``site``, which runs each .pth line under ``except Exception`` (a wrapped
#: KeyboardInterrupt: "Error processing line 1 of ...pth", the rest of the file skipped)
SITE_SWALLOWED = "Error processing line "


def early_outcome(sig, rc: int, err: str) -> str:
    """What a signal early in the start-up gave: "clean", "before" (Python not yet ours) or
    "late: ..." (a traceback from code run after the first vislight module began)."""
    if (rc, err) == CODES[sig]:
        return "clean"
    if rc == -sig and err == "":  # killed by the signal before Python installed its handler
        return "before"
    if sig == signal.SIGINT and err.startswith(STARTUP_FAILURES):
        return "before"
    if sig == signal.SIGINT and rc == 1 and err == FRAMELESS:
        return "before"
    if sig == signal.SIGINT and err.startswith((IMPORTLIB_SWALLOWED, SITE_SWALLOWED)):
        return "lost"  # Python's import machinery or site reported it and went on
    if sig == signal.SIGINT and err.startswith(CPYTHON_WENT_ON):
        # CPython printed the Ctrl-C of its start-up and went on: the handler must end it
        if rc == 130 and err.endswith("KeyboardInterrupt\ninterrupted\n"):
            return "before"
        return f"late: Python went on from a Ctrl-C, exit {rc}"
    if sig == signal.SIGINT and err.startswith("Traceback") and err.rstrip().endswith(
            "KeyboardInterrupt"):
        files = [ln.split('"')[1] for ln in err.splitlines() if ln.startswith('  File "')]
        # a late Ctrl-C has a frame in one of our modules (the import that was running);
        # the standard library's and the import machinery's frames alone are Python's
        ours = [f for f in files if f.startswith(OUR_FOLDERS) and not f.endswith(BOOTSTRAP_FILES)]
        if not ours:
            return "before"
        return f"late: a traceback through {ours[0]}"
    return f"late: exit {rc}, stderr {err[-300:]!r}"


COMMANDS = {"script": [VISLIGHT], "module": [sys.executable, "-m", "vislight"]}


@pytest.mark.parametrize("command", ["script", "module"])
def test_ctrl_c_in_the_first_milliseconds(tmp_path, command):
    """Ctrl-C / SIGTERM 0, 5, 10, 20, 40 (and up to 100) ms after the start.

    Whatever the moment and the machine's load, each outcome must be one of: the one line
    and exit 130 / 143, or a death before any vislight line ran (the interpreter's own
    start-up). The moments that land after the handler prove it says one line; the ones
    before it (here a few tens of ms) cannot be judged by timing alone, and the next test
    checks deterministically that nothing runs between our first module and the handler.
    """
    (tmp_path / "s.toml").write_text(SCENE)
    cmd = [*COMMANDS[command], "render", "s.toml", "-o", tmp_path / "out" / "x.png"]
    outcomes: dict[str, list] = {}
    for ms in (0, 5, 10, 20, 40, 0, 5, 10, 20, 40, 15, 30, 60, 100):
        for sig in (signal.SIGINT, signal.SIGTERM):
            proc = start(cmd, tmp_path)
            t0 = time.perf_counter()
            while time.perf_counter() - t0 < ms / 1000:  # sleep() is too coarse here
                pass
            rc, err = finish(proc, sig)
            outcome = early_outcome(sig, rc, err)
            outcomes.setdefault(outcome, []).append((ms, sig.name, err))
            if outcome == "lost":  # Python's, not ours: the render finished and wrote its file
                shutil.rmtree(tmp_path / "out", ignore_errors=True)
            assert_clean(tmp_path / "out")
    late = {k: v for k, v in outcomes.items() if k.startswith("late")}
    assert not late, late
    # under a heavy load every moment above may fall in the interpreter's start-up: then go
    # later until one lands after the handler (proves the test saw our handler at all)
    delay = 0.15
    while "clean" not in outcomes and delay < 5:
        proc = start(cmd, tmp_path)
        time.sleep(delay)
        rc, err = finish(proc, signal.SIGINT)
        outcomes.setdefault(early_outcome(signal.SIGINT, rc, err), []).append((delay, err))
        delay *= 2
    assert set(outcomes) <= {"clean", "before", "lost"}, outcomes
    assert "clean" in outcomes, outcomes


#: a sitecustomize (run by ``site``, before the command's first line) that records, with an
#: audit hook, every module imported while Python's own SIGINT handler is still the one
IMPORTS_BEFORE_HANDLER = """
import _signal, atexit, os, sys

_default = _signal.getsignal(_signal.SIGINT)
_seen = []

def _hook(event, args):
    if event == "import" and _signal.getsignal(_signal.SIGINT) is _default:
        _seen.append(args[0])

def _report():
    handler = _signal.getsignal(_signal.SIGINT)
    with open(os.environ["IMPORTS_LOG"], "w") as f:
        f.write(getattr(handler, "__module__", None) or repr(handler))
        f.write("\\n" + "\\n".join(_seen) + "\\n")

sys.addaudithook(_hook)
atexit.register(_report)
"""


@pytest.mark.parametrize("command", ["script", "module"])
def test_nothing_is_imported_before_the_handler_but_its_own_module(tmp_path, command):
    """Deterministic: from the first vislight module to the handler, no other import.

    Today's bug (the handler installed by vislight.cli, after argparse, pathlib and the
    rest) shows here as a list of modules imported in between, whatever the timing.
    """
    (tmp_path / "site" / "sitecustomize.py").parent.mkdir()
    (tmp_path / "site" / "sitecustomize.py").write_text(IMPORTS_BEFORE_HANDLER)
    log = tmp_path / "imports.log"
    env = {**os.environ, "PYTHONPATH": str(tmp_path / "site"), "IMPORTS_LOG": str(log)}
    r = subprocess.run([str(a) for a in COMMANDS[command]] + ["--version"], cwd=tmp_path,
                       env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "vislight" in r.stdout, r.stderr
    assert log.exists(), r.stderr + r.stdout
    handler, *imported = log.read_text().splitlines()
    assert handler.startswith("vislight."), handler  # ours was in for the rest of the run
    first = next(i for i, m in enumerate(imported) if m.startswith("vislight"))
    between = imported[first:]  # (a submodule's audit event comes before its parent's)
    expected = {"vislight", "vislight.core", "vislight.core.interrupt"}
    if command == "script":
        expected |= {"vislight_ui", "vislight_ui.main"}  # the console script's line
    assert sorted(between) == sorted(expected), between


def test_import_vislight_installs_no_handler():
    """The API's ``import vislight`` (and vislight_ui, and the bootstrap module) keep the
    program's own handlers: only the vislight command installs ours."""
    code = ("import signal, vislight, vislight_ui, vislight.core.interrupt, vislight.api\n"
            "print(signal.getsignal(signal.SIGINT) is signal.default_int_handler,"
            " signal.getsignal(signal.SIGTERM) is signal.SIG_DFL)")
    for args in (["-c", code], ["-m", "vislight_ui.__init__"]):
        r = subprocess.run([sys.executable, *args], capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stderr
        if args[0] == "-c":
            assert r.stdout.split() == ["True", "True"], r.stdout


VTK_CALLBACK = """
import os, signal, sys
if sys.argv[1] == "ours":
    from vislight.cli import signals
    signals.install()
from vislight.render.scene_view import SceneView
from vislight.scene import parse_scene

view = SceneView(parse_scene({"window": {"size": [64, 48]}, "objects": [{"resolution": 8}]}))
view.renderer.AddObserver("StartEvent", lambda *_: os.kill(os.getpid(), signal.SIGINT))
view.render()
print("survived")
"""


def test_ctrl_c_inside_a_vtk_observer_callback(tmp_path):
    r = subprocess.run([sys.executable, "-c", VTK_CALLBACK, "ours"], capture_output=True,
                       text=True, timeout=120)
    assert (r.returncode, r.stderr, r.stdout) == (130, "interrupted\n", "")
    # without the handler, the same Ctrl-C leaves through VTK's wrapper (the bug this fixes;
    # VTK 9.7: "Caught a Ctrl-C within python, exiting program.", exit 1, no cleanup)
    r = subprocess.run([sys.executable, "-c", VTK_CALLBACK, "python"], capture_output=True,
                       text=True, timeout=120)
    assert r.returncode != 130 and "survived" not in r.stdout, r.stderr


WRITING = """
import sys, time
from vislight.cli import signals
signals.install()
from vislight.core.atomic_write import atomic_output

with atomic_output(sys.argv[1]) as tmp:
    tmp.write_bytes(b"partial" * 10000)
    print("writing", flush=True)
    time.sleep(60)
"""


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["INT", "TERM"])
def test_a_signal_while_writing_leaves_the_old_file_and_no_temporary(tmp_path, sig):
    old = tmp_path / "results.csv"
    old.write_text("old\n")
    for target in (old, tmp_path / "new" / "deeper" / "results.csv"):
        proc = start([sys.executable, "-c", WRITING, target], tmp_path)
        assert proc.stdout.readline() == "writing\n"
        temps = [p for p in target.parent.iterdir() if p.name.startswith(".results.")]
        assert len(temps) == 1, "the temporary file should exist while writing"
        rc, err = finish(proc, sig)
        assert (rc, err) == CODES[sig]
    assert old.read_text() == "old\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["results.csv"]  # no new/ folder


def test_sigterm_while_bench_writes(tmp_path):
    out = tmp_path / "bench"
    proc = start([VISLIGHT, "bench", "--quick", "--size", "32x24", "--frames", "2", "-o", out],
                 tmp_path)
    wait_for(lambda: out.exists() or proc.poll() is not None, timeout=240, step=0.001)
    rc, err = finish(proc, signal.SIGTERM)
    assert rc == 143 and err.endswith("interrupted (SIGTERM)\n"), err
    left = sorted(p.name for p in out.iterdir()) if out.exists() else []
    assert not [n for n in left if n.startswith(".")], left
    # whatever is there is whole: results.csv and results.json are written before charts
    if "results.json" in left:
        import json

        json.loads((out / "results.json").read_text())


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs the X server of pytest-xvfb")
def test_ctrl_c_in_the_gui_event_loop(tmp_path):
    (tmp_path / "s.toml").write_text(SCENE)
    proc = start([VISLIGHT, "gui", "s.toml", "--size", "400x300"], tmp_path,
                 env={**os.environ, "VISLIGHT_RECOVERY_DIR": str(tmp_path / "rec")})
    wait_for(lambda: handler_installed(proc.pid) or proc.poll() is not None)
    time.sleep(6.0)  # the window is up and Qt's loop (C++) is running
    assert proc.poll() is None, proc.stderr.read()
    t0 = time.monotonic()
    rc, err = finish(proc, signal.SIGINT, timeout=30)
    assert (rc, err.splitlines()[-1:]) == (130, ["interrupted"]), err
    assert time.monotonic() - t0 < 5.0, "the Qt loop should wake Python within a second"


GUI_EDIT_THEN_SIGNAL = """
import os, signal, sys
from PySide6 import QtCore, QtWidgets
from vislight_ui.app import application
from vislight_ui.main import main

def edit_then_signal():
    app = QtWidgets.QApplication.instance()
    win = next(w for w in app.topLevelWidgets() if hasattr(w, "doc"))
    win.doc.set("window.background", [0.25, 0.5, 0.75])  # unsaved work
    os.kill(os.getpid(), signal.SIGTERM)

application()
QtCore.QTimer.singleShot(3000, edit_then_signal)
sys.exit(main(["gui", sys.argv[1], "--size", "400x300"]))
"""


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs the X server of pytest-xvfb")
def test_sigterm_in_the_gui_keeps_the_unsaved_scene(tmp_path):
    scene = tmp_path / "s.toml"
    scene.write_text(SCENE)
    rec = tmp_path / "rec"
    r = subprocess.run([sys.executable, "-c", GUI_EDIT_THEN_SIGNAL, scene], cwd=tmp_path,
                       capture_output=True, text=True, timeout=120,
                       env={**os.environ, "VISLIGHT_RECOVERY_DIR": str(rec)})
    assert (r.returncode, r.stderr.splitlines()[-1:]) == (143, ["interrupted (SIGTERM)"]), r.stderr
    kept = list(rec.glob("*.toml"))
    assert len(kept) == 1 and "0.75" in kept[0].read_text(), kept
    assert scene.read_text() == SCENE  # the user's file itself is untouched


def test_a_ctrl_c_python_printed_at_start_up_and_went_on_from_still_ends_the_command():
    """CPython prints a KeyboardInterrupt raised while it checks the script's path (before
    any of our code) and goes on: without a look at ``sys.last_value`` the Ctrl-C is lost
    and the render runs to the end (seen about once in 300 early signals)."""
    code = ("import sys; sys.argv[0] = '/usr/bin/vislight'\n"
            "sys.last_value = KeyboardInterrupt()  # as PyErr_Print leaves it\n"
            "import vislight_ui\n"
            "print('went on')\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert (r.returncode, r.stderr, r.stdout) == (130, "interrupted\n", "")


def test_a_keyboardinterrupt_that_escapes_is_one_line_too():
    """The command's excepthook: a KeyboardInterrupt raised with Python's own handler back
    (a library that restores it, or raises it itself) still ends in one line and 130."""
    code = ("import sys; sys.argv[0] = '/usr/bin/vislight'\n"
            "import signal, vislight_ui\n"
            "assert signal.getsignal(signal.SIGINT).__module__ == 'vislight.core.interrupt'\n"
            "signal.signal(signal.SIGINT, signal.default_int_handler)\n"
            "import os; os.kill(os.getpid(), signal.SIGINT)\n"
            "import time; time.sleep(5)\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert (r.returncode, r.stderr) == (130, "interrupted\n")
    # and a program that only imports vislight_ui keeps Python's traceback and exit
    r = subprocess.run([sys.executable, "-c", code.replace("/usr/bin/vislight", "other")],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode != 130 and "AssertionError" in r.stderr
