"""The shipped scenes and materials, by name (``vl.examples``, as ``pyvista.examples``).

The files are package data (``vislight/data``), or the folder ``VISLIGHT_DATA`` names.
"""

from __future__ import annotations

import difflib
from pathlib import Path

from vislight.core.resources import SCENES_DIR, shipped_scenes
from vislight.scene import Material, Scene, load_scene
from vislight.scene.materials import load_presets


def scenes() -> list[str]:
    """The names of the shipped scenes, sorted.

    Returns
    -------
    list of str
        Names for :func:`scene` and :func:`scene_path` (the file names without ``.toml``).

    Examples
    --------
    >>> import vislight as vl
    >>> "three_spheres" in vl.examples.scenes()
    True
    """
    return shipped_scenes()


def _unknown(kind: str, name: str, known: list[str]) -> ValueError:
    near = difflib.get_close_matches(name, known, n=1, cutoff=0.5)
    hint = f'; did you mean "{near[0]}"?' if near else f"; known: {', '.join(known)}"
    return ValueError(f"no shipped {kind} named {name!r}{hint}")


def scene_path(name: str) -> Path:
    """The file of a shipped scene.

    Parameters
    ----------
    name : str
        One of :func:`scenes` (``"default"``, ``"three_spheres"``...).

    Returns
    -------
    pathlib.Path

    Raises
    ------
    ValueError
        For a name that is not shipped (the message suggests the nearest).

    Examples
    --------
    >>> import vislight as vl
    >>> vl.examples.scene_path("cone").name
    'cone.toml'
    """
    known = scenes()
    if name not in known:
        raise _unknown("scene", name, known)
    return SCENES_DIR / f"{name}.toml"


def scene(name: str) -> Scene:
    """A shipped scene, loaded.

    Parameters
    ----------
    name : str
        One of :func:`scenes`.

    Returns
    -------
    Scene

    Examples
    --------
    >>> import vislight as vl
    >>> s = vl.examples.scene("ellipsoid")
    >>> s.objects[0].transform.scale
    [1.0, 1.0, 3.0]
    """
    return load_scene(scene_path(name))


def materials() -> list[str]:
    """The names of the shipped material presets, in the table's order.

    Returns
    -------
    list of str
        Names for :func:`material` and for ``preset=`` in :func:`vislight.apply_lighting`.

    Examples
    --------
    >>> import vislight as vl
    >>> vl.examples.materials()[:3]
    ['brass', 'bronze', 'chrome']
    """
    return list(load_presets())


def material(name: str) -> Material:
    """A shipped material preset.

    Parameters
    ----------
    name : str
        One of :func:`materials`.

    Returns
    -------
    vislight.scene.Material

    Examples
    --------
    >>> import vislight as vl
    >>> vl.examples.material("gold").shininess
    51.2
    """
    presets = load_presets()
    if name not in presets:
        raise _unknown("material", name, list(presets))
    return Material(preset=name, **presets[name])
