"""Where vislight finds its data: scenes, materials and shaders.

Everything ships inside the package and is found through :mod:`importlib.resources`, so an
installed wheel works from any folder. In a checkout ``vislight/data`` is a link to the
repository's ``data/`` folder. The ``VISLIGHT_DATA`` environment variable points at another
data folder (with ``scenes/`` and ``materials.toml``) instead.
"""

from __future__ import annotations

import os
from importlib.resources import files
from pathlib import Path

PACKAGE_DIR = Path(str(files("vislight")))
SHADER_DIR = PACKAGE_DIR / "shaders"
DATA_DIR = Path(os.environ.get("VISLIGHT_DATA") or PACKAGE_DIR / "data")
SCENES_DIR = DATA_DIR / "scenes"
MATERIALS_FILE = DATA_DIR / "materials.toml"
DEFAULT_SCENE = SCENES_DIR / "default.toml"


def shipped_scenes() -> list[str]:
    """The names of the shipped scenes (their file names without ``.toml``), sorted.

    Examples
    --------
    >>> "three_spheres" in shipped_scenes()
    True
    """
    return sorted(p.stem for p in SCENES_DIR.glob("*.toml"))


def find_scene(path: str | os.PathLike, argument: str = "path") -> Path:
    """The scene file that ``path`` names: the path itself, else a shipped scene's file.

    The one place where a scene's name is turned into a file: every command (``vislight
    render three_spheres``), the GUI and the Python API (``vl.render("three_spheres")``)
    read scenes through it. Whatever is at ``path`` wins (a file ``three_spheres`` in the
    working folder is read, not the shipped scene); when nothing is there, a bare name
    (no folder in it, no suffix or ``.toml``) is a shipped scene's (:data:`SCENES_DIR`).

    Parameters
    ----------
    path : str or os.PathLike
        A scene file's path, or a shipped scene's name (``"three_spheres"``).
    argument : str
        What the caller calls ``path``, for the ``TypeError``.

    Returns
    -------
    pathlib.Path
        ``path`` itself, or the shipped file. A path that names nothing and is no bare
        name is returned as it is: reading it says ``no such file``.

    Raises
    ------
    TypeError
        ``path`` is not a str or an ``os.PathLike`` of one (an int is not taken as a file
        descriptor).
    vislight.core.errors.SceneError
        A bare name that is neither a file nor a shipped scene: the message lists the
        shipped scenes.

    Examples
    --------
    >>> find_scene("three_spheres") == SCENES_DIR / "three_spheres.toml"
    True
    """
    from vislight.core.errors import SceneError, show

    text = os.fspath(path) if isinstance(path, (str, os.PathLike)) else None
    if not isinstance(text, str):
        raise TypeError(f"{argument}: expected a scene file's path (str or os.PathLike) or a "
                        f"shipped scene's name, got {type(path).__name__} {show(repr(path), 60)}")
    try:
        os.lstat(text)
        return Path(text)  # a file, a link, a folder, a FIFO: whatever is there wins
    except FileNotFoundError:
        pass  # nothing there: perhaps a shipped scene's name
    except (OSError, ValueError):  # too long, a loop, no permission, a NUL: reading says so
        return Path(text)
    seps = [s for s in (os.sep, os.altsep) if s]
    candidate = Path(text)
    if not text or any(s in text for s in seps) or candidate.suffix not in ("", ".toml"):
        return candidate
    from vislight.core.input_files import working_folder_gone

    if working_folder_gone():  # nothing can be said about the working folder: reading says so
        return candidate
    name = candidate.stem if candidate.suffix == ".toml" else text
    known = shipped_scenes()
    if name in known:
        return SCENES_DIR / f"{name}.toml"
    import difflib

    near = difflib.get_close_matches(name, known, n=1, cutoff=0.6)
    hint = f'; did you mean "{near[0]}"?' if near else ""
    raise SceneError(f"no such file or shipped scene{hint} (shipped scenes: {', '.join(known)})",
                     text)
