"""Languages: the Croatian translation is complete, shipped compiled, and leaves nothing English.

The walk looks at every text a user can read in the window (menus and their actions, dock
titles, labels, buttons, check boxes, group boxes, tabs, tool tips, combo box items) with
the Croatian translation installed; each must be a Croatian translation from
``ui/i18n/vislight_hr.ts``, the lesson's own Croatian text, or made only of numbers,
symbols and the scene format's own words (``sphere``, ``phong``, ``fragment``: the values a
scene file holds, which stay as they are written).
"""

from __future__ import annotations

import importlib.util
import os
import re
import shutil
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
spec = importlib.util.spec_from_file_location("translations", ROOT / "scripts" / "translations.py")
translations = importlib.util.module_from_spec(spec)
sys.modules["translations"] = translations
spec.loader.exec_module(translations)

pytestmark = pytest.mark.gui


def test_every_string_has_its_croatian_translation():
    msgs = translations.messages()
    assert len(msgs) > 10
    missing = [s for s, t in msgs.items() if not t]
    assert missing == [], f"untranslated: {missing[:10]}"


def test_the_ts_holds_every_tr_string_of_the_sources(tmp_path):
    ts = tmp_path / "check.ts"
    shutil.copy(translations.TS, ts)
    translations.update(ts)
    assert set(translations.messages(ts)) == set(translations.messages()), \
        "run `make translations`: the sources' strings and the .ts differ"


def test_the_shipped_qm_is_the_compiled_ts(tmp_path):
    qm = tmp_path / "check.qm"
    translations.release(translations.TS, qm)
    assert qm.read_bytes() == translations.QM.read_bytes(), "run `make translations`"


# -- the walk -----------------------------------------------------------------------------

def _literals(annotation) -> list[str]:
    import typing

    if typing.get_origin(annotation) is typing.Literal:
        return [a for a in typing.get_args(annotation) if isinstance(a, str)]
    return [v for a in typing.get_args(annotation) for v in _literals(a)]


def _format_words() -> set[str]:
    """The scene format's own words (every Literal value of the schema), presets, symbols."""

    from vislight.lessons import QUANTITIES

    # the scene format's values (phong, vertex, point, cone, brass ...) are not excused: the
    # combo boxes show each in Croatian (with the file's word after it), and so must every
    # other text; only the lessons' quantity names, symbols and proper names stay
    values = list(QUANTITIES)
    words = {w for v in values for w in re.findall(r"[A-Za-z]+", v)}
    # symbols of the lecture's equations and units
    words.update({"R", "G", "B", "x", "y", "z", "n", "l", "r", "v", "c", "f", "p", "ka", "kd",
                  "ks", "Ia", "Id", "Is", "M", "N", "det", "ms", "px", "deg", "rmse", "Gouraud",
                  "Phong", "Blinn", "GLSL", "VTK", "vislight", "cos", "RGB", "PNG", "toml", "max",
                  "min"})
    return words


def readable_texts(win) -> list[tuple[str, str]]:
    """(where, text) for every text a user can read in the window."""
    from PySide6 import QtGui, QtWidgets

    out = [("window title", win.windowTitle().split(" - ")[-1])]
    for w in win.findChildren(QtWidgets.QWidget):
        kind = type(w).__name__
        if isinstance(w, QtWidgets.QLabel):
            out.append((kind, w.text()))
        elif isinstance(w, QtWidgets.QAbstractButton):
            out.append((kind, w.text()))
        elif isinstance(w, QtWidgets.QGroupBox):
            out.append((kind, w.title()))
        elif isinstance(w, QtWidgets.QDockWidget):
            out.append((kind, w.windowTitle()))
        elif isinstance(w, QtWidgets.QMenu):
            out.append((kind, w.title()))
        elif isinstance(w, QtWidgets.QTabBar):
            out += [(kind, w.tabText(i)) for i in range(w.count())]
        elif isinstance(w, QtWidgets.QComboBox):
            out += [(kind, w.itemText(i)) for i in range(w.count())]
        elif isinstance(w, QtWidgets.QLineEdit):
            out.append((kind, w.placeholderText()))
        if w.toolTip():
            out.append((f"{kind} tooltip", w.toolTip()))
    for a in win.findChildren(QtGui.QAction):
        out.append(("action", a.text()))
        if a.toolTip() and a.toolTip() != a.text().replace("&", ""):
            out.append(("action tooltip", a.toolTip()))
    return [(k, t) for k, t in out if t and t.strip()]


def _plain(text: str) -> str:
    text = re.sub(r"<[^>]+>", " ", text)
    return text.replace("&nbsp;", " ").replace("&amp;", "&").replace("&lt;", "<").replace("&gt;", ">")


