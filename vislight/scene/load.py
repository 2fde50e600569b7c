"""Reading, validating, editing and saving scene files.

Every error is a :class:`~vislight.core.errors.SceneError` whose one line names the file, the
field (written as in the TOML file: ``[light].position``, ``[[objects]][0].material.kd``)
and what was expected.
"""

from __future__ import annotations

import copy
import difflib
import os
import tomllib
import typing
from pathlib import Path
from typing import Any

import tomli_w
from pydantic import BaseModel, ValidationError

from vislight.core.atomic_write import write_text_atomic
from vislight.core.errors import SceneError, show
from vislight.core.input_files import check_input_file, read_input_bytes
from vislight.core.resources import find_scene
from vislight.scene.materials import load_presets
from vislight.scene.schema import Scene, normalise_light_shorthand

__all__ = [
    "load_scene",
    "read_scene",
    "parse_scene",
    "scene_to_dict",
    "save_scene",
    "apply_override",
    "parse_override",
    "field_name",
    "canonical_key",
]


#: words users write for a value the format spells otherwise
SYNONYMS = {
    "gouraud": "vertex", "per-vertex": "vertex", "smooth": "fragment", "phong-shading": "fragment",
    "per-fragment": "fragment", "pixel": "fragment", "per-pixel": "fragment", "faceted": "flat",
    "naive": "model", "inverse": "inverse-transpose", "blinn": "blinn-phong",
    "diffuse": "lambert", "directional-light": "directional", "positional": "point",
}


def field_name(loc: tuple) -> str:
    """Write a location tuple the way the TOML file spells it.

    Examples
    --------
    >>> field_name(("light", "position"))
    '[light].position'
    >>> field_name(("objects", 0, "material", "kd"))
    '[[objects]][0].material.kd'
    """
    if not loc:
        return "(top level)"
    head, *rest = loc
    if head in ("objects", "lights"):
        out = f"[[{head}]]"
    elif rest:
        out = f"[{head}]"
    else:
        return str(head)
    for part in rest:
        out += f"[{part}]" if isinstance(part, int) else f".{part}"
    return out


def _model_of(annotation: Any) -> type[BaseModel] | None:
    """Return the pydantic model inside an annotation (``list[M]``, ``M | None``...)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in typing.get_args(annotation):
        m = _model_of(arg)
        if m is not None:
            return m
    return None


def _check_unknown_keys(data: Any, model: type[BaseModel], loc: tuple, file: str) -> None:
    """Reject keys the schema does not know, suggesting the nearest known one."""
    if not isinstance(data, dict):
        return
    fields = model.model_fields
    known = [*fields, "light"] if model is Scene else list(fields)  # [light]: the shorthand
    for key, value in data.items():
        if key not in fields:
            near = difflib.get_close_matches(str(key), known, n=1, cutoff=0.6)
            hint = f'; did you mean "{near[0]}"?' if near else f"; known keys: {', '.join(fields)}"
            raise SceneError(f'unknown key "{show(key, 80)}"{hint}', file,
                             field_name((*loc, key)))
        sub = _model_of(fields[key].annotation)
        if sub is None:
            continue
        if isinstance(value, list):
            for i, item in enumerate(value):
                _check_unknown_keys(item, sub, (*loc, key, i), file)
        else:
            _check_unknown_keys(value, sub, (*loc, key), file)


def _resolve_presets(data: dict, file: str) -> dict:
    """Fill each object's material from its preset; explicit keys win."""
    objects = data.get("objects")
    if not isinstance(objects, list):
        return data
    presets = None
    for i, obj in enumerate(objects):
        if not isinstance(obj, dict) or not isinstance(obj.get("material"), dict):
            continue
        mat = obj["material"]
        name = mat.get("preset")
        if name is None:
            continue
        presets = presets or load_presets()
        if not isinstance(name, str):
            raise SceneError(f"expected the name of a preset (a string), got {type(name).__name__}"
                             f" {show(repr(name), 60)}", file,
                             field_name(("objects", i, "material", "preset")))
        if name not in presets:
            near = difflib.get_close_matches(str(name), list(presets), n=1, cutoff=0.5)
            hint = f'; did you mean "{near[0]}"? The' if near else "; the"
            raise SceneError(
                f'unknown preset "{show(name, 80)}"{hint} presets (data/materials.toml): '
                f"{', '.join(presets)}",
                file,
                field_name(("objects", i, "material", "preset")),
            )
        obj["material"] = {**presets[name], **mat}
    return data


