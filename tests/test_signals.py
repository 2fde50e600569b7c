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


def as_from_a_terminal() -> None:
    """In the child, before exec: Ctrl-C and SIGTERM at their defaults, as a terminal gives
    them. A suite started from a script's background job (``cmd &``, nohup) inherits an
    ignored SIGINT, which the command rightly keeps ignored (see
    test_an_ignored_sigint_stays_ignored): without this every Ctrl-C test failed there."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


def start(args, cwd, **kwargs) -> subprocess.Popen:
    return subprocess.Popen([str(a) for a in args], cwd=cwd, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, preexec_fn=as_from_a_terminal,
                            **kwargs)


def run(args, **kwargs) -> subprocess.CompletedProcess:
    """``subprocess.run`` with the signals of a terminal (see :func:`as_from_a_terminal`)."""
    return subprocess.run([str(a) for a in args], capture_output=True, text=True,
                          preexec_fn=as_from_a_terminal, **kwargs)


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


@pytest.mark.render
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
#: handler is in: the console script's own import line and the modules on the way to the
#: handler (vislight_ui/__init__.py's first statement imports vislight.core.interrupt and
#: installs it; for ``python -m vislight``, vislight/__init__.py does). A frame anywhere
#: else in our code (ui/main.py, vislight/cli/...) means the handler went in too late.
BOOTSTRAP_FILES = ("ui/__init__.py", "vislight/__init__.py", "vislight/core/__init__.py",
                   "vislight/core/interrupt.py")
#: where our modules are
OUR_FOLDERS = tuple(str(Path(__file__).resolve().parents[1] / d) + os.sep for d in ("vislight", "ui"))
#: a sitecustomize whose audit hook writes MARK_FILE at the first import that happens while
#: our SIGINT handler is installed: from then on every signal is ours to handle. It tells
#: "the handler was in" from "Python's start-up" without reading any of CPython's messages
#: (which differ between Python versions)
HANDLER_MARK = """
import _signal, os, sys

_done = []

def _hook(event, args):
    if _done or event != "import":
        return
    handler = _signal.getsignal(_signal.SIGINT)
    if (getattr(handler, "__module__", None) or "").startswith("vislight"):
        _done.append(1)
        os.close(os.open(os.environ["MARK_FILE"], os.O_WRONLY | os.O_CREAT, 0o600))

