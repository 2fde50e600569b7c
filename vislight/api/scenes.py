"""Scene files from Python: load, render, ray-cast exactly, compare, plot.

Each function takes a :class:`~vislight.scene.Scene`, the path of a scene file (mesh
paths are then relative to the file's folder) or a shipped scene's name (``"three_spheres"``;
a file at that path wins), and does what the command of the same name does:
:func:`render` is ``vislight render``, :func:`compare` is ``vislight compare --json``.
"""

from __future__ import annotations

import json
import os
import sys
import warnings
from pathlib import Path
from typing import Any

import numpy as np

from vislight.core.resources import find_scene
from vislight.scene import Scene, apply_override
from vislight.scene import load_scene as _load_scene


def _offscreen_default() -> None:
    """No display: straight to EGL (as the CLI does), without VTK trying X first."""
    if sys.platform.startswith("linux") and not (
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    ):
        os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")


def load_scene(path: str | os.PathLike) -> Scene:
    """Read and check a scene file.

    Parameters
    ----------
    path : str or os.PathLike
        A TOML scene file (``docs/scene-format.md``), or a shipped scene's name
        (``vl.examples.scenes()``); a file at that path wins.

    Returns
    -------
    Scene
        The validated scene; presets resolved, every default filled in.

    Raises
    ------
    vislight.core.errors.SceneError
        One line naming the file and the field that is wrong (also a ``ValueError``).
    TypeError
        ``path`` is not a str or an ``os.PathLike`` (an int is not a file descriptor here).

    Examples
    --------
    >>> import vislight as vl
    >>> scene = vl.load_scene("three_spheres")  # a shipped scene, by name
    >>> [o.shading.interpolation for o in scene.objects]
    ['flat', 'vertex', 'fragment']
    """
    return _load_scene(find_scene(path, "load_scene: path"))


def _scene_and_dir(scene_or_path, size=None,
                   where: str = "render") -> tuple[Scene, str, Path | None]:
    """The scene, the name errors use, and the folder its mesh paths are relative to."""
    if isinstance(scene_or_path, Scene):
        scene, name, base = scene_or_path, "<scene>", None
    elif not isinstance(scene_or_path, (str, os.PathLike)):
        raise TypeError(f"{where}: scene_or_path: expected a vislight.scene.Scene, a scene "
                        "file's path (str or os.PathLike) or a shipped scene's name, got "
                        f"{type(scene_or_path).__name__}")
    else:
        path = find_scene(scene_or_path, f"{where}: scene_or_path")
        scene, name, base = _load_scene(path), str(path), path.parent
    if size is not None:
        scene = apply_override(scene, "window.size", [int(size[0]), int(size[1])], file="size")
    return scene, name, base


def _checked(scene_or_path, size=None, depth: int = 0,
             where: str = "render") -> tuple[Scene, str, Path | None]:
    """As :func:`_scene_and_dir`, with the checks ``vislight render`` makes (warnings).

    The warnings name the caller's line: ``depth`` counts the frames between it and the
    public function.
    """
    from vislight.core.regimes import regime_warnings
    from vislight.rendering.preflight import check_scene

    scene, name, base = _scene_and_dir(scene_or_path, size, where)
    for w in [*check_scene(scene, name, base), *regime_warnings(scene)]:
        warnings.warn(f"{name}: {w}", stacklevel=3 + depth)
    return scene, name, base


def render(scene_or_path: Scene | str | os.PathLike,
           size: tuple[int, int] | None = None) -> np.ndarray:
    """Render a scene through VTK with vislight's shaders, offscreen.

    The same pixels as ``vislight render SCENE -o OUT.png [--size WxH]`` writes.

    Parameters
    ----------
    scene_or_path : Scene or str or os.PathLike
        A scene, a scene file, or a shipped scene's name (a file at that path wins).
    size : (width, height), optional
        Overrides the scene's ``[window].size``.

    Returns
    -------
    ndarray
        ``(height, width, 3)`` uint8, row 0 at the top.

    Examples
    --------
    >>> import vislight as vl
    >>> image = vl.render(vl.examples.scene("default"), size=(160, 120))
    >>> image.shape, image.dtype
    ((120, 160, 3), dtype('uint8'))
    """
    return _render(scene_or_path, size, depth=1)


def _render(scene_or_path, size, depth: int) -> np.ndarray:
    _offscreen_default()
    from vislight.lab.autores import resolve_scene
    from vislight.rendering.readback import read_pixels
    from vislight.rendering.scene_view import SceneView

    scene, _name, base = _checked(scene_or_path, size, depth)
    view = SceneView(resolve_scene(scene), base_dir=base)
    try:
        view.render()
        return read_pixels(view.plotter.ren_win)
    finally:
        view.close()


