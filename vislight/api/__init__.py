"""vislight's Python API, in pyvista's idiom: ``import vislight as vl``.

* :func:`apply_lighting`, :func:`add_lit_mesh`, :func:`lighting_of`: our shaders on your
  own pyvista actors (:class:`LitActor` is the handle);
* :func:`load_scene`, :func:`render`, :func:`render_reference`, :func:`compare`,
  :func:`plot`: scene files, as the commands of the same names;
* :mod:`vislight.api.examples`: the shipped scenes and materials by name.

The top layer of the package: it may use every other one; nothing below imports it.
"""

from vislight.api import examples
from vislight.api.lighting import LitActor, add_lit_mesh, apply_lighting, lighting_of
from vislight.api.scenes import compare, load_scene, plot, render, render_reference

__all__ = [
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
]