def core_messages(scene) -> set[str]:
    """Lines the GUI shows as the core (and the CLI) writes them: they stay English."""
    from vislight.core.regimes import regime_warnings
    from vislight.core.transforms import analyze, object_matrix

    out = set(regime_warnings(scene))
    for obj in scene.objects:
        try:
            out.add(analyze(object_matrix(obj)).summary())
        except Exception:  # noqa: BLE001 - a matrix the panel reports another way
            pass
    return out


def untranslated(win, lesson_texts: list[str]) -> list[tuple[str, str]]:
    """The texts that are neither Croatian translations nor format words."""
    hr = {t for t in translations.messages().values() if t}
    # Qt's own tool tip of an action: its text without "&" and a trailing "..."
    # Qt's own tool tip of an action: its text without "&" and a trailing "..." or "…"
    bare = {h.replace("&", "").removesuffix("...").removesuffix("…") for h in hr}
    patterns = [re.compile("^" + re.sub(r"\\\{\d+\\\}", ".*?", re.escape(t)) + "$", re.S)
                for t in hr if "{" in t]
    words = _format_words()
    core = core_messages(win.doc.scene)
    # a live formula: its template with the numbers filled in
    live = [re.compile("^" + re.sub(r"\\\{[a-z_]+\\\}", ".*?", re.escape(lt)) + "$", re.S)
            for lt in lesson_texts if "{" in lt]

    def ok(text: str) -> bool:
        if text in hr or text.replace("&", "").removesuffix("...").removesuffix("…") in bare \
                or any(p.match(text) for p in patterns):
            return True
        if any(text in lt or _plain(text).strip() in _plain(lt) for lt in lesson_texts):
            return True
        if any(p.match(text) for p in live):
            return True
        letters = re.findall(r"[A-Za-zČčĆćĐđŠšŽž]+", _plain(text).replace("&", ""))
        return all(w in words for w in letters)

    bad = []
    for where, text in readable_texts(win):
        if ok(text):
            continue
        lines = [ln.strip() for ln in _plain(text).splitlines() if ln.strip()]
        if len(lines) > 1 and all(ok(ln) or ln.removeprefix("- ") in core for ln in lines):
            continue
        if text.removeprefix("- ") in core:
            continue
        bad.append((where, text))
    return bad


def test_no_english_left_in_the_croatian_window(gui_window, qtbot):
    from PySide6 import QtWidgets
    from vislight_ui import translation

    from vislight.lessons import load_lessons

    app = QtWidgets.QApplication.instance()
    translation.install(app, "hr")
    try:
        win = gui_window()
        win.show_lessons(6)
        win.render_all()
        les = load_lessons()
        lesson_texts = [les[5].text["hr"], les[5].formula, les[5].live["hr"], les[5].title["hr"],
                        *[t.text["hr"] for t in les[5].tasks],
                        *[f"{x.number}. {x.title['hr']}" for x in les]]
        bad = untranslated(win, lesson_texts)
        assert bad == [], f"{len(bad)} English texts: {bad[:15]}"
        assert win.lessons.tasks_box.title() == "Pokušaj"
    finally:
        translation.install(app, "en")


def test_the_english_window_is_english(gui_window):
    win = gui_window()
    win.show_lessons(6)
    assert win.lessons.tasks_box.title() == "Try this"
    assert win.lessons.lesson.title["en"] in win.lessons.text.toPlainText()


def test_language_is_chosen_by_option_then_locale(qapp):
    from PySide6 import QtCore
    from vislight_ui import translation

    assert translation.choose("hr") == "hr"
    system = QtCore.QLocale.system().name().split("_")[0]
    assert translation.choose(None) == (system if system in ("en", "hr") else "en")
    with pytest.raises(ValueError, match="unknown language 'de'"):
        translation.install(qapp, "de")
    assert translation.install(qapp, "hr") == "hr" == translation.language()
    assert translation.tr("Try this") == "Pokušaj"
    assert translation.install(qapp, "en") == "en"
    assert translation.tr("Try this") == "Try this"


def test_the_save_discard_and_restore_dialogs_speak_croatian(gui_window, monkeypatch):
    """Every text of the two dialogs that guard the user's work, buttons included (Qt's own
    Save / Discard / Cancel come from Qt's Croatian translation)."""
    from PySide6 import QtWidgets
    from vislight_ui import translation

    app = QtWidgets.QApplication.instance()
    translation.install(app, "hr")
    boxes = []

    def fake_exec(box):
        boxes.append((box.windowTitle(), [lab.text() for lab in box.findChildren(QtWidgets.QLabel)
                                          if lab.text()],
                      [b.text() for b in box.buttons()]))
        return QtWidgets.QMessageBox.StandardButton.Cancel

    monkeypatch.setattr(QtWidgets.QMessageBox, "exec", fake_exec)
    try:
        win = gui_window()
        win.doc.set("objects.0.material.shininess", 55.0)
        assert win.maybe_save(translation.tr("A new scene")) is False
        rec = type("Rec", (), {"source": None, "saved_at": 0.0})()
        win._ask_restore_dialog(rec)
    finally:
        translation.install(app, "en")
    assert len(boxes) == 2
    (title1, texts1, buttons1), (title2, texts2, buttons2) = boxes
    assert title1 == "Nespremljene promjene" and title2 == "Vraćanje nespremljenog rada"
    assert any(t.startswith("Neimenovana scena ima nespremljene promjene.\nNova scena ih")
               for t in texts1), texts1
    assert any("Odbijanjem" in t for t in texts2) and any("neimenovana scena" in t for t in texts2)
    assert set(buttons2) == {"Vrati", "Odbaci kopiju"}
    english = re.compile(r"\b(the|unsaved|changes|save|discard|cancel|restore|scene|copy)\b", re.I)
    for text in [title1, *texts1, *buttons1, title2, *texts2, *buttons2]:
        assert not english.search(text.replace("&", "")), f"English in a Croatian dialog: {text!r}"


