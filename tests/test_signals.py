"""Ctrl-C and SIGTERM at several moments: one line, exit 130 / 143, nothing half-written.

Every test runs ``vislight`` (or a small script using its handler) as a real subprocess and
sends it a real signal.
"""

from __future__ import annotations

import os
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
