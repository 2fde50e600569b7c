"""An open scene: the validated model, where it came from, and change events.

The GUI edits a :class:`SceneDocument`; renderers and panels listen to ``changed``.
Every edit goes through :meth:`SceneDocument.set`, validated exactly like a file, so the
document always holds a valid scene, and undo/redo is a list of (key, old, new).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from psygnal import Signal

from vislight.scene.load import (
    apply_override,
    canonical_key,
    load_scene,
    save_scene,
    scene_to_dict,
)
from vislight.scene.schema import Scene


def get_value(scene: Scene, key: str) -> Any:
    """Return the value at a dotted key (``objects.0.material.kd``) as plain data."""
    node: Any = scene_to_dict(scene)
    for part in canonical_key(key).split("."):
        node = node[int(part)] if part.isdigit() else node.get(part)
    return node


class SceneDocument:
    """A scene being worked on.

    Signals
    -------
    changed(str)
        After an edit, with the dotted key that changed (``""`` for a whole new scene).
    """

    changed = Signal(str)

    def __init__(self, scene: Scene | None = None, path: str | Path | None = None):
        self.scene = scene if scene is not None else Scene()
        self.path = Path(path) if path else None
        self.dirty = False
        self._undo: list[tuple[str, Any, Any]] = []
        self._redo: list[tuple[str, Any, Any]] = []

    @classmethod
    def open(cls, path: str | Path) -> SceneDocument:
        """Load a scene file (raises :class:`~vislight.core.errors.SceneError`)."""
        return cls(load_scene(path), path)

    @property
    def base_dir(self) -> Path:
        """The folder relative mesh paths are resolved against."""
        return self.path.parent if self.path else Path.cwd()

    def get(self, key: str) -> Any:
        """Return the value at a dotted key."""
        return get_value(self.scene, key)

    def set(self, key: str, value: Any, *, record: bool = True) -> None:
        """Validate and apply one edit, then emit ``changed(key)``.

        Raises
        ------
        SceneError
            If the new value is not valid; the document is left unchanged.
        """
        old = self.get(key)
        if old == value:
            return
        self.scene = apply_override(self.scene, key, value, file="edit")
        if record:
            self._undo.append((key, old, value))
            self._redo.clear()
        self.dirty = True
        self.changed.emit(key)

    def replace(self, scene: Scene, path: str | Path | None = None) -> None:
        """Swap in a whole new scene (open a file); clears the undo history."""
        self.scene = scene
        if path is not None:
            self.path = Path(path)
        self._undo.clear()
        self._redo.clear()
        self.dirty = False
        self.changed.emit("")

    def undo(self) -> bool:
        """Undo the last edit; return False when there is nothing to undo."""
        if not self._undo:
            return False
        key, old, new = self._undo.pop()
        self.set(key, old, record=False)
        self._redo.append((key, old, new))
        return True

    def redo(self) -> bool:
        """Redo the last undone edit; return False when there is nothing to redo."""
        if not self._redo:
            return False
        key, old, new = self._redo.pop()
        self.set(key, new, record=False)
        self._undo.append((key, old, new))
        return True

    def save(self, path: str | Path | None = None) -> Path:
        """Save atomically to ``path`` (or where the scene came from)."""
        target = Path(path) if path else self.path
        if target is None:
            raise ValueError("no path to save to")
        save_scene(self.scene, target)
        self.path = target
        self.dirty = False
        return target
