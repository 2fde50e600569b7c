"""The main window's menu bar: File, Edit, View, Help, and the Help menu's own dialogs.

:func:`build_menus` makes the menus of a :class:`~vislight_ui.main_window.QtMainWindow`
and sets the actions other code reaches for on the window (``undo_action``,
``redo_action``, ``probe_action``, ``labels_action``, ``split_actions``,
``recent_menu``, ``examples_menu``). The slots stay the window's: a menu entry does what
the window does.

File > Open example lists the shipped scenes (``vislight/data/scenes``), each by its
description: the first sentence of the file's opening comment (:func:`scene_description`),
shown in the GUI's language; the file's name is the entry's status tip.
"""

from __future__ import annotations

import re
from pathlib import Path

from PySide6 import QtCore, QtGui, QtWidgets
from PySide6.QtCore import QT_TR_NOOP
from vislight_ui.model_notes import EQUATION
from vislight_ui.split_view import SPLIT_MODES
from vislight_ui.translation import tr

#: what the mouse does in the view (Help > Keyboard shortcuts, after the menus' keys)
MOUSE = ("", QT_TR_NOOP("In the view:"), QT_TR_NOOP("  left drag   rotate"),
         QT_TR_NOOP("  wheel       zoom"), QT_TR_NOOP("  shift drag  pan"),
         QT_TR_NOOP("  click an object   select it"),
         QT_TR_NOOP("  drag a light's disk   move the light (a directional one: round the scene)"),
         QT_TR_NOOP("  drag a spot's orange disk   aim the spot"),
         QT_TR_NOOP("  click (probe mode, P)   the equation's terms at that point"))


#: the longest description File > Open example shows (longer ones end at a clause)
DESCRIPTION_MAX = 85
#: each shipped scene's description (:func:`scene_description` of its file), written here
#: so that the translation tools find them; a test keeps them equal to the files'
EXAMPLE_DESCRIPTIONS = (
    QT_TR_NOOP("Distance attenuation, 1 / (kc + kl d + kq d^2)"),
    QT_TR_NOOP('resolution = "auto": vislight picks the coarsest tessellation whose error '
               'against…'),
    QT_TR_NOOP("A cone: the side normal follows the slope; at the apex the normal is not unique"),
    QT_TR_NOOP("A cylinder: radial normals on the side, axial on the caps (rim vertices "
               "duplicated)"),
    QT_TR_NOOP("The default scene: one sphere, lit by a point light with the corrected Phong "
               "model"),
    QT_TR_NOOP("A sphere scaled (1, 1, 3): an ellipsoid"),
    QT_TR_NOOP("The lecture's shaders beside the corrected Phong model, on two stretched "
               "spheres"),
    QT_TR_NOOP("A narrow spot light on a plane: per fragment (left) against per vertex (right)"),
    QT_TR_NOOP("Three-point lighting: a warm key light"),
    QT_TR_NOOP("Flat | Gouraud | Phong: the same coarse sphere (16 segments) shaded three ways"),
)


def scene_description(text: str, limit: int = DESCRIPTION_MAX) -> str:
    r"""A scene file's one-line description: the first sentence of its opening comment.

    A sentence longer than ``limit`` ends at its last clause break (``,`` ``;`` ``:`` or
    an opening parenthesis, outside parentheses) that keeps at least 30 characters, else
    at a word, with an ellipsis. No comment: ``""``.

    >>> scene_description("# A cone: the side normal follows the slope. More.\n[camera]")
    'A cone: the side normal follows the slope'
    >>> scene_description("# Three-point lighting: a warm key light, a cool fill light\n"
    ...                   "# on the other side (and a rim light).", limit=60)
    'Three-point lighting: a warm key light'
    >>> scene_description("# Attenuation: lights get weaker (by 1 / d^2, nearly) far away "
    ...                   "from things they light", limit=60)
    'Attenuation: lights get weaker'
    """
    lines = []
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("#"):
            lines.append(line.lstrip("#").strip())
        elif line or lines:
            break
    para = " ".join(x for x in lines if x)
    m = re.match(r"(.+?[.!?])(\s|$)", para)
    sentence = (m.group(1) if m else para).rstrip(".")
    if len(sentence) <= limit:
        return sentence
    depth, cuts = 0, []
    for i, ch in enumerate(sentence):
        if ch == "(":
            if depth == 0 and sentence[i - 1:i] == " ":
                cuts.append(i - 1)
            depth += 1
        elif ch == ")":
            depth -= 1
        elif depth == 0 and ch in ",;:" and sentence[i + 1:i + 2] == " ":
            cuts.append(i)
    fits = [c for c in cuts if 30 <= c <= limit]
    if fits:
        return sentence[:max(fits)]
    return sentence[:sentence.rfind(" ", 0, limit - 1)] + "…"


def example_scenes() -> list[tuple[Path, str]]:
    """The shipped scenes and their descriptions (untranslated), by file name."""
    from vislight.core.resources import SCENES_DIR

    out = []
    for path in sorted(Path(SCENES_DIR).glob("*.toml")):
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError):
            text = ""
        out.append((path, scene_description(text) or path.stem))
    return out


def _fill_examples(win, menu: QtWidgets.QMenu) -> None:
    """File > Open example: one entry per shipped scene, opened as File > Open would."""
    for path, description in example_scenes():
        act = QtGui.QAction(tr(description), win)
        act.setStatusTip(path.name)
        act.setData(str(path))
        act.triggered.connect(lambda _c=False, p=path: win.open_file(p))
        menu.addAction(act)


