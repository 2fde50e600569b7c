"""Saving a scene into the file it came from, changing only what was edited.

A hand-written scene has comments, an order and a layout (one-line vectors, inline
tables). :func:`update_toml` parses the file with tomlkit, compares the scene as the file
loads with the scene being saved, and writes only the values that differ, each where the
file already has it (or in the table it belongs to). Everything else stays byte for byte:
one edit changes one line.

The comparison is between two *loaded* scenes, so values the file leaves to their defaults
or takes from a material preset are written only when the edit changed them.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path
from typing import Any

import tomlkit
from tomlkit.items import AoT, Table

from vislight.core.atomic_write import resolve_output, write_text_atomic
from vislight.core.errors import SceneError
from vislight.scene.load import load_scene, scene_to_dict
from vislight.scene.schema import Scene

HEADER = "# vislight scene (format: docs/scene-format.md)\n"


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        return float(a) == float(b)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    return a == b


def _plain(value: Any) -> Any:
    """A value as tomlkit should write it: small lists and dicts inline."""
    if isinstance(value, dict):
        t = tomlkit.inline_table()
        t.update({k: _plain(v) for k, v in value.items()})
        return t
    return value


def _merge(node, old: dict, new: dict) -> None:
    """Write into the tomlkit container ``node`` what differs between ``old`` and ``new``."""
    for key, value in new.items():
        before = old.get(key)
        if key in old and _same(before, value):
            continue
        have = node.get(key) if hasattr(node, "get") else None
        if isinstance(value, dict) and isinstance(before, dict) and have is not None \
                and hasattr(have, "get"):
            _merge(have, before, value)
        elif key in ("objects", "lights") and isinstance(have, AoT) \
                and isinstance(before, list) \
                and len(before) == len(value):
            for table, o, n in zip(have, before, value):
                _merge(table, o, n)
        elif key in ("objects", "lights") and isinstance(value, list):
            _replace_tables(node, key, have, before or [], value)
        elif isinstance(value, dict) and have is None and isinstance(
                node, Table | tomlkit.TOMLDocument):
            changed = {k: v for k, v in value.items()
                       if not (isinstance(before, dict) and k in before and _same(before[k], v))}
            if changed:
                node[key] = _table({k: v for k, v in changed.items()})
        else:
            node[key] = _plain(value)
    for key in [k for k in old if k not in new and k in node]:
        del node[key]


def _table(value: dict) -> Table:
    t = tomlkit.table()
    for k, v in value.items():
        t[k] = _plain(v)
    return t


def _replace_tables(node, key: str, have, before: list, value: list) -> None:
    """Objects (or lights) added or removed: keep the unchanged ones' tables, write the rest."""
    aot = tomlkit.aot()
    old_tables = list(have) if isinstance(have, AoT) else []
    for obj in value:
        # an object that is an old one unchanged keeps its table (comments and all)
        match = next((j for j, o in enumerate(before) if _same(o, obj)), None)
        if match is not None and match < len(old_tables):
            aot.append(old_tables[match])
        else:
            aot.append(_table(obj))
    node[key] = aot


def update_toml(text: str, old: Scene, new: Scene) -> str:
    """Return ``text`` (a scene file that loads as ``old``) edited to hold ``new``."""
    doc = tomlkit.parse(text)
    before, after = scene_to_dict(old), scene_to_dict(new)
    if "light" in doc and "lights" not in doc:  # the file's [light] is lights[0]
        one = len(before.get("lights", [])) == 1 and len(after.get("lights", [])) == 1
        if one:
            _merge(doc["light"], before["lights"][0], after["lights"][0])
        elif not _same(before.get("lights"), after.get("lights")):
            del doc["light"]  # lights added or removed: written as [[lights]] below
            before = {**before, "lights": []}
        if one:
            before = {k: v for k, v in before.items() if k != "lights"}
            after = {k: v for k, v in after.items() if k != "lights"}
    _merge(doc, before, after)
    return tomlkit.dumps(doc)


def save_round_trip(scene: Scene, path: str | os.PathLike, *, inputs=()) -> None:
    """Save ``scene`` to ``path`` atomically, editing the file there in place.

    A file that loads as a scene keeps its comments, order, layout and mode; a new file
    gets the full scene. A file there that does not load is never overwritten.

    Parameters
    ----------
    scene : Scene
        What to save.
    path : path
        The scene file to write.
    inputs : iterable of paths
        Files the scene reads (its mesh files, a lesson's file): ``path`` may not be one.

    Raises
    ------
    SceneError
        When ``path`` exists and does not load as a scene.
    OutputError
        When ``path`` is one of ``inputs`` (also through a symlink or a hard link), a
        folder, a device or a FIFO.
    """
    path = Path(path)
    inputs = list(inputs)
    resolve_output(path, inputs=inputs)  # one of the scene's own files: said before reading it
    mode = None
    if path.exists():
        try:
            old = load_scene(path)
        except SceneError as exc:
            raise SceneError(
                f"not overwritten: the file there does not load as a scene ({exc.message}); "
                "fix it, or save under another name", str(path), exc.field) from None
        text = update_toml(path.read_text(encoding="utf-8"), old, scene)
        mode = stat.S_IMODE(path.stat().st_mode)
    else:
        text = HEADER + tomlkit.dumps(scene_to_dict(scene))
    write_text_atomic(path, text, inputs=inputs)
    if mode is not None:
        os.chmod(path, mode)
    else:
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(path, 0o666 & ~umask)
