"""The command's surroundings going wrong: a removed working folder, a closed or full
stdout, a display that does not answer, a FIFO named as the scene (issue 22).

Real subprocesses of the console script: the working folder is removed by the shell that
then starts the command, the pipe is closed before the command writes, stdout is
``/dev/full``. Each must be one line (or, for a closed pipe, nothing) and a documented exit
code, never ``internal error (...)``.
"""

from __future__ import annotations

import os
import shlex
import subprocess
import sys
import threading
from pathlib import Path

import pytest

from vislight.core.errors import SceneError

VISLIGHT = Path(sys.executable).parent / "vislight"
SCENE = '[window]\nsize = [64, 48]\n[[objects]]\nresolution = 12\n'


def _env(**more) -> dict:
    env = {k: v for k, v in os.environ.items() if k != "VISLIGHT_TRACEBACK"}
    return {**env, **more}


def _in_a_removed_folder(tmp_path: Path, *args: str) -> subprocess.CompletedProcess:
    """Run ``vislight ARGS`` in a folder the shell removed just before starting it."""
    gone = tmp_path / "gone"
    gone.mkdir()
    line = (f"cd {shlex.quote(str(gone))} && rmdir {shlex.quote(str(gone))} && "
            f"exec {shlex.quote(str(VISLIGHT))} {' '.join(map(shlex.quote, args))}")
    return subprocess.run(["sh", "-c", line], capture_output=True, text=True, timeout=120,
                          env=_env())


@pytest.mark.parametrize("args, where", [
    (["paraview", "{scene}", "-o", "p.py"], "error: -o p.py: "),  # a relative output
    (["render", "s.toml", "-o", "{tmp}/x.png"], "error: s.toml: "),  # a relative input
    (["run", "--headless", "{scene}"], "error: "),  # run's out/: the generic line
])
def test_a_removed_working_folder_is_one_line_exit_2(tmp_path, args, where):
    scene = tmp_path / "s.toml"
    scene.write_text(SCENE)
    args = [a.format(scene=scene, tmp=tmp_path) for a in args]
    r = _in_a_removed_folder(tmp_path, *args)
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert r.stderr.count("\n") == 1 and "internal error" not in r.stderr, r.stderr
    assert r.stderr.startswith(where) and "the working folder no longer exists" in r.stderr, \
        r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.toml"]


def _json_command(tmp_path: Path) -> list[str]:
    """A command that prints to stdout without OpenGL (``normals --json``)."""
    (tmp_path / "s.toml").write_text(SCENE)
    return [str(VISLIGHT), "normals", str(tmp_path / "s.toml"), "--json"]


def test_a_closed_pipe_on_stdout_ends_quietly_with_141(tmp_path):
    """``vislight normals --json | head -c 0``: the reader is gone before the first write."""
    read, write = os.pipe()
    os.close(read)  # every write now fails with EPIPE (Python ignores SIGPIPE)
    try:
        r = subprocess.run(_json_command(tmp_path), stdout=write, stderr=subprocess.PIPE,
                           text=True, timeout=120, env=_env())
    finally:
        os.close(write)
    assert (r.returncode, r.stderr) == (141, ""), (r.returncode, r.stderr)


def test_a_pipe_closed_early_by_head(tmp_path):
    """The real thing: ``| head -c 10`` reads 10 bytes and leaves."""
    cmd = " ".join(map(shlex.quote, _json_command(tmp_path)))
    r = subprocess.run(["bash", "-c", f"{cmd} 2>err.txt | head -c 10; "
                        "echo; echo ${PIPESTATUS[0]}"],
                       capture_output=True, text=True, timeout=120, env=_env(), cwd=tmp_path)
    head, status = r.stdout.splitlines()[-2:]
    assert head.startswith("{") and len(head) <= 10, r.stdout
    err = (tmp_path / "err.txt").read_text()
    # head may leave before or after the command's one write: quiet either way
    assert (status, err) in (("141", ""), ("0", "")), (status, err)


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="no /dev/full")
def test_a_full_stdout_is_one_line_exit_1(tmp_path):
    with open("/dev/full", "w") as full:
        r = subprocess.run(_json_command(tmp_path), stdout=full, stderr=subprocess.PIPE,
                           text=True, timeout=120, env=_env())
    assert r.returncode == 1, (r.returncode, r.stderr)
    assert r.stderr == "error: stdout: cannot write: no space left on the device\n", r.stderr


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="no /dev/full")
@pytest.mark.parametrize("args", [["--help"], ["render", "--help"], ["--version"]])
def test_help_into_a_full_stdout_is_one_line_exit_1(args):
    """argparse swallows a failed write of its help: it said nothing and exited 0."""
    with open("/dev/full", "w") as full:
        r = subprocess.run([str(VISLIGHT), *args], stdout=full, stderr=subprocess.PIPE,
                           text=True, timeout=120, env=_env())
    assert r.returncode == 1, (r.returncode, r.stderr)
    assert r.stderr == "error: stdout: cannot write: no space left on the device\n", r.stderr