sys.addaudithook(_hook)
"""


def our_frames(err: str) -> list[str]:
    """The files of our code, outside the bootstrap, that a traceback in ``err`` went through."""
    files = [ln.split('"')[1] for ln in err.splitlines() if ln.startswith('  File "')]
    return [f for f in files if f.startswith(OUR_FOLDERS) and not f.endswith(BOOTSTRAP_FILES)]


def early_outcome(sig, rc: int, err: str, handler_was_in: bool, out: Path) -> str:
    """What a signal early in the start-up gave, judged by properties, not by messages.

    "clean": the one line and exit 130 / 143. "lost": the render ran to its end and wrote
    a whole file (a Ctrl-C that Python's start-up or import machinery swallowed). "before":
    anything else, provided the handler had not yet been installed and no frame of our code
    past the bootstrap shows. Otherwise "late: ..." (a failure of ours).
    """
    if (rc, err) == CODES[sig]:
        return "clean"
    if our_frames(err):
        return f"late: a traceback through {our_frames(err)[0]}"
    if "internal error" in err or err.endswith("interrupted\n") and rc not in (130, 143):
        return f"late: exit {rc}, stderr {err[-300:]!r}"
    if rc == 0:
        written = sorted(out.rglob("*")) if out.exists() else []
        whole = [p for p in written if p.suffix == ".png" and p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"]
        return "lost" if whole and len(whole) == len(written) else f"late: exit 0 left {written}"
    if handler_was_in:  # our handler was in charge: it must have said the one line
        return f"late: exit {rc} with the handler in, stderr {err[-300:]!r}"
    return "before"


COMMANDS = {"script": [VISLIGHT], "module": [sys.executable, "-m", "vislight"]}


@pytest.mark.render
@pytest.mark.parametrize("command", ["script", "module"])
def test_ctrl_c_in_the_first_milliseconds(tmp_path, command):
    """Ctrl-C / SIGTERM 0, 5, 10, 20, 40 (and up to 100) ms after the start.

    Whatever the moment and the machine's load, each outcome must be the one line and exit
    130 / 143, or (before our handler was installed, as an audit hook in a sitecustomize
    records) whatever Python's own start-up does, as long as no frame of our code past the
    bootstrap shows and nothing half-written is left. The next test checks
    deterministically that nothing runs between our first module and the handler.
    """
    (tmp_path / "s.toml").write_text(SCENE)
    (tmp_path / "site").mkdir()
    (tmp_path / "site" / "sitecustomize.py").write_text(HANDLER_MARK)
    mark = tmp_path / "handler-was-in"
    env = {**os.environ, "PYTHONPATH": str(tmp_path / "site"), "MARK_FILE": str(mark)}
    out = tmp_path / "out"
    cmd = [*COMMANDS[command], "render", "s.toml", "-o", out / "x.png"]
    outcomes: dict[str, list] = {}

    def once(sig, seconds: float) -> str:
        mark.unlink(missing_ok=True)
        proc = start(cmd, tmp_path, env=env)
        t0 = time.perf_counter()
        while time.perf_counter() - t0 < seconds:  # sleep() is too coarse here
            pass
        rc, err = finish(proc, sig)
        outcome = early_outcome(sig, rc, err, mark.exists(), out)
        outcomes.setdefault(outcome.split(":")[0], []).append((seconds, sig.name, rc, err))
        if outcome == "lost":  # Python's, not ours: the render finished and wrote its file
            shutil.rmtree(out, ignore_errors=True)
        assert_clean(out)
        return outcome

    for ms in (0, 5, 10, 20, 40, 0, 5, 10, 20, 40, 15, 30, 60, 100):
        for sig in (signal.SIGINT, signal.SIGTERM):
            once(sig, ms / 1000)
    assert "late" not in outcomes, outcomes["late"]
    # under a heavy load every moment above may fall in the interpreter's start-up: then go
    # later until one lands after the handler (proves the test saw our handler at all)
    delay = 0.15
    while "clean" not in outcomes and delay < 10:
        once(signal.SIGINT, delay)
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
    r = run([*COMMANDS[command], "--version"], cwd=tmp_path, env=env, timeout=120)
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
        r = run([sys.executable, *args], timeout=120)
        assert r.returncode == 0, r.stderr
        if args[0] == "-c":
            assert r.stdout.split() == ["True", "True"], r.stdout


VTK_CALLBACK = """
import os, signal, sys
if sys.argv[1] == "ours":
    from vislight.core import interrupt as signals
    signals.install()
from vislight.rendering.scene_view import SceneView
from vislight.scene import parse_scene

view = SceneView(parse_scene({"window": {"size": [64, 48]}, "objects": [{"resolution": 8}]}))
view.renderer.AddObserver("StartEvent", lambda *_: os.kill(os.getpid(), signal.SIGINT))
view.render()
print("survived")
"""


@pytest.mark.render
def test_ctrl_c_inside_a_vtk_observer_callback(tmp_path):
    r = run([sys.executable, "-c", VTK_CALLBACK, "ours"], timeout=120)
    assert (r.returncode, r.stderr, r.stdout) == (130, "interrupted\n", "")
    # without the handler, the same Ctrl-C leaves through VTK's wrapper (the bug this fixes;
    # VTK 9.7: "Caught a Ctrl-C within python, exiting program.", exit 1, no cleanup)
    r = run([sys.executable, "-c", VTK_CALLBACK, "python"], timeout=120)
    assert r.returncode != 130 and "survived" not in r.stdout, r.stderr


WRITING = """
import sys, time
from vislight.core import interrupt as signals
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


@pytest.mark.render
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


#: the GUI command, printing "ready" once Qt's event loop runs with the window shown (no
#: guess of how long the start-up takes: a loaded machine can need many seconds)
GUI_READY = """
import sys
from PySide6 import QtCore, QtWidgets
from vislight_ui.app import application
from vislight_ui.main import main

def check():
    app = QtWidgets.QApplication.instance()
    shown = [w for w in app.topLevelWidgets() if hasattr(w, "doc") and w.isVisible()]
    if shown and QtCore.QThread.currentThread().loopLevel() >= 1:
        poll.stop()
        print("ready", flush=True)

application()
poll = QtCore.QTimer(interval=50)
poll.timeout.connect(check)
poll.start()
sys.exit(main(["gui", sys.argv[1], "--size", "400x300"]))
"""


@pytest.mark.gui
@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs the X server of pytest-xvfb")
def test_ctrl_c_in_the_gui_event_loop(tmp_path):
    (tmp_path / "s.toml").write_text(SCENE)
    proc = start([sys.executable, "-c", GUI_READY, "s.toml"], tmp_path,
                 env={**os.environ, "VISLIGHT_RECOVERY_DIR": str(tmp_path / "rec")})
    assert proc.stdout.readline() == "ready\n", proc.stderr.read()
    time.sleep(0.3)  # idle in Qt's loop (C++), no Python running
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


@pytest.mark.gui
@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs the X server of pytest-xvfb")
def test_sigterm_in_the_gui_keeps_the_unsaved_scene(tmp_path):
    scene = tmp_path / "s.toml"
    scene.write_text(SCENE)
    rec = tmp_path / "rec"
    r = run([sys.executable, "-c", GUI_EDIT_THEN_SIGNAL, scene], cwd=tmp_path, timeout=120,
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
    r = run([sys.executable, "-c", code], timeout=60)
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
    r = run([sys.executable, "-c", code], timeout=60)
    assert (r.returncode, r.stderr) == (130, "interrupted\n")
    # and a program that only imports vislight_ui keeps Python's traceback and exit
    r = run([sys.executable, "-c", code.replace("/usr/bin/vislight", "other")], timeout=60)
    assert r.returncode != 130 and "AssertionError" in r.stderr


def test_an_ignored_sigint_stays_ignored(tmp_path):
    """Started with Ctrl-C ignored (nohup, a background job of a script), the command keeps
    it ignored, as Python does, and still ends cleanly on SIGTERM."""
    (tmp_path / "s.toml").write_text(SCENE)

    def ignored_sigint():
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)

    code = ("import signal, sys; sys.argv[0] = '/usr/bin/vislight'\n"
            "import vislight_ui\n"
            "print(signal.getsignal(signal.SIGINT) is signal.SIG_IGN,"
            " signal.getsignal(signal.SIGTERM).__module__, flush=True)\n"
            "import time; time.sleep(60)\n")
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, preexec_fn=ignored_sigint)
    assert proc.stdout.readline().split() == ["True", "vislight.core.interrupt"]
    proc.send_signal(signal.SIGINT)
    time.sleep(0.3)
    assert proc.poll() is None, "an ignored Ctrl-C ended it"
    rc, err = finish(proc, signal.SIGTERM)
    assert (rc, err) == CODES[signal.SIGTERM]


