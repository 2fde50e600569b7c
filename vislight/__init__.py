"""vislight: a lab for the Phong illumination model.

In Python, as pyvista is used (``docs/python-api.md``)::

    import pyvista as pv
    import vislight as vl

    pl = pv.Plotter()
    vl.apply_lighting(pl.add_mesh(pv.Sphere()), pl, model="blinn-phong")
    pl.show()

The API's names (:func:`apply_lighting`, :func:`add_lit_mesh`, :func:`render`,
:func:`compare`, :func:`plot`, :mod:`examples` ...) are loaded on first use, so
``import vislight`` (and the command line's start-up) imports neither VTK nor pyvista.

Layers, from the bottom:

* :mod:`vislight.core`: the math in numpy (lighting equations, geometry, transforms,
  camera, the exact reference renderer, metrics);
* :mod:`vislight.normals`, :mod:`vislight.scene` and :mod:`vislight.mesh`: normals, the
  scene model, users' mesh files;
* :mod:`vislight.rendering`: the VTK adapters (our GLSL as shader replacements);
* :mod:`vislight.lab`: the bench, the transform lab, the automatic resolution;
* :mod:`vislight.cli`: the command line;
* :mod:`vislight.api`: the Python API.

Nothing in ``vislight`` imports Qt; the GUI is the ``vislight_ui`` package.
"""

from __future__ import annotations

import sys as _sys

#: True for type checkers only (typing.TYPE_CHECKING without importing typing at start-up)
TYPE_CHECKING = False

if _sys.argv[:1] == ["-m"]:
    # runpy is importing the package: for ``python -m vislight`` (not a user's ``import
    # vislight``, not ``python -m other``) the Ctrl-C handler goes in now, before the rest
    from vislight.core import interrupt as _interrupt

    _interrupt.install_for_console()


# __version__ comes from the leaf module vislight._version on first use (__getattr__): the
# vislight command's first module imports nothing before its Ctrl-C handler is in

#: the names ``vislight`` lends from :mod:`vislight.api`, imported on first use (PEP 562)
API_NAMES = (
    "LitActor",
    "add_lit_mesh",
    "apply_lighting",
    "compare",
    "examples",
    "lighting_of",
    "load_scene",
    "plot",
    "render",
    "render_reference",
)

__all__ = ["__version__", *API_NAMES]

if TYPE_CHECKING:
    # what type checkers and editors see: the real names and signatures (at run time they
    # come from __getattr__ below, on first use; a test keeps the two lists equal)
    from vislight._version import __version__ as __version__
    from vislight.api import LitActor as LitActor
    from vislight.api import add_lit_mesh as add_lit_mesh
    from vislight.api import apply_lighting as apply_lighting
    from vislight.api import compare as compare
    from vislight.api import examples as examples
    from vislight.api import lighting_of as lighting_of
    from vislight.api import load_scene as load_scene
    from vislight.api import plot as plot
    from vislight.api import render as render
    from vislight.api import render_reference as render_reference
else:  # hidden from type checkers, so that a misspelt name is an error there, not Any

    def __getattr__(name: str):
        if name == "__version__":
            from vislight._version import __version__

            return __version__
        if name in API_NAMES:
            import importlib

            value = getattr(importlib.import_module("vislight.api"), name)
            globals()[name] = value
            return value
        raise AttributeError(f"module 'vislight' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted({*globals(), *API_NAMES, "__version__"})
