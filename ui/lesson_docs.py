"""``docs/lessons/``: one page per lesson, with its screenshots in English and Croatian.

    xvfb-run -a -s "-noreset -screen 0 1600x1000x24" .venv/bin/python -m vislight_ui.lesson_docs docs/lessons

(``make lessons``). Each language is one process (Qt's translations are chosen at start):
``--lang en`` or ``--lang hr`` writes that language's screenshots ``NN-name.LANG.png``
(the window at 1400x900, cut to the view and the Lessons dock, at most 900 px wide, 256
colours dithered); the pages are written after both. ``--pages-only`` rewrites the pages alone.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

from vislight.lessons import QUANTITIES, Lesson, load_lessons
from vislight.lessons.checks import OPS
from vislight.lessons.formula import VALUE_NAMES

WIDTH = 900
LANG_NAMES = {"en": "English", "hr": "Hrvatski"}


def describe_check(check) -> str:
    """A check in words, as the lesson file states it (for the pages)."""
    if check.all:
        return " and ".join(describe_check(c) for c in check.all)
    if check.any:
        return "(" + " or ".join(describe_check(c) for c in check.any) + ")"
    what = f"`{check.key}`" if check.key else f"`{check.quantity}` of object {check.object}"
    if check.channel:
        what += f" ({check.channel})"
    return f"{what} {check.op} `{check.value}`"


def page(lesson: Lesson, count: int) -> str:
    """The markdown page of one lesson."""
    stem = lesson.path.stem
    nav = []
    if lesson.number > 1:
        nav.append(f"[← {lesson.number - 1}]({_stem(lesson.number - 1)}.md)")
    nav.append("[all lessons](README.md)")
    if lesson.number < count:
        nav.append(f"[{lesson.number + 1} →]({_stem(lesson.number + 1)}.md)")
    out = [f"# {lesson.number}. {lesson.title['en']} / {lesson.title['hr']}", "",
           " · ".join(nav), "",
           f"`vislight lesson {lesson.number}` (Croatian: `vislight lesson {lesson.number} --lang hr`);"
           f" the scene and tasks: [`data/lessons/{lesson.path.name}`]"
           f"(../../data/lessons/{lesson.path.name}).",
           "", f"<p align=\"center\">{lesson.formula}</p>", ""]
    for lang in ("en", "hr"):
        out += [f"## {LANG_NAMES[lang]}", "", f"![lesson {lesson.number}, {LANG_NAMES[lang]}]"
                f"({stem}.{lang}.png)", "", lesson.text[lang], "",
                "**Try this**" if lang == "en" else "**Pokušaj**", ""]
        out += [f"{i}. {t.text[lang]}" for i, t in enumerate(lesson.tasks, 1)]
        out.append("")
    out += ["## Checks", "", "What ticks each task (evaluated on the scene document):", ""]
    out += [f"{i}. {describe_check(t.check)}" for i, t in enumerate(lesson.tasks, 1)]
    return "\n".join(out) + "\n"


def _stem(number: int) -> str:
    return load_lessons()[number - 1].path.stem


def index(lessons: list[Lesson]) -> str:
    """The list of lessons."""
    out = ["# Lessons / Lekcije", "",
           "The lecture (*Osvjetljavanje*), one point at a time: each lesson is a scene to change, "
           "its formula with the numbers of the point you look at, and tasks ticked when done. "
           "In the GUI: Help > Lessons (Ctrl+L), `vislight gui --lesson N`, `--lang hr` for Croatian. "
           "Regenerate these pages and pictures with `make lessons`.", "",
           "| # | lesson | lekcija |", "|---|---|---|"]
    out += [f"| {les.number} | [{les.title['en']}]({les.path.stem}.md) | {les.title['hr']} |"
            for les in lessons]
    out += ["", "## Writing a lesson", "",
            "A lesson is `data/lessons/NN-name.toml`: an ordinary scene file (everything but "
            "`[lesson]` goes through the scene loader) plus a `[lesson]` table with `title` and "
            "`text` in `en` and `hr` (rich text: `<b>`, `<i>`, `<sub>`, `<sup>`, `<p>`), the "
            "`formula`, the `live` formula (one string, or `en` and `hr` when it has words; "
            "`{name}` is a number of the probed point: "
            + ", ".join(f"`{n}`" for n in VALUE_NAMES) + "), the `object` it follows, and two or "
            "three `[[lesson.tasks]]`, each a `text` per language, a `check` and the `solution` "
            "edits the tests perform. A bad file is one line naming the file and the field.", "",
            "A check is `{ key = \"objects.0.material.shininess\", op = \">\", value = 45 }` (a "
            "scene value), `{ quantity = \"...\", object = 0, channel = \"r\", op, value }` (a "
            "measured quantity; `channel` r, g, b, max, min or sum for per-channel ones), or "
            "`{ all = [...] }` / `{ any = [...] }`. Operators: "
            + ", ".join(f"`{o}`" for o in OPS) + ". Nothing is evaluated as code.", "",
            "| quantity | unit | what |", "|---|---|---|"]
    out += [f"| `{q.name}` | {q.unit or ('RGB' if q.rgb else '')} | {q.doc} |"
            for q in QUANTITIES.values()]
    return "\n".join(out) + "\n"


def _box(win) -> tuple[int, int, int, int]:
    """The view and the Lessons dock, in window pixels: (left, top, right, bottom)."""
    view = win.centralWidget()
    dock = win.lessons_dock
    tl = view.mapTo(win, view.rect().topLeft())
    dtl = dock.mapTo(win, dock.rect().topLeft())
    bottom = max(tl.y() + view.height(), dtl.y() + dock.height())
    return tl.x(), 0, max(tl.x() + view.width(), dtl.x() + dock.width()), bottom


def crop(path: Path, box: tuple[int, int, int, int]) -> None:
    """Keep the part of a screenshot a lesson is about (the view and the dock)."""
    from PIL import Image

    img = Image.open(path)
    scale = img.width / max(box[2], 1) if box[2] > img.width else 1.0
    img.crop(tuple(round(v * scale) for v in box)).save(path)


def shrink(path: Path, width: int = WIDTH) -> None:
    """Scale a screenshot to ``width`` and keep 256 colours, dithered.

    Small PNGs for the docs (about 60 KB); a palette without dithering bands the shading
    into rings that look like a coarse mesh.
    """
    from PIL import Image

    img = Image.open(path).convert("RGB")
    if img.width > width:
        img = img.resize((width, round(img.height * width / img.width)), Image.Resampling.LANCZOS)
    palette = img.quantize(256)
    img.quantize(palette=palette, dither=Image.Dither.FLOYDSTEINBERG).save(path, optimize=True)


def screenshots(folder: Path, lang: str) -> list[Path]:
    """Every lesson's window in ``lang`` (this process's language), one window for all."""
    from PySide6 import QtCore
    from vislight_ui import translation
    from vislight_ui.app import application, make_window, screenshot

    app = application()
    translation.install(app, lang)
    settings = QtCore.QSettings(QtCore.QSettings.Format.IniFormat,
                                QtCore.QSettings.Scope.UserScope, "vislight", "screenshot")
    settings.clear()
    win = make_window(None, (1400, 900), settings)
    win.show()
    app.processEvents()
    out = []
    try:
        for lesson in load_lessons():
            settings.remove("lessons")  # no progress shown: every task open
            win.show_lessons(lesson.number)
            path = folder / f"{lesson.path.stem}.{lang}.png"
            screenshot(win, path)
            crop(path, _box(win))
            shrink(path)
            out.append(path)
    finally:
        win.close()
    return out


def main(argv: list[str] | None = None) -> int:
    """Write the pages, and the screenshots of both languages (one process each)."""
    p = argparse.ArgumentParser(prog="python -m vislight_ui.lesson_docs")
    p.add_argument("folder", nargs="?", default="docs/lessons")
    p.add_argument("--lang", choices=tuple(LANG_NAMES), help="only this language's screenshots")
    p.add_argument("--pages-only", action="store_true")
    args = p.parse_args(argv)
    folder = Path(args.folder)
    folder.mkdir(parents=True, exist_ok=True)
    if args.lang:
        for path in screenshots(folder, args.lang):
            print(f"wrote {path}")
        return 0
    if not args.pages_only:
        for lang in LANG_NAMES:
            subprocess.run([sys.executable, "-m", "vislight_ui.lesson_docs", str(folder),
                            "--lang", lang], check=True)
    lessons = load_lessons()
    for lesson in lessons:
        path = folder / f"{lesson.path.stem}.md"
        path.write_text(page(lesson, len(lessons)), encoding="utf-8")
        print(f"wrote {path}")
    (folder / "README.md").write_text(index(lessons), encoding="utf-8")
    print(f"wrote {folder / 'README.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
