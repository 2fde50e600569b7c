"""Does the display answer? Asked before Qt (or VTK) is given a chance to abort on it.

With ``DISPLAY`` naming a server that is not there, creating a ``QApplication`` aborts the
process inside Qt (SIGABRT, five lines, "Reinstalling the application may fix this
problem"), and VTK's X window prints "bad X server connection". So the GUI asks
:func:`display_problem` first and says one line; ``vislight run`` falls back to the
headless renders; the headless commands go straight to EGL.

The check connects to the server's socket (the abstract and the file Unix socket, or TCP
port 6000 + n with a one-second timeout), then, where ``libxcb`` loads, opens a real
connection the way Qt's xcb plugin does (which also catches a refused authorisation).
"""

from __future__ import annotations

import contextlib
import ctypes
import ctypes.util
import os
import re
import socket
import time

from vislight.core.atomic_write import shown

_DISPLAY = re.compile(r"^(?P<host>[^:]*):(?P<num>\d+)(?:\.\d+)?$")
#: what Qt platform plugins need no display server at all (or are the user's choice)
_XCB_ERRORS = {1: "the connection failed", 2: "an extension is missing", 3: "out of memory",
               5: "the display name does not parse", 6: "no such screen"}
_NO_SERVER = ("offscreen", "minimal", "vnc", "eglfs", "linuxfb", "vkkhrdisplay")


def _connects(family: int, address, timeout: float = 1.0) -> str | None:
    """None when a stream socket connects to ``address``; else the OS reason."""
    s = socket.socket(family, socket.SOCK_STREAM)
    s.settimeout(timeout)
    try:
        s.connect(address)
        return None
    except OSError as exc:
        return exc.strerror or type(exc).__name__
    finally:
        s.close()


def _x_socket_problem(display: str) -> str | None:
    m = _DISPLAY.match(display)
    if not m:
        return f"{shown(display, 80)!r} is not of the form [host]:number"
    host, num = m.group("host"), int(m.group("num"))
    if host in ("", "unix") or host.startswith("/"):
        path = host if host.startswith("/") else f"/tmp/.X11-unix/X{num}"
        # Linux X servers also listen on the abstract name; either answering is enough
        if _connects(socket.AF_UNIX, "\0" + path) is None:
            return None
        why = _connects(socket.AF_UNIX, path)
        return None if why is None else f"no X server answers on {path} ({why})"
    why = _connects(socket.AF_INET, (host, 6000 + num))
    return None if why is None else f"no X server answers at {host}:{6000 + num} ({why})"


def _xcb_problem(display: str) -> str | None:
    """Open and close a real X connection through libxcb (None where it cannot be loaded)."""
    name = ctypes.util.find_library("xcb") or "libxcb.so.1"
    try:
        xcb = ctypes.CDLL(name)
    except OSError:
        return None
    xcb.xcb_connect.restype = ctypes.c_void_p
    xcb.xcb_connect.argtypes = [ctypes.c_char_p, ctypes.c_void_p]
    xcb.xcb_connection_has_error.argtypes = [ctypes.c_void_p]
    xcb.xcb_disconnect.argtypes = [ctypes.c_void_p]
    def attempt() -> int:
        conn = xcb.xcb_connect(display.encode(), None)
        try:
            return xcb.xcb_connection_has_error(conn) if conn else -1
        finally:
            if conn:
                with contextlib.suppress(Exception):
                    xcb.xcb_disconnect(conn)

    code, said = -1, ""
    for i in range(2):  # a server that is starting or busy: once more after a pause
        if i:
            time.sleep(0.2)
        code, said = _quietly(attempt)  # libxcb prints the server's refusal on stderr
        if code == 0:
            return None
    said = " ".join(said.split())
    return (f"the X server did not accept a connection ({said or _XCB_ERRORS.get(code, 'error')};"
            f" xcb error {code})")


def _quietly(fn):
    """``fn()`` with file descriptor 2 captured; returns (its result, what it printed)."""
    import sys
    import tempfile

    with tempfile.TemporaryFile() as buf:
        with contextlib.suppress(Exception):
            sys.stderr.flush()
        saved = os.dup(2)
        os.dup2(buf.fileno(), 2)
        try:
            result = fn()
        finally:
            os.dup2(saved, 2)
            os.close(saved)
        buf.seek(0)
        return result, buf.read(2000).decode("utf-8", "replace")


def headless_note(env: dict | None = None) -> tuple[str, str | None]:
    """What ``vislight run`` says when it renders to files: (the stdout prefix, a warning).

    No display at all (``DISPLAY`` and ``WAYLAND_DISPLAY`` unset): ``"no display: "`` and no
    warning, the usual headless machine. A display that is named but does not answer (a
    stale ``DISPLAY=:99``, a garbage value, a compositor gone): the warning, one line, why
    no window can be opened there and that the scenes are rendered headless instead; the
    command still does its job and exits 0. A display that answers (``--headless``, ``-o``,
    ``python -m vislight run``, which has no GUI): neither.
    """
    env = os.environ if env is None else env
    problem = display_problem(env)
    if problem is None:
        return "", None
    if not env.get("DISPLAY") and not env.get("WAYLAND_DISPLAY"):
        return "no display: ", None
    return "", f"{problem}: no window can be opened there; rendering headless instead"


def display_problem(env: dict | None = None) -> str | None:
    """Why no window can be opened here, in a few words; ``None`` when one can.

    Parameters
    ----------
    env : dict, optional
        The environment to read (``os.environ`` by default).
    """
    env = os.environ if env is None else env
    platform = env.get("QT_QPA_PLATFORM", "").split(":")[0].strip()
    if platform in _NO_SERVER:
        return None
    display = env.get("DISPLAY", "")
    wayland = env.get("WAYLAND_DISPLAY", "")
    if not display and not wayland:
        return "no display (DISPLAY is not set)"
    if wayland and platform.startswith("wayland") or (wayland and not display):
        path = wayland if wayland.startswith("/") else os.path.join(
            env.get("XDG_RUNTIME_DIR", f"/run/user/{os.getuid()}"), wayland)
        why = _connects(socket.AF_UNIX, path)
        return None if why is None else (f"WAYLAND_DISPLAY={wayland}: no compositor answers "
                                         f"on {path} ({why})")
    why = _x_socket_problem(display)
    if why is None:
        why = _xcb_problem(display)
    return None if why is None else f"DISPLAY={shown(display, 80)}: {why}"