def _message(err: dict) -> str:
    msg = err["msg"]
    for prefix in ("Value error, ", "Assertion failed, "):
        if msg.startswith(prefix):
            msg = msg[len(prefix) :]
    kind = err.get("type", "")
    if kind == "literal_error":
        got = err.get("input")
        msg = f"{msg}, got {show(repr(got), 80)}"
        near = None
        expected = err.get("ctx", {}).get("expected", "")
        options = [o.strip().strip("'") for o in expected.replace(" or ", ",").split(",")]
        if isinstance(got, str):
            synonym = SYNONYMS.get(got.lower().replace("_", "-"))
            near = [synonym] if synonym in options else None
            near = near or difflib.get_close_matches(got, options, n=1, cutoff=0.5)
        if near:
            msg += f'; did you mean "{near[0]}"?'
    elif kind in ("float_type", "int_type", "float_parsing", "int_parsing", "bool_type",
                  "greater_than", "greater_than_equal", "less_than", "less_than_equal",
                  "int_from_float", "finite_number", "string_type"):
        msg = f"{msg}, got {show(repr(err.get('input')), 80)}"
    return msg


def _loc_and_message(err: dict) -> tuple[tuple, str]:
    """Split a pydantic error into the field location and the message.

    Model validators name their field at the start of the message (``"view_up: ..."``);
    that field is moved into the location. Union branches (``int``, ``literal[...]``) are
    dropped from the location.
    """
    branch_tags = {"int", "float", "str", "bool", "list", "dict"}
    loc = tuple(
        p for p in err["loc"]
        if isinstance(p, int) or not (p in branch_tags or "[" in str(p) or "-" in str(p))
    )
    msg = _message(err)
    head, sep, tail = msg.partition(": ")
    if sep and head.isidentifier() and " " not in head:
        loc = (*loc, head)
        msg = tail
    return loc, msg


def parse_scene(data: dict, file: str = "<scene>") -> Scene:
    """Validate a scene given as a dict (as read from TOML).

    Parameters
    ----------
    data : dict
        The parsed TOML document.
    file : str
        The file name used in error messages.

    Returns
    -------
    Scene
        The validated scene, presets resolved.

    Raises
    ------
    SceneError
        On the first problem found, naming the field.
    """
    if not isinstance(data, dict):
        raise SceneError("expected a TOML table at the top level", file)
    data = copy.deepcopy(data)
    try:
        data, shorthand = normalise_light_shorthand(data)
    except ValueError as exc:
        raise SceneError(str(exc).partition(": ")[2], file, "light") from None

    def named(loc: tuple) -> str:
        # a file that wrote the one-light [light] shorthand reads its errors that way
        if shorthand and loc[:2] == ("lights", 0):
            loc = ("light", *loc[2:])
        return field_name(loc)

    try:
        _check_unknown_keys(data, Scene, (), file)
    except SceneError as exc:
        if shorthand and exc.field and exc.field.startswith("[[lights]][0]"):
            exc = SceneError(exc.message, file, "[light]" + exc.field[len("[[lights]][0]"):])
        raise exc from None
    data = _resolve_presets(data, file)
    try:
        return Scene.model_validate(data)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc, msg = _loc_and_message(err)
        raise SceneError(msg, file, named(loc)) from None


#: the largest scene file read (a scene is a few kB; this keeps /dev/zero-like mistakes cheap)
MAX_SCENE_BYTES = 1 << 20
#: the deepest nesting of arrays and tables a scene may hold (the format needs 3: a matrix)
MAX_NESTING = 8


