"""Where vislight finds its data: scenes, materials and shaders."""

from __future__ import annotations

import os
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent
SHADER_DIR = PACKAGE_DIR / "shaders"
#: ``data/`` beside the package in a checkout (the install is editable); override with
#: the ``VISLIGHT_DATA`` environment variable.
DATA_DIR = Path(os.environ.get("VISLIGHT_DATA", PACKAGE_DIR.parent / "data"))
SCENES_DIR = DATA_DIR / "scenes"
MESHES_DIR = DATA_DIR / "meshes"
MATERIALS_FILE = DATA_DIR / "materials.toml"
DEFAULT_SCENE = SCENES_DIR / "default.toml"
