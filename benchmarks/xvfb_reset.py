"""Why every Xvfb the project starts has ``-noreset``: open/close loops on a private Xvfb.

By default Xvfb *resets* when its last client disconnects; a client that connects while
the reset runs is dropped (XOpenDisplay returns NULL; pvbatch says "bad X server
connection" and aborts). pvbatch's capability check opens the display, closes it and
reopens it a fraction of a millisecond later: the pattern this loop repeats.

    .venv/bin/python benchmarks/xvfb_reset.py [--loops 300]

prints, for a default Xvfb and for one started with ``-noreset``, how many of the
open/close/reopen cycles failed to connect.
"""

from __future__ import annotations

import argparse
import ctypes
import ctypes.util
import os
import shutil
import subprocess
import sys
import time


def free_display() -> int:
    for n in range(700 + os.getpid() % 200, 2000):
        if not os.path.exists(f"/tmp/.X{n}-lock") and not os.path.exists(f"/tmp/.X11-unix/X{n}"):
            return n
    raise RuntimeError("no free display number")


def failures(extra: list[str], loops: int) -> int:
    x11 = ctypes.CDLL(ctypes.util.find_library("X11"))
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
    n = free_display()
    server = subprocess.Popen(["Xvfb", f":{n}", "-nolisten", "tcp", *extra],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 20
        while not os.path.exists(f"/tmp/.X11-unix/X{n}"):
            if time.monotonic() > deadline or server.poll() is not None:
                raise RuntimeError("Xvfb did not start")
            time.sleep(0.02)
        name = f":{n}".encode()
        failed = 0
        for _ in range(loops):
            d = x11.XOpenDisplay(name)
            if not d:
                failed += 1
                time.sleep(0.05)
                continue
            x11.XCloseDisplay(d)  # the last client leaves: a default server resets now
            d = x11.XOpenDisplay(name)  # ...and this one may land in the reset
            if not d:
                failed += 1
                time.sleep(0.05)
                continue
            x11.XCloseDisplay(d)
        return failed
    finally:
        server.terminate()
        server.wait(timeout=10)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--loops", type=int, default=300)
    args = p.parse_args()
    if shutil.which("Xvfb") is None:
        print("needs Xvfb (scripts/setup.sh installs it)", file=sys.stderr)
        return 2
    for label, extra in (("default (resets)", []), ("-noreset", ["-noreset"])):
        print(f"Xvfb {label:17s}: {failures(extra, args.loops):4d} of {args.loops} "
              "open/close/reopen cycles failed to connect", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
