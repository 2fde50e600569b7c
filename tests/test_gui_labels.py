"""The GUI says what is what: labels, the edited object, overrides, ignored controls, help."""

from __future__ import annotations

import numpy as np
import pytest
from gui_support import choose, covered

from vislight.core.resources import SCENES_DIR

pytestmark = pytest.mark.gui


def test_labels_name_the_objects_in_the_list_the_docks_and_the_view(gui_window, qtbot):
    from PySide6 import QtCore

    win = gui_window(path=SCENES_DIR / "three_spheres.toml", size=(1200, 500))
    rows = [win.scene_panel.objects.item(i).text() for i in range(3)]
    assert rows == ["0: flat (sphere)", "1: Gouraud (sphere)", "2: Phong (sphere)"]
    # a click on a row selects it; every per-object panel says so in its title
    item = win.scene_panel.objects.visualItemRect(win.scene_panel.objects.item(1))
    qtbot.mouseClick(win.scene_panel.objects.viewport(), QtCore.Qt.MouseButton.LeftButton,
                     pos=item.center())
    assert win.selection.index == 1
    for dock in ("Scene", "Material", "Transform"):
        assert win.headers[dock].text() == "editing 1: Gouraud"
    assert win.headers["Shading"].text() == "editing the shading of all objects"
    # the selected object is outlined: the outline's pixels sit around the middle sphere
    assert win.marks.outlined == 1
    with win.marks.measuring():
        plain = win.viewport.image()
    marked = win.viewport.image()
    changed = np.any(marked != plain, axis=2)
    cols = np.nonzero(changed.any(axis=0))[0]
    w = plain.shape[1]
    assert changed.sum() > 50 and w * 0.3 < cols.mean() < w * 0.7
    # View > Object labels (L): text above each object
    win.labels_action.trigger()
    labelled = win.viewport.image()
    assert np.mean(np.any(labelled != marked, axis=2)) > 0.001
    win.labels_action.trigger()
    assert np.abs(win.viewport.image().astype(int) - marked.astype(int)).max() <= 1


def test_a_typed_label_is_kept_in_the_scene(gui_window, qtbot):
    from PySide6 import QtCore

    win = gui_window()
    edit = win.scene_panel.label
    edit.setFocus()
    qtbot.keyClicks(edit, "my sphere")
    qtbot.keyClick(edit, QtCore.Qt.Key.Key_Return)
    assert win.doc.scene.objects[0].label == "my sphere"
    assert win.scene_panel.objects.item(0).text() == "0: my sphere (sphere)"
    assert win.headers["Material"].text() == "editing 0: my sphere"


def test_add_places_the_new_object_beside_the_others(gui_window, qtbot):
    from PySide6 import QtCore

    win = gui_window(path=SCENES_DIR / "three_spheres.toml", size=(1200, 500))
    qtbot.mouseClick(win.scene_panel.add_button, QtCore.Qt.MouseButton.LeftButton)
    objs = win.doc.scene.objects
    assert len(objs) == 4 and win.selection.index == 3
    new = objs[3]
    for o in objs[:3]:  # no overlap with any other sphere
        assert np.linalg.norm(np.subtract(new.center, o.center)) > new.radius + o.radius


def test_shading_overrides_are_shown_and_can_be_cleared(gui_window, qtbot):
    from PySide6 import QtCore

    win = gui_window(path=SCENES_DIR / "three_spheres.toml", size=(1200, 500))
    sp = win.shading_panel
    note = sp.note.text()
    assert "not for every object" in note and "0: flat keeps its own interpolation" in note
    assert sp.clear_button.isVisible()
    before = win.viewport.image()
    qtbot.mouseClick(sp.clear_button, QtCore.Qt.MouseButton.LeftButton)
    assert all(o.shading.interpolation is None for o in win.doc.scene.objects)
    assert sp.note.text() == "applies to every object" and not sp.clear_button.isVisible()
    choose(qtbot, sp.interpolation, "flat")  # now it changes every sphere
    assert all(win.doc.scene.shading_for(i).interpolation == "flat" for i in range(3))
    assert np.mean(np.any(win.viewport.image() != before, axis=2)) > 0.02
    for _ in range(2):  # the arrow keys went fragment -> vertex -> flat: two steps
        win.undo_action.trigger()
    assert win.doc.scene.objects[0].shading.interpolation is None
    win.undo_action.trigger()  # the clear was one step
    assert win.doc.scene.objects[0].shading.interpolation == "flat"


