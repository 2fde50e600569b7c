"""Keeping an unsaved scene when the app exits, and offering it back on the next start.

No Qt here: the GUI calls :func:`keep_document` when it closes and :func:`pending` when
it starts. A recovery is two files in :func:`recovery_dir`: the scene
(``<name>-<key>.toml``, written atomically by :func:`~vislight.scene.save_scene`) and a
small JSON note beside it (where the scene came from, when it was kept). Each source file
has its own slot (``key`` is a hash of its path; ``untitled`` for a scene never saved), so
two windows do not overwrite each other's work. A recovery that no longer loads is moved
aside (``.broken``), never deleted.

The folder is ``$VISLIGHT_RECOVERY_DIR`` when set (tests), else the user's *state* folder
(platformdirs' ``user_state_path``): ``$XDG_STATE_HOME/vislight/recovery``
(``~/.local/state`` by default) on Linux, ``~/Library/Application Support`` on macOS,
``%LOCALAPPDATA%`` on Windows. Not the cache folder: cache cleaners (``bleachbit``, a
disk-space tool, ``rm -rf ~/.cache``) purge caches, and a recovery is the user's work.
Copies an older vislight kept in the cache folder are moved over on first use.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

import platformdirs

from vislight.core.atomic_write import write_text_atomic
from vislight.core.errors import SceneError
from vislight.scene import Scene, load_scene, save_scene

ENV = "VISLIGHT_RECOVERY_DIR"


def recovery_dir() -> Path:
    """The folder recoveries live in (created on first use by :func:`keep`)."""
    if os.environ.get(ENV):
        return Path(os.environ[ENV])
    return platformdirs.user_state_path("vislight", appauthor=False) / "recovery"


def legacy_recovery_dir() -> Path | None:
    """Where vislight 0.x kept recoveries (the user cache folder); None under ``$VISLIGHT_RECOVERY_DIR``."""
    if os.environ.get(ENV):
        return None
    return platformdirs.user_cache_path("vislight", appauthor=False) / "recovery"


def _adopt_legacy(folder: Path) -> None:
    """Move recoveries from the old cache folder into ``folder`` (never over a newer one)."""
    old = legacy_recovery_dir()
    if old is None or not old.is_dir() or old.resolve() == folder.resolve():
        return
    for path in old.iterdir():
        if path.suffix not in (".toml", ".json") and not path.name.endswith(".broken"):
            continue
        target = folder / path.name
        if target.exists():
            continue
        folder.mkdir(parents=True, exist_ok=True)
        try:
            shutil.move(str(path), target)
        except OSError:
            continue  # left where it was: read again next time


@dataclass
class Recovery:
    """A kept scene: the scene, where it came from, when it was kept, and its file."""

    scene: Scene
    source: Path | None
    saved_at: float
    path: Path

    def describe(self) -> str:
        """One line for a dialog: ``unsaved changes to FILE from DATE``."""
        when = time.strftime("%Y-%m-%d %H:%M", time.localtime(self.saved_at))
        what = str(self.source) if self.source else "an untitled scene"
        return f"unsaved changes to {what} from {when}"


def slot_name(source: str | os.PathLike | None, tag: str = "") -> str:
    """The file stem of a source's recovery slot (``tag``: a second slot of the source)."""
    suffix = f"-{tag}" if tag else ""
    if source is None:
        return f"untitled{suffix}"
    p = Path(source).expanduser().absolute()
    key = hashlib.sha1(str(p).encode("utf-8", "surrogatepass")).hexdigest()[:10]
    return f"{p.stem}-{key}{suffix}"


def keep(scene: Scene, source: str | os.PathLike | None = None, *, tag: str = "") -> Path:
    """Keep ``scene`` (unsaved work on ``source``, or an untitled scene); return its file.

    ``tag`` names a slot of its own beside the source's: e.g. ``"replaced"`` for work a
    lesson's scene replaced, which the window's later copies of its new scene (under the
    same source) do not overwrite.
    """
    folder = recovery_dir()
    folder.mkdir(parents=True, exist_ok=True)
    stem = slot_name(source, tag)
    path = folder / f"{stem}.toml"
    save_scene(scene, path, overwrite_invalid=True)  # our own file: a broken one is replaced
    note = {
        "source": str(Path(source).expanduser().absolute()) if source else None,
        "saved_at": time.time(),
    }
    write_text_atomic(folder / f"{stem}.json", json.dumps(note, indent=1))
    return path


def keep_document(doc) -> Path | None:
    """On exit: keep a document with unsaved changes, forget a saved one's recovery.

    Parameters
    ----------
    doc : SceneDocument
        The open document (``.scene``, ``.path``, ``.dirty``).

    Returns
    -------
    Path or None
        The recovery file written, or None when there was nothing unsaved.
    """
    if doc.dirty:
        return keep(doc.scene, doc.path)
    discard(doc.path)
    return None


def pending() -> list[Recovery]:
    """The recoveries to offer, newest first.

    Broken ones are moved aside, not offered. One whose source file was saved after it
    was kept (the work went into the file) is forgotten, not offered.
    """
    folder = recovery_dir()
    _adopt_legacy(folder)
    if not folder.is_dir():
        return []
    out = []
    for path in folder.glob("*.toml"):
        note_path = path.with_suffix(".json")
        try:
            note = json.loads(note_path.read_text(encoding="utf-8"))
            saved_at = float(note.get("saved_at", path.stat().st_mtime))
            source = Path(note["source"]) if note.get("source") else None
        except (OSError, ValueError, TypeError, AttributeError):
            saved_at, source = path.stat().st_mtime, None
        if source is not None and _saved_since(source, saved_at):
            discard(Recovery(None, source, saved_at, path))  # type: ignore[arg-type]
            continue
        try:
            scene = load_scene(path)
        except SceneError:
            _move_aside(path)
            _move_aside(note_path)
            continue
        out.append(Recovery(scene, source, saved_at, path))
    return sorted(out, key=lambda r: r.saved_at, reverse=True)


def discard(source: str | os.PathLike | None | Recovery = None) -> None:
    """Forget the recovery of ``source`` (after it was saved, restored or declined)."""
    stem = source.path.stem if isinstance(source, Recovery) else slot_name(source)
    for suffix in (".toml", ".json"):
        (recovery_dir() / f"{stem}{suffix}").unlink(missing_ok=True)


def _saved_since(source: Path, saved_at: float) -> bool:
    try:
        return source.stat().st_mtime > saved_at
    except OSError:
        return False


def _move_aside(path: Path) -> None:
    if path.exists():
        path.replace(path.with_name(f"{path.name}.{int(time.time())}.broken"))
