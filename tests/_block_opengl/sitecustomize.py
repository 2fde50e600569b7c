"""Loaded by every Python started with this folder on PYTHONPATH (the tests' subprocesses).

With ``VISLIGHT_BLOCK_OPENGL=1`` any VTK render window fails to be created, so a test run
``pytest -m "not render and not gui"`` proves the unmarked tests need no OpenGL (see
tests/conftest.py). Without the variable this does nothing.
"""

import os

if os.environ.get("VISLIGHT_BLOCK_OPENGL") == "1":
    import no_opengl

    no_opengl.block()
