"""The material presets of ``data/materials.toml``."""

from __future__ import annotations

import functools
import tomllib
from pathlib import Path

from vislight.core.errors import SceneError
from vislight.core.resources import MATERIALS_FILE


@functools.lru_cache(maxsize=4)
def load_presets(path: Path = MATERIALS_FILE) -> dict[str, dict]:
    """Return ``{name: {"ka", "kd", "ks", "shininess"}}`` from a materials TOML file.

    Raises
    ------
    SceneError
        If the file is missing or not valid TOML.
    """
    try:
        with open(path, "rb") as f:
            table = tomllib.load(f)
    except OSError as exc:
        raise SceneError(f"cannot read the material table ({exc.strerror})", str(path)) from None
    except tomllib.TOMLDecodeError as exc:
        raise SceneError(f"not valid TOML: {exc}", str(path)) from None
    return {name: dict(values) for name, values in table.items()}


def preset_names() -> list[str]:
    """Return the preset names, in file order."""
    return list(load_presets())