#: the .pth ``scripts/setup.sh`` installs to sort before the editable install's finder
EARLY_PTH = Path(__file__).resolve().parents[1] / "scripts" / "vislight-early-sigint.pth"
#: a .pth that sends the process a SIGINT while ``site`` runs the .pth files: the moment
#: (the editable finder's imports, 15 ms, 100+ under load) where a Ctrl-C printed Python's
#: "Fatal Python error: init_import_site" or a KeyboardInterrupt traceback
SIGINT_IN_SITE = "import os; os.kill(os.getpid(), 2); import time; time.sleep(1)\n"


def _venv_with(tmp_path: Path, early: bool, sigint_ignored: bool = False):
    """A bare venv whose site runs [the early .pth, then] the one that sends SIGINT."""
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True,
                   timeout=120)
    # named, not asked (nothing may be written outside tmp_path: with -S, sysconfig names
    # the base interpreter's site-packages)
    purelib = venv / "lib" / f"python{sys.version_info[0]}.{sys.version_info[1]}" / "site-packages"
    assert purelib.is_dir(), sorted(venv.rglob("site-packages"))
    if early:
        shutil.copy(EARLY_PTH, purelib / "00-vislight-early-sigint.pth")
    (purelib / "zz-sigint.pth").write_text(SIGINT_IN_SITE)
    script = venv / "bin" / "vislight"  # never reached: the signal comes first
    script.write_text(f"#!{venv / 'bin' / 'python'}\nprint('ran')\n")
    script.chmod(0o755)

    def go(*args):
        def at_start():
            as_from_a_terminal()
            if sigint_ignored:
                signal.signal(signal.SIGINT, signal.SIG_IGN)

        return subprocess.run([str(a) for a in args], capture_output=True, text=True,
                              timeout=60, preexec_fn=at_start)

    return venv / "bin" / "python", script, go


def test_a_ctrl_c_while_site_runs_the_pth_files_is_one_line(tmp_path):
    """Deterministic: SIGINT while ``site`` runs the .pth files, before any vislight line.

    With the early .pth: the command's one line and 130, for the console script and for
    ``python -m vislight``; any other program keeps Python's own KeyboardInterrupt, and an
    ignored SIGINT stays ignored. Without it (the control): Python's traceback.
    """
    python, script, go = _venv_with(tmp_path, early=True)
    for args in ([script, "render", "s.toml"], [python, "-m", "vislight", "render", "s.toml"]):
        r = go(*args)
        assert (r.returncode, r.stderr) == (130, "interrupted\n"), (args, r.returncode, r.stderr)
    other = go(python, "-c", "print('ran')")
    assert other.returncode != 130 and "KeyboardInterrupt" in other.stderr, other
    other = go(python, "-m", "vislight_not", "x")
    assert other.returncode != 130 and "KeyboardInterrupt" in other.stderr, other
    shutil.rmtree(tmp_path / "venv")
    python, script, go = _venv_with(tmp_path, early=False)
    r = go(script, "render", "s.toml")
    assert r.returncode != 130 and "KeyboardInterrupt" in r.stderr, r  # what it was


def test_the_early_pth_keeps_an_ignored_sigint_ignored(tmp_path):
    python, script, go = _venv_with(tmp_path, early=True, sigint_ignored=True)
    r = go(script)
    assert (r.returncode, r.stdout) == (0, "ran\n"), r