def test_controls_the_model_ignores_are_disabled_and_say_why(gui_window, qtbot):
    win = gui_window()
    mp, sp = win.material_panel, win.shading_panel
    assert mp.shininess.isEnabled() and mp.colors["ka"].isEnabled()
    assert "(r.v)^n" in mp.shininess.toolTip() and "Ia ka" in mp.colors["ka"].toolTip()
    choose(qtbot, sp.model, "lecture")
    assert win.doc.scene.shading.model == "lecture"
    assert not mp.shininess.isEnabled() and "n = 8" in mp.shininess.toolTip()
    assert not mp.colors["ka"].isEnabled() and "no ambient" in mp.colors["ka"].toolTip()
    assert mp.colors["kd"].isEnabled()
    assert not win.light_panel.colors["ambient"].isEnabled()
    assert not sp.terms["ambient"].isEnabled()
    # the lobe follows the model: n = 8 whatever the material says
    win.lobe.flush()
    assert win.lobe.shininess == 8.0 and "lecture" in win.lobe.label.get_text()
    choose(qtbot, sp.model, "lambert")
    win.lobe.flush()
    assert "no specular" in win.lobe.label.get_text() and not win.lobe.line.get_visible()
    assert not mp.shininess.isEnabled() and mp.colors["ka"].isEnabled()
    # Blinn-Phong's lobe is of the angle between n and h: the axis says so, the caption fits
    choose(qtbot, sp.model, "blinn-phong")
    win.lobe.flush()
    assert win.lobe.ax.get_xlabel() == "angle between n and h (degrees)"
    win.lobe.canvas.draw()
    text = win.lobe.label.get_window_extent(win.lobe.canvas.get_renderer())
    assert 0 <= text.x0 and text.x1 <= win.lobe.figure.bbox.x1, (text, win.lobe.figure.bbox)
    choose(qtbot, sp.model, "phong")
    win.lobe.flush()
    assert win.lobe.ax.get_xlabel() == "angle between r and v (degrees)"


def test_all_terms_off_says_so_in_the_view(gui_window, qtbot):
    from PySide6 import QtCore

    win = gui_window()
    for t in ("ambient", "diffuse", "specular"):
        cb = win.shading_panel.terms[t]
        qtbot.mouseClick(cb, QtCore.Qt.MouseButton.LeftButton, pos=QtCore.QPoint(6, 8))
    assert win.doc.scene.shading.terms == []
    assert win.marks.notice is not None and "All terms are off" in win.marks.notice
    img = win.viewport.image()
    assert covered(img).sum() > 200  # the notice's text, not a black picture
    qtbot.mouseClick(win.shading_panel.terms["diffuse"], QtCore.Qt.MouseButton.LeftButton,
                     pos=QtCore.QPoint(6, 8))
    assert win.marks.notice is None


def test_every_panel_control_has_a_tooltip_and_help_lists_the_shortcuts(gui_window):
    from PySide6 import QtWidgets

    win = gui_window()
    missing = []
    for panel in (win.material_panel, win.shading_panel, win.transform_panel,
                  win.light_panel):
        for w in panel.findChildren(QtWidgets.QWidget):
            if isinstance(w, QtWidgets.QAbstractSpinBox | QtWidgets.QComboBox |
                          QtWidgets.QCheckBox | QtWidgets.QAbstractSlider) \
                    and not isinstance(w, QtWidgets.QScrollBar):
                tips, p = [], w
                while p is not None and p is not panel:
                    tips.append(p.toolTip())
                    p = p.parentWidget()
                if not any(tips):
                    missing.append(f"{type(panel).__name__}: {type(w).__name__}")
    assert missing == []
    text = win.shortcuts_text()
    assert "Undo" in text and "Open" in text and "Reset layout" not in text
    assert "Probe a point" in text
    help_menu = [a.text().replace("&", "") for a in win.menuBar().actions()[-1].menu().actions()]
    assert help_menu[-3:] == ["Keyboard shortcuts", "Documentation", "About vislight"]


def test_reset_layout_brings_every_dock_back(gui_window):
    win = gui_window()
    win.docks["Material"].setFloating(True)
    win.docks["Normals"].hide()
    win.reset_layout()
    assert not win.docks["Material"].isFloating()
    assert win.docks["Normals"].isVisibleTo(win) or win.tabifiedDockWidgets(win.docks["Normals"])