def render_reference(scene_or_path: Scene | str | os.PathLike,
                     size: tuple[int, int] | None = None) -> np.ndarray:
    """Ray-cast a scene exactly (float64, analytic shapes), quantised as a framebuffer would.

    Parameters
    ----------
    scene_or_path : Scene or str or os.PathLike
        A scene of analytic shapes (no ``shape = "mesh"``), its file, or a shipped scene's
        name.
    size : (width, height), optional
        Overrides the scene's ``[window].size``.

    Returns
    -------
    ndarray
        ``(height, width, 3)`` uint8, row 0 at the top. The float64 image and each term
        alone are in :func:`vislight.core.reference.render_reference`.

    Examples
    --------
    >>> import vislight as vl
    >>> exact = vl.render_reference(vl.examples.scene("default"), size=(160, 120))
    >>> exact.shape
    (120, 160, 3)
    """
    from vislight.core.reference import check_reference_object
    from vislight.core.reference import render_reference as _reference

    scene, name, _base = _scene_and_dir(scene_or_path, size, "render_reference")
    for i, obj in enumerate(scene.objects):
        check_reference_object(obj, i, name)
    return _reference(scene, file=name).as_uint8()


def compare(scene_or_path: Scene | str | os.PathLike, size: tuple[int, int] | None = None, *,
            band: int = 2, terms: bool = True) -> dict:
    """Render a scene through VTK and exactly; the error, as ``vislight compare --json``.

    Parameters
    ----------
    scene_or_path : Scene or str or os.PathLike
        A scene of analytic shapes, its file, or a shipped scene's name.
    size : (width, height), optional
        Overrides the scene's ``[window].size`` (``--size``).
    band : int
        Pixels left out along silhouettes (``--band``).
    terms : bool
        Also measure each term alone (``--no-terms`` is False).

    Returns
    -------
    dict
        The JSON object ``vislight compare --json`` prints: ``error_mean``,
        ``error_rmse``, ``error_p99``, ``error_max`` (in 1/255) on ``pixels`` pixels,
        ``terms`` (the same per term), ``highlights``, ``size``, ``auto``,
        ``reference_ms`` (a timing) ...

    Examples
    --------
    >>> import vislight as vl
    >>> figures = vl.compare(vl.examples.scene("default"), terms=False)
    >>> figures["error_mean"] < 1.0  # within one 8-bit step on average
    True
    """
    _offscreen_default()
    from vislight.core.reference import check_reference_object
    from vislight.lab.autores import auto_choices, resolve_scene
    from vislight.rendering.measure import measure

    if band < 0:
        raise ValueError(f"band: expected 0 or more pixels, got {band}")
    scene, name, base = _checked(scene_or_path, size, where="compare")
    for i, obj in enumerate(scene.objects):
        check_reference_object(obj, i, name)
    m = measure(resolve_scene(scene), base_dir=base, terms=terms, band=band, file=name)
    out = {"scene": name, "size": list(scene.window.size), **m.comparison.to_dict(),
           "reference_ms": round(m.reference.ms, 1), "auto": auto_choices(scene)}
    return json.loads(json.dumps(out))


def plot(scene_or_path: Scene | str | os.PathLike, *, off_screen: bool | None = None,
         notebook: bool | None = None, window_size: tuple[int, int] | None = None,
         **show_kwargs: Any) -> Any:
    """Show a scene in a pyvista Plotter, lit by vislight (``pyvista.plot`` for scenes).

    In Jupyter the plotter goes through pyvista's notebook backends
    (``jupyter_backend="static"`` for a picture).

    Parameters
    ----------
    scene_or_path : Scene or str or os.PathLike
        A scene, a scene file, or a shipped scene's name (a file at that path wins).
    off_screen : bool, optional
        Draw without a window (pyvista's default when None).
    notebook : bool, optional
        Treat the call as inside a notebook (pyvista detects it when None).
    window_size : (width, height), optional
        Overrides the scene's ``[window].size``.
    **show_kwargs
        Passed to ``Plotter.show``: ``screenshot``, ``return_img``, ``jupyter_backend``,
        ``return_viewer``...

    Returns
    -------
    object
        What ``Plotter.show`` returns (None, an image, a notebook widget or picture).

    Examples
    --------
    >>> import vislight as vl
    >>> image = vl.plot(vl.examples.scene("cone"), off_screen=True, window_size=(160, 120),
    ...                 return_img=True)
    >>> image.shape
    (120, 160, 3)
    """
    _offscreen_default()
    import pyvista as pv

    from vislight.lab.autores import resolve_scene
    from vislight.rendering.scene_view import SceneView

    scene, _name, base = _checked(scene_or_path, window_size, where="plot")
    plotter = pv.Plotter(off_screen=off_screen, notebook=notebook,
                         window_size=list(scene.window.size))
    SceneView(resolve_scene(scene), plotter=plotter, base_dir=base)
    plotter.renderer.camera_set = True  # the scene's camera: show() must not reset it
    return plotter.show(**show_kwargs)
