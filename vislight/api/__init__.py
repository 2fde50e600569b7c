"""vislight's Python API, in pyvista's idiom: ``import vislight as vl``.

* :func:`apply_lighting`, :func:`add_lit_mesh`, :func:`lighting_of`: our shaders on your
  own pyvista actors (:class:`LitActor` is the handle);
* :func:`load_scene`, :func:`render`, :func:`render_reference`, :func:`compare`,
  :func:`plot`: scene files, as the commands of the same names;
* :mod:`vislight.api.examples`: the shipped scenes and materials by name.

The top layer of the package: it may use every other one; nothing below imports it. Each
name is imported from its module on first use (PEP 562), so ``vl.examples.materials()``
reads a TOML file without importing VTK, and ``vl.load_scene`` needs no VTK either.
"""

TYPE_CHECKING = False  # typing.TYPE_CHECKING, for type checkers only
if TYPE_CHECKING:
    from vislight.api import examples as examples
    from vislight.api.lighting import LitActor, add_lit_mesh, apply_lighting, lighting_of
    from vislight.api.scenes import compare, load_scene, plot, render, render_reference

#: where each name lives (imported on first use)
_MODULES = {
    "LitActor": "lighting", "add_lit_mesh": "lighting", "apply_lighting": "lighting",
    "lighting_of": "lighting", "compare": "scenes", "load_scene": "scenes", "plot": "scenes",
    "render": "scenes", "render_reference": "scenes",
}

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


if not TYPE_CHECKING:  # hidden from type checkers: a misspelt name is an error there

    def __getattr__(name: str):
        import importlib

        if name == "examples":
            return importlib.import_module("vislight.api.examples")
        if name in _MODULES:
            value = getattr(importlib.import_module(f"vislight.api.{_MODULES[name]}"), name)
            globals()[name] = value
            return value
        raise AttributeError(f"module 'vislight.api' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})
