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