def _check_nesting(data: Any, file: str) -> None:
    """Refuse data nested deeper than :data:`MAX_NESTING` (iterative: no recursion)."""
    stack: list[tuple[Any, tuple, int]] = [(data, (), 0)]
    while stack:
        node, loc, depth = stack.pop()
        if depth > MAX_NESTING:
            raise SceneError(f"arrays or tables nested more than {MAX_NESTING} levels deep",
                             file, field_name(loc[:4]))
        if isinstance(node, dict):
            stack.extend((v, (*loc, k), depth + 1) for k, v in node.items())
        elif isinstance(node, list):
            stack.extend((v, (*loc, i), depth + 1) for i, v in enumerate(node))


def _invisible_hint(text: str, error: str) -> str | None:
    """Name an invisible character on the line a TOML error points at, if there is one."""
    import re
    import unicodedata

    m = re.search(r"at line (\d+)", error)
    if not m:
        return None
    n = int(m.group(1))
    lines = text.splitlines()
    if not 1 <= n <= len(lines):
        return None
    for col, ch in enumerate(lines[n - 1], start=1):
        cat = unicodedata.category(ch)
        if ch not in " \t" and (cat.startswith("C") or cat.startswith("Z")):
            return (f"line {n}, column {col} holds an invisible character {show(ch)} "
                    f"({unicodedata.name(ch, 'unnamed').lower()}); delete it")
    return None


def read_scene(path: str | os.PathLike) -> tuple[Scene, list[str]]:
    """Read and validate a scene file; return it with warnings about the file itself.

    ``path`` may be a shipped scene's name (``"three_spheres"``): a file at that path wins
    (:func:`vislight.core.resources.find_scene`). The path must be a regular file of at
    most :data:`MAX_SCENE_BYTES` (a FIFO, a device or a folder is refused before anything
    reads it). A UTF-8 byte order mark is skipped. A file that holds no settings at all
    gives a warning: the defaults are drawn.

    Returns
    -------
    (Scene, list of str)

    Raises
    ------
    SceneError
        If the file cannot be read, is not TOML or does not validate.
    TypeError
        If ``path`` is not a str or an ``os.PathLike`` (an int is no file descriptor here).
    """
    path = find_scene(path)
    file = str(path)
    check_input_file(path, "a scene file (.toml)", MAX_SCENE_BYTES, SceneError)
    # opened without blocking and checked again: a name that became a FIFO since the stat
    raw = read_input_bytes(path, "a scene file (.toml)", MAX_SCENE_BYTES, SceneError, file)
    if raw.startswith(b"\xef\xbb\xbf"):  # a UTF-8 byte order mark, as some editors write
        raw = raw[3:]
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise SceneError(f"not a text file (expected UTF-8 TOML; line {line} holds byte "
                         f"0x{raw[exc.start]:02x})", file) from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SceneError(f"not valid TOML: {_invisible_hint(text, str(exc)) or exc}",
                         file) from None
    except RecursionError:
        raise SceneError(f"arrays or tables nested too deeply to read (a scene nests at most "
                         f"{MAX_NESTING} levels)", file) from None
    _check_nesting(data, file)
    warnings = []
    if not data:
        warnings.append("the file is empty (it sets nothing): drawing the default scene")
    return parse_scene(data, file), warnings


def load_scene(path: str | os.PathLike) -> Scene:
    """Read and validate a scene file (:func:`read_scene` without its warnings).

    Raises
    ------
    SceneError
        If the file cannot be read, is not TOML or does not validate.
    """
    return read_scene(path)[0]


def scene_to_dict(scene: Scene) -> dict:
    """Return the scene as a TOML-ready dict (``None`` values dropped)."""
    return _drop_none(scene.model_dump(mode="json"))


def _drop_none(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _drop_none(v) for k, v in value.items() if v is not None}
    if isinstance(value, list):
        return [_drop_none(v) for v in value]
    return value


