"""Lessons: the lecture, one point at a time, each a scene with a text and tasks.

A lesson file ``data/lessons/NN-name.toml`` is a scene file (everything but its
``[lesson]`` table goes through :func:`vislight.scene.load.parse_scene`, the loader every
scene goes through) plus the lesson::

    [lesson]
    title = { en = "Lambert's cosine law", hr = "Lambertov zakon kosinusa" }
    text = { en = "...", hr = "..." }        # rich text (a small HTML subset)
    formula = "I = I<sub>d</sub> k<sub>d</sub> (n · l)"
    live = "n · l = {n_dot_l}   I<sub>d</sub> k<sub>d</sub> (n · l) = {diffuse}"
    object = 0                               # the object the live formula follows

    [[lesson.tasks]]
    text = { en = "...", hr = "..." }
    check = { quantity = "n_dot_l", op = "<", value = 0.5 }

``live`` (one string, or a table per language when it has words) names values of
:func:`vislight.lessons.formula.formula_values` in braces; the GUI fills them from the
probed point (or the object's point when nothing is probed). The checks are
:mod:`vislight.lessons.checks`.
"""

from __future__ import annotations

import re
import tomllib
from dataclasses import dataclass
from pathlib import Path

from vislight.core.errors import SceneError
from vislight.core.resources import DATA_DIR
from vislight.lessons.checks import Check, parse_check
from vislight.scene.load import parse_scene
from vislight.scene.schema import Scene

LESSONS_DIR = DATA_DIR / "lessons"
LANGUAGES = ("en", "hr")
_NAME = re.compile(r"^(\d\d)-([a-z0-9-]+)\.toml$")
_PLACEHOLDER = re.compile(r"\{([a-z_]+)\}")


@dataclass(frozen=True)
class Task:
    """One "try this": a text per language and the check that says it is done."""

    id: str
    text: dict[str, str]
    check: Check
    solution: tuple[tuple[str, object], ...] = ()
    """Edits (dotted key, value) that do the task: the tests perform them, and "show me"."""

    def met(self, scene: Scene, cache: dict | None = None) -> bool:
        """Whether the task is done in ``scene``.

        ``cache``, one dict for one scene shared by the lesson's tasks, measures each
        quantity once.
        """
        return self.check.met(scene, cache)


@dataclass(frozen=True)
class Lesson:
    """One lesson: its number, texts per language, formula, scene and tasks."""

    number: int
    id: str
    path: Path
    title: dict[str, str]
    text: dict[str, str]
    formula: str
    live: dict[str, str]
    object: int
    tasks: tuple[Task, ...]
    scene_data: dict

    def scene(self) -> Scene:
        """A fresh copy of the lesson's scene (validated as any scene file)."""
        return parse_scene(self.scene_data, str(self.path))

    def placeholders(self) -> list[str]:
        """The value names the live formula uses."""
        return sorted({n for text in self.live.values() for n in _PLACEHOLDER.findall(text)})


def _texts(data: object, file: str, field: str) -> dict[str, str]:
    if not isinstance(data, dict):
        raise SceneError(f"expected a table of texts per language ({', '.join(LANGUAGES)})", file, field)
    for lang in LANGUAGES:
        if not isinstance(data.get(lang), str) or not data[lang].strip():
            raise SceneError(f'missing the "{lang}" text', file, f"{field}.{lang}")
    extra = set(data) - set(LANGUAGES)
    if extra:
        raise SceneError(f"unknown language {sorted(extra)[0]!r}; expected {', '.join(LANGUAGES)}",
                         file, field)
    return {lang: data[lang].strip() for lang in LANGUAGES}


