"""A display that does not answer: one line for the GUI, headless renders for ``run``
(with one warning line saying why).

``DISPLAY`` is pointed at an X display number nobody serves (none of the sockets exists),
at a stale socket file nobody listens on, and at a real Xvfb that wants an authorisation
we do not have; ``vislight`` runs as a real subprocess.
Without the check, Qt aborts the process (SIGABRT, five lines).
"""

from __future__ import annotations

import os
import socket
import subprocess
import sys
from pathlib import Path

import pytest

from vislight.core.display import display_problem

VISLIGHT = Path(sys.executable).parent / "vislight"
SCENE = '[window]\nsize = [64, 48]\n[[objects]]\nresolution = 12\n'


def _served(n: int) -> bool:
    if os.path.exists(f"/tmp/.X11-unix/X{n}"):
        return True
    s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        s.connect(f"\0/tmp/.X11-unix/X{n}")
        return True
    except OSError:
        return False
    finally:
        s.close()


def _free_display() -> int:
    """A display number nobody serves, far from the ones Xvfb and xvfb-run pick (0.., 99..)."""
    import random

    rng = random.Random()
    while True:
        n = rng.randrange(2000, 60000)
        if not _served(n) and not os.path.exists(f"/tmp/.X{n}-lock"):
            return n


@pytest.fixture
def dead_display() -> str:
    """``:N`` for a display number with no server."""
    return f":{_free_display()}"


def vislight(*args, cwd, display, **env) -> subprocess.CompletedProcess:
    env = {**os.environ, "DISPLAY": display, **env}
    env.pop("WAYLAND_DISPLAY", None)
    env.pop("VTK_DEFAULT_OPENGL_WINDOW", None)  # as a user's shell has it
    return subprocess.run([str(VISLIGHT), *map(str, args)], cwd=cwd, capture_output=True,
                          text=True, timeout=180, env=env)


def test_gui_and_screenshot_on_a_dead_display_are_one_line(tmp_path, dead_display):
    (tmp_path / "s.toml").write_text(SCENE)
    for args in (["gui"], ["gui", "s.toml", "--screenshot", "shot.png"]):
        r = vislight(*args, cwd=tmp_path, display=dead_display)
        assert r.returncode == 2, (args, r.returncode, r.stderr)
        assert r.stderr.count("\n") == 1 and r.stderr.startswith(
            f"error: gui: DISPLAY={dead_display}: no X server answers"), r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.toml"]


@pytest.mark.render
def test_run_on_a_dead_display_renders_headless(tmp_path, dead_display):
    (tmp_path / "s.toml").write_text(SCENE)
    r = vislight("run", "s.toml", cwd=tmp_path, display=dead_display)
    assert r.returncode == 0, r.stderr
    # no Qt abort and no 'bad X server connection' from VTK: our one line, saying why
    assert r.stderr == (f"warning: run: DISPLAY={dead_display}: no X server answers on "
                        f"/tmp/.X11-unix/X{dead_display[1:]} (No such file or directory): no "
                        "window can be opened there; rendering headless instead\n"), r.stderr
    assert (tmp_path / "out" / "s.png").read_bytes()[:4] == b"\x89PNG"


@pytest.mark.render
def test_render_on_a_dead_display_prints_nothing_on_stderr(tmp_path, dead_display):
    (tmp_path / "s.toml").write_text(SCENE)
    r = vislight("render", "s.toml", "-o", "x.png", cwd=tmp_path, display=dead_display)
    assert (r.returncode, r.stderr) == (0, "")


def test_a_stale_socket_is_a_dead_display(tmp_path, dead_display):
    n = dead_display[1:]
    path = f"/tmp/.X11-unix/X{n}"
    if not os.access("/tmp/.X11-unix", os.W_OK):
        pytest.skip("cannot make a socket file in /tmp/.X11-unix")
    s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    s.bind(path)
    s.close()  # the file stays; nobody listens
    try:
        why = display_problem({"DISPLAY": dead_display})
        assert why == f"DISPLAY={dead_display}: no X server answers on {path} (Connection refused)"
        r = vislight("gui", cwd=tmp_path, display=dead_display)
        assert r.returncode == 2 and r.stderr.count("\n") == 1 and "Connection refused" in r.stderr
    finally:
        os.unlink(path)


@pytest.mark.parametrize(("env", "words"), [
    ({}, "no display (DISPLAY is not set)"),
    ({"DISPLAY": "nonsense"}, "'nonsense' is not of the form [host]:number"),
    ({"DISPLAY": "127.0.0.1:5999"}, "no X server answers at 127.0.0.1:11999"),
    ({"WAYLAND_DISPLAY": "wayland-no-such", "XDG_RUNTIME_DIR": "/nonexistent"},
     "no compositor answers on /nonexistent/wayland-no-such"),
])
def test_display_problem_says_why(env, words):
    assert words in display_problem(env)


def test_a_platform_without_a_server_is_not_probed():
    assert display_problem({"QT_QPA_PLATFORM": "offscreen"}) is None


@pytest.mark.gui
@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs the X server of pytest-xvfb")
def test_a_live_display_answers():
    assert display_problem() is None


def test_a_server_that_refuses_us_is_one_line(tmp_path, monkeypatch):
    """An X server with an authorisation file we do not have (as ``xvfb-run`` starts one)."""
    import shutil
    import time

    if not shutil.which("Xvfb") or not shutil.which("xauth"):
        pytest.skip("needs Xvfb and xauth")
    n = _free_display()
    auth = tmp_path / "Xauthority"
    subprocess.run(["xauth", "-f", str(auth), "add", f":{n}", ".", "0" * 32], check=True,
                   capture_output=True)
    server = subprocess.Popen(["Xvfb", f":{n}", "-nolisten", "tcp", "-noreset", "-auth",
                               str(auth)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 20
        while not _served(n) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert _served(n), "Xvfb did not start"
        why = display_problem({"DISPLAY": f":{n}"})
        assert why.startswith(f"DISPLAY=:{n}: the X server did not accept a connection (")
        r = vislight("gui", cwd=tmp_path, display=f":{n}", XAUTHORITY=str(tmp_path / "none"))
        assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
        assert "did not accept a connection" in r.stderr
        # with the right authorisation file the same server answers (libxcb reads the
        # process environment)
        monkeypatch.setenv("XAUTHORITY", str(auth))
        assert display_problem({"DISPLAY": f":{n}"}) is None
    finally:
        server.terminate()
        server.wait(timeout=10)