def save_scene(scene: Scene, path: str | os.PathLike, *, overwrite_invalid: bool = False) -> None:
    """Write the scene atomically (a temporary file in the same folder, then a rename).

    An existing file that does not load as a scene is never overwritten (it may be the
    user's work with one typo in it) unless ``overwrite_invalid`` is true.

    Raises
    ------
    SceneError
        When ``path`` exists and does not load as a scene.
    """
    path = Path(path)
    if not overwrite_invalid and path.exists():
        try:
            load_scene(path)
        except SceneError as exc:
            raise SceneError(
                f"not overwritten: the file there does not load as a scene ({exc.message}); "
                "fix it, or save under another name",
                str(path),
                exc.field,
            ) from None
    text = tomli_w.dumps(scene_to_dict(scene))
    write_text_atomic(path, "# vislight scene (format: docs/scene-format.md)\n" + text)


def parse_override(text: str) -> tuple[str, Any]:
    """Parse ``section.key=value`` (the value in TOML syntax; bare words are strings)."""
    key, sep, value = text.partition("=")
    key = key.strip()
    if not sep or not key:
        raise SceneError(f"expected section.key=value, got {text!r}", "--set")
    if "\n" in text or "\r" in text:  # TOML would read a second key or table and drop it
        raise SceneError(f"one key=value per --set, got several lines: {show(text, 80)!r}",
                         "--set " + show(key.splitlines()[0] if key else key, 80))
    try:
        parsed = tomllib.loads(f"v = {value.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        parsed = value.strip()
    except RecursionError:
        raise SceneError("the value is nested too deeply", "--set " + show(key, 80)) from None
    _check_nesting(parsed, "--set " + key)
    return key, parsed


def _missing(node: Any, part: str | int) -> str:
    """Why ``node[part]`` does not exist, with the items or keys there are."""
    if isinstance(node, list):
        if not node:
            return "no such item; the list is empty"
        if len(node) == 1:
            return "no such item; there is one, index 0"
        return f"no such item; there are {len(node)}, indices 0..{len(node) - 1}"
    if isinstance(node, dict):
        keys = [str(k) for k in node]
        near = difflib.get_close_matches(str(part), keys, n=1, cutoff=0.6)
        return "no such field" + (f'; did you mean "{near[0]}"?' if near
                                  else f"; known keys: {', '.join(keys)}")
    return "no such field"


def canonical_key(key: str) -> str:
    """The dotted key in the scene's one list of lights: ``light.x`` is ``lights.0.x``.

    >>> canonical_key("light.position"), canonical_key("lights.2.diffuse")
    ('lights.0.position', 'lights.2.diffuse')
    """
    if key == "light" or key.startswith("light."):
        return "lights.0" + key[len("light"):]
    return key


def apply_override(scene: Scene, key: str, value: Any, file: str = "--set") -> Scene:
    """Return a new scene with ``key`` (dotted, list items by index) set to ``value``.

    ``objects.0.material.shininess``, ``shading.interpolation``, ``lights.1.position`` ...
    ``light.x`` (the one-light shorthand) is ``lights.0.x``. The result is validated like a
    file.
    """
    if canonical_key(key) != key:
        try:
            return apply_override(scene, canonical_key(key), value, file)
        except SceneError as exc:
            f = exc.field or ""
            if f.startswith("[[lights]][0]"):
                f = "[light]" + f[len("[[lights]][0]"):]
            raise SceneError(exc.message, exc.file, f) from None
    data = scene_to_dict(scene)
    # ASCII digits only: "²".isdigit() is true and int("²") fails
    parts: list[str | int] = [int(p) if p.isascii() and p.isdigit() else p for p in key.split(".")]
    node: Any = data
    for i, part in enumerate(parts[:-1]):
        try:
            node = node[part]
        except (KeyError, IndexError, TypeError):
            raise SceneError(
                _missing(node, part), file, field_name(tuple(parts[: i + 1]))
            ) from None
    last = parts[-1]
    if isinstance(node, list):
        if not isinstance(last, int) or last >= len(node):
            raise SceneError(_missing(node, last), file, field_name(tuple(parts)))
    elif isinstance(node, dict):
        if last == "preset" and "material" in key:
            # a preset replaces the coefficients it names
            presets = load_presets()
            if isinstance(value, str) and value in presets:
                node.update(presets[value])
    else:
        raise SceneError("no such field", file, field_name(tuple(parts)))
    node[last] = value
    return parse_scene(data, file)