def load_lesson(path: str | Path) -> Lesson:
    """Read one lesson file; any problem is a one-line :class:`SceneError`."""
    from vislight.lessons.formula import VALUE_NAMES

    path = Path(path)
    file = str(path)
    match = _NAME.match(path.name)
    if not match:
        raise SceneError("a lesson file is named NN-name.toml (two digits, lower-case name)", file)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise SceneError(f"cannot read ({exc.strerror})", file) from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise SceneError(f"not valid TOML: {exc}", file) from None
    meta = data.pop("lesson", None)
    if not isinstance(meta, dict):
        raise SceneError("missing the [lesson] table (title, text, formula, tasks)", file, "[lesson]")
    known = {"title", "text", "formula", "live", "object", "tasks"}
    for k in meta:
        if k not in known:
            raise SceneError(f'unknown key "{k}"; known keys: {", ".join(sorted(known))}',
                             file, f"[lesson].{k}")
    scene = parse_scene(data, file)  # the scene part is an ordinary scene file
    title = _texts(meta.get("title"), file, "[lesson].title")
    text = _texts(meta.get("text"), file, "[lesson].text")
    formula = meta.get("formula")
    if not isinstance(formula, str) or not formula.strip():
        raise SceneError("expected the lesson's formula (rich text)", file, "[lesson].formula")
    live = meta.get("live", "")
    if isinstance(live, str):
        live = {lang: live.strip() for lang in LANGUAGES}
    else:
        live = _texts(live, file, "[lesson].live")
    for name in _PLACEHOLDER.findall(" ".join(live.values())):
        if name not in VALUE_NAMES:
            raise SceneError(f"unknown value {{{name}}}; known: {', '.join(VALUE_NAMES)}",
                             file, "[lesson].live")
    index = meta.get("object", 0)
    if isinstance(index, bool) or not isinstance(index, int) or not 0 <= index < len(scene.objects):
        raise SceneError(f"expected an object index 0..{len(scene.objects) - 1}", file, "[lesson].object")
    raw_tasks = meta.get("tasks")
    if not isinstance(raw_tasks, list) or not raw_tasks:
        raise SceneError("expected [[lesson.tasks]] (two or three)", file, "[lesson].tasks")
    tasks = []
    for i, t in enumerate(raw_tasks):
        field = f"[lesson].tasks[{i}]"
        if not isinstance(t, dict) or set(t) - {"text", "check", "solution"}:
            raise SceneError("a task has a text, a check and a solution, nothing else", file, field)
        check = parse_check(t.get("check"), file, f"{field}.check")
        solution = t.get("solution", [])
        if not isinstance(solution, list) or not all(
                isinstance(e, dict) and set(e) == {"key", "value"} and isinstance(e["key"], str)
                for e in solution):
            raise SceneError("expected a list of { key = ..., value = ... } edits", file, f"{field}.solution")
        for leaf in check.leaves():
            if leaf.quantity is not None and leaf.object >= len(scene.objects):
                raise SceneError(f"no object {leaf.object} in the scene", file, f"{field}.check.object")
        tasks.append(Task(f"{match.group(2)}.{i}", _texts(t.get("text"), file, f"{field}.text"), check,
                          tuple((e["key"], e["value"]) for e in solution)))
    return Lesson(int(match.group(1)), match.group(2), path, title, text, formula.strip(),
                  live, index, tuple(tasks), data)


def lesson_files(folder: str | Path | None = None) -> list[Path]:
    """The lesson files of a folder (the shipped ones by default), in their order."""
    folder = Path(folder) if folder is not None else LESSONS_DIR
    return sorted(p for p in folder.glob("*.toml") if _NAME.match(p.name))


def load_lessons(folder: str | Path | None = None) -> list[Lesson]:
    """Every lesson, in order (numbered 1, 2, ... without gaps)."""
    lessons = [load_lesson(p) for p in lesson_files(folder)]
    for i, lesson in enumerate(lessons, 1):
        if lesson.number != i:
            raise SceneError(f"expected lesson number {i:02d} here (the lessons are numbered 01, 02, ...)",
                             str(lesson.path))
    return lessons


def lesson_by_number(number: int, folder: str | Path | None = None) -> Lesson:
    """Lesson ``number`` (1-based); a :class:`SceneError` naming the range otherwise."""
    lessons = load_lessons(folder)
    if not 1 <= number <= len(lessons):
        raise SceneError(f"no lesson {number}; there are lessons 1..{len(lessons)}", "--lesson")
    return lessons[number - 1]