def test_in_process_callers_keep_their_stdout(capsys, tmp_path):
    """``cli.main`` puts its guard around ``sys.stdout`` back when it returns."""
    from vislight.cli import main

    before = sys.stdout
    (tmp_path / "s.toml").write_text(SCENE)
    assert main(["normals", str(tmp_path / "s.toml"), "--json"]) == 0
    assert sys.stdout is before and capsys.readouterr().out.startswith("{")


@pytest.mark.render
def test_run_on_a_broken_display_says_so_in_one_line_and_renders(tmp_path):
    """``DISPLAY=:N`` nobody serves, and a garbage DISPLAY: the warning, the pictures, exit 0."""
    from test_display import _free_display

    (tmp_path / "s.toml").write_text(SCENE)
    for display, why in ((f":{_free_display()}", "no X server answers"),
                         ("garbage", "'garbage' is not of the form [host]:number")):
        r = subprocess.run([str(VISLIGHT), "run", "s.toml"], capture_output=True, text=True,
                           timeout=180, cwd=tmp_path,
                           env={**_env(DISPLAY=display), "WAYLAND_DISPLAY": ""})
        assert r.returncode == 0, r.stderr
        assert r.stderr.count("\n") == 1 and r.stderr.startswith(
            f"warning: run: DISPLAY={display}: {why}"), r.stderr
        assert "rendering headless instead" in r.stderr
        assert (tmp_path / "out" / "s.png").read_bytes()[:4] == b"\x89PNG"
        assert not r.stdout.startswith("no display")  # a display was named: not "no display"


def test_the_headless_note_tells_no_display_from_a_broken_one():
    from vislight.core.display import headless_note

    assert headless_note({}) == ("no display: ", None)
    prefix, warning = headless_note({"DISPLAY": "garbage"})
    assert prefix == "" and warning.startswith("DISPLAY=garbage: ") and warning.endswith(
        "no window can be opened there; rendering headless instead")
    assert headless_note({"QT_QPA_PLATFORM": "offscreen"}) == ("", None)


def test_gui_on_a_fifo_is_refused_before_qt_and_the_display(tmp_path):
    """No DISPLAY at all: the FIFO is still what is said, at once (Qt is never imported)."""
    fifo = tmp_path / "s.toml"
    os.mkfifo(fifo)
    env = _env()
    env.pop("DISPLAY", None)
    env.pop("WAYLAND_DISPLAY", None)
    r = subprocess.run([str(VISLIGHT), "gui", str(fifo)], capture_output=True, text=True,
                       timeout=8, env=env)
    assert r.returncode == 2 and r.stderr == (
        f"error: {fifo}: is a FIFO (named pipe), not a regular file; expected a scene file "
        "(.toml)\n"), r.stderr


def test_a_name_that_became_a_fifo_after_the_stat_does_not_block_the_read(tmp_path):
    """What :func:`read_input_bytes` opens is checked with ``fstat``: no open that waits."""
    from vislight.core.input_files import read_input_bytes

    fifo = tmp_path / "s.toml"
    os.mkfifo(fifo)
    result: list = []

    def read() -> None:
        try:
            read_input_bytes(fifo, "a scene file (.toml)", 1 << 20, SceneError)
        except SceneError as exc:
            result.append(exc.one_line())

    t = threading.Thread(target=read, daemon=True)
    t.start()
    t.join(5)
    if t.is_alive():  # blocked in open(): let it go, then fail
        with open(fifo, "wb"):
            pass
        t.join(5)
        pytest.fail("reading a FIFO blocked")
    assert result == [f"{fifo}: is a FIFO (named pipe), not a regular file; expected a scene "
                      "file (.toml)"]
