#!/usr/bin/env bash
# Set up everything vislight needs on a fresh Debian machine: the Debian packages for
# Xvfb and Qt's xcb platform plugin (only those missing), a virtual env in .venv, and the
# package with its test extras.  Idempotent: a second run installs nothing new.
set -euo pipefail
cd "$(dirname "$0")/.."

DEB_PACKAGES=(xvfb xauth libegl1 libgl1 libegl-mesa0 libgl1-mesa-dri libglib2.0-0
  libfontconfig1 libdbus-1-3
  libxcb-icccm4 libxcb-keysyms1 libxcb-image0 libxcb-render-util0 libxcb-xinerama0
  libxcb-xkb1 libxkbcommon-x11-0 libxcb-cursor0 libxcb-shape0 libxcb-randr0 libxrender1
  libxi6 libsm6 libice6 libxkbcommon0
  povray paraview python3-paraview mpi-default-bin)
# povray: the outside renderer of tests/test_povray.py; paraview (+ its python and mpiexec,
# which are only "recommended"): pvbatch/pvpython/pvserver for tests/test_paraview.py

missing=()
if command -v dpkg >/dev/null 2>&1; then
  for p in "${DEB_PACKAGES[@]}"; do
    dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
  done
fi
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" = "0" ]; then
    echo "setup: installing Debian packages: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  else
    echo "setup: these Debian packages are missing; run as root:" >&2
    echo "  sudo apt-get install -y ${missing[*]}" >&2
  fi
fi

PYTHON=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  echo "setup: creating .venv"
  "$PYTHON" -m venv .venv
fi
.venv/bin/python -m pip install -q --upgrade pip
# constraints.txt pins what the image baselines were made with (VTK, pyvista, numpy, Qt,
# pytest ...); VISLIGHT_UNPINNED=1 (make upgrade) installs the newest instead
if [ "${VISLIGHT_UNPINNED:-0}" = "1" ]; then
  .venv/bin/python -m pip install -q --upgrade -e ".[gui,test]"
else
  .venv/bin/python -m pip install -q -c constraints.txt -e ".[gui,test]"
fi
# Ctrl-C during the interpreter's start-up: the editable install's finder (a .pth that
# site runs, ~15 ms, 100+ under load) is where a Ctrl-C printed Python's traceback. This
# .pth, named to sort before it, gives the vislight command (and only it) the one line
# `interrupted` and 130 from then on; vislight's own handler replaces it at the first line
# of the command (docs/reliability.md, Signals)
PURELIB=$(.venv/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
cp scripts/vislight-early-sigint.pth "$PURELIB/00-vislight-early-sigint.pth"
echo "setup: done (.venv ready)"