@pytest.mark.parametrize("name", ["three_lights", "spotlight", "cone", "ellipsoid"])
def test_no_english_left_in_any_panel_state(gui_window, name):
    """Every light of a scene selected in turn (point, directional, spot), every object, every
    dock raised: the combo boxes' values, the terms, the Transform readout, the snippet's
    first line, all in Croatian."""
    from PySide6 import QtWidgets
    from vislight_ui import translation

    from vislight.core.resources import SCENES_DIR

    app = QtWidgets.QApplication.instance()
    translation.install(app, "hr")
    try:
        win = gui_window(path=SCENES_DIR / f"{name}.toml", size=(1400, 900), hide=())
        bad = []
        for j in range(len(win.doc.scene.lights)):
            win.light_panel.list.setCurrentRow(j)
            for i in range(len(win.doc.scene.objects)):
                win.selection.set(i)
                for dock in win.docks.values():
                    dock.raise_()
                win.render_all()
                bad += [b for b in untranslated(win, []) if b not in bad]
        assert bad == [], f"{len(bad)} English texts: {bad[:15]}"
        from vislight_ui.value_names import VALUE_NAMES

        win.selection.set(0)
        shape = win.doc.scene.objects[0].shape
        assert win.scene_panel.shape.currentText() == translation.tr(VALUE_NAMES[shape])
        assert win.scene_panel.shape.value() == shape  # the file's value, whatever is shown
        # choosing a Croatian item writes the file's word into the scene
        box = win.shading_panel.interpolation
        want = "fragment" if win.doc.scene.shading.interpolation == "vertex" else "vertex"
        box.setCurrentIndex(box.findText(translation.tr(want)))
        assert box.currentText() == {"vertex": "po vrhovima (vertex)",
                                     "fragment": "po fragmentima (fragment)"}[want]
        assert win.doc.scene.shading.interpolation == want
    finally:
        translation.install(app, "en")


def test_the_shortcuts_dialog_speaks_croatian(gui_window):
    """Help > Keyboard shortcuts: the menus' actions and what the mouse does, in Croatian."""
    from PySide6 import QtWidgets
    from vislight_ui import translation

    app = QtWidgets.QApplication.instance()
    translation.install(app, "hr")
    try:
        text = gui_window().shortcuts_text()
        assert "U prikazu:" in text and "klik na objekt" in text
        assert "In the view" not in text and "left drag" not in text and "Undo" not in text
    finally:
        translation.install(app, "en")


def test_recompiling_the_translations_does_not_crash_a_running_gui(tmp_path):
    """``translations.py release`` while a GUI runs: the .qm is replaced in one step.

    Qt maps the .qm into memory; lrelease writing it in place under a running process
    crashed it (SIGBUS here; the one SIGSEGV of ``make lessons`` seen while it was
    recompiled). The running process keeps translating through 20 releases.
    """
    import subprocess

    ts, qm = tmp_path / "t.ts", tmp_path / "t.qm"
    shutil.copy(translations.TS, ts)
    translations.release(ts, qm)
    code = f"""
import sys, threading
sys.path.insert(0, {str(Path(translations.__file__).parent)!r})
import translations
from PySide6 import QtCore
app = QtCore.QCoreApplication([])
tr = QtCore.QTranslator()
assert tr.load({str(qm)!r})
app.installTranslator(tr)
done = []
def rewrite():
    for _ in range(20):
        translations.release(translations.Path({str(ts)!r}), translations.Path({str(qm)!r}))
    done.append(1)
threading.Thread(target=rewrite).start()
n = 0
while not done:
    assert QtCore.QCoreApplication.translate("", "Light") == "Svjetlo"
    n += 1
print(n)
"""
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300,
                       env={**os.environ, "QT_QPA_PLATFORM": "offscreen"})
    assert r.returncode == 0, (r.returncode, r.stderr[-2000:])
    assert int(r.stdout) > 1000  # it was translating while the file was replaced