def _action(win, menu, text: str, slot, shortcut=None, checkable=False) -> QtGui.QAction:
    act = QtGui.QAction(text, win)
    if shortcut is not None:
        act.setShortcut(QtGui.QKeySequence(shortcut))
    act.setCheckable(checkable)
    act.triggered.connect(slot)
    menu.addAction(act)
    return act


def build_menus(win) -> None:
    """Fill ``win``'s menu bar (its docks must exist: View lists them)."""
    bar = win.menuBar()
    keys = QtGui.QKeySequence.StandardKey
    m = bar.addMenu(tr("&File"))
    _action(win, m, tr("&New"), win._on_new_click, keys.New)
    _action(win, m, tr("&Open..."), win._on_open_click, keys.Open)
    win.recent_menu = m.addMenu(tr("Open &recent"))
    win.examples_menu = m.addMenu(tr("Open e&xample"))
    _fill_examples(win, win.examples_menu)
    _action(win, m, tr("&Save"), win._on_save_click, keys.Save)
    _action(win, m, tr("Save &as..."), win._on_save_as_click, keys.SaveAs)
    m.addSeparator()
    _action(win, m, tr("Export &view as PNG..."), win._on_export_view_click, "Ctrl+E")
    _action(win, m, tr("Export &window as PNG..."), win._on_export_window_click, "Ctrl+Shift+E")
    _action(win, m, tr("Export the specular lobe &chart..."), win._on_export_chart_click)
    m.addSeparator()
    _action(win, m, tr("&Quit"), win.close, keys.Quit)
    e = bar.addMenu(tr("&Edit"))
    win.undo_action = _action(win, e, tr("&Undo"), win._on_undo_click, keys.Undo)
    win.redo_action = _action(win, e, tr("&Redo"), win._on_redo_click, keys.Redo)
    v = bar.addMenu(tr("&View"))
    _action(win, v, tr("&Reset camera"), win._on_reset_camera_click, "R")
    win.probe_action = _action(win, v, tr("&Probe a point (click the surface)"),
                               win._on_probe_toggle, "P", checkable=True)
    sm = v.addMenu(tr("&Split view"))
    group = QtGui.QActionGroup(win)
    win.split_actions = {}
    for i, mode in enumerate([QT_TR_NOOP("single"), *SPLIT_MODES]):
        act = _action(win, sm, tr(mode), lambda _c=False, md=mode: win.set_split_mode(md),
                      f"Ctrl+{i + 1}", checkable=True)
        group.addAction(act)
        win.split_actions[mode] = act
    win.split_actions["single"].setChecked(True)
    win.labels_action = _action(win, v, tr("Object &labels in the view"), win.marks_labels, "L",
                                checkable=True)
    _action(win, v, tr("Reset &layout"), win.reset_layout)
    v.addSeparator()
    for dock in win.docks.values():
        v.addAction(dock.toggleViewAction())
    h = bar.addMenu(tr("&Help"))
    _action(win, h, tr("&Lessons"), lambda: win.show_lessons(), "F1")
    _action(win, h, tr("&Keyboard shortcuts"), lambda: show_shortcuts(win), "Ctrl+F1")
    _action(win, h, tr("&Documentation"), lambda: open_docs(win))
    _action(win, h, tr("&About vislight"), lambda: show_about(win))


def shortcuts_text(win) -> str:
    """Every menu action with a shortcut, one per line, then what the mouse does."""
    rows = []
    for menu in win.menuBar().findChildren(QtWidgets.QMenu):
        for act in menu.actions():
            key = act.shortcut().toString(QtGui.QKeySequence.SequenceFormat.NativeText)
            if key and not act.isSeparator():
                rows.append(f"{key:>16}   {act.text().replace('&', '')}")
    return "\n".join([*dict.fromkeys(rows), *(tr(m) if m else m for m in MOUSE)])


def show_shortcuts(win) -> None:
    """Help > Keyboard shortcuts."""
    box = QtWidgets.QMessageBox(win)
    box.setWindowTitle(tr("Keyboard shortcuts"))
    box.setTextFormat(QtCore.Qt.TextFormat.PlainText)
    box.setText(shortcuts_text(win))
    box.setStyleSheet("QLabel { font-family: monospace; }")
    box.exec()


def show_about(win) -> None:
    """Help > About vislight."""
    from vislight import __version__

    QtWidgets.QMessageBox.about(
        win, tr("About vislight"),
        f"vislight {__version__}: a lab for the Phong illumination model.\n\n"
        f"{EQUATION}\n\n"
        "Our GLSL lighting in VTK, exact reference renders, normals and transforms.")


def open_docs(win) -> None:
    """Help > Documentation: docs/gui.md of a source checkout, else the project's page."""
    from vislight.core.resources import SCENES_DIR

    docs = Path(SCENES_DIR).resolve().parents[1] / "docs" / "gui.md"
    url = QtCore.QUrl.fromLocalFile(str(docs)) if docs.exists() else QtCore.QUrl(
        "https://pypi.org/project/vislight/")
    if not QtGui.QDesktopServices.openUrl(url):
        win.show_warning(f"cannot open {url.toString()}: see docs/gui.md")
