"""Nothing cut off: at 1400x900 (the default) and 1024x700 every panel fits its dock."""

from __future__ import annotations

import numpy as np
import pytest
from gui_support import covered

from vislight.core.resources import SCENES_DIR

pytestmark = pytest.mark.gui


def _settle(ms: int = 300) -> None:
    from PySide6 import QtCore, QtWidgets

    deadline = QtCore.QDeadlineTimer(ms)
    app = QtWidgets.QApplication.instance()
    while not deadline.hasExpired():
        app.processEvents(QtCore.QEventLoop.ProcessEventsFlag.AllEvents, 20)


def _first_start_window(qtbot, tmp_path, size):
    """The window as a first start opens it (no remembered layout) on three_spheres."""
    from PySide6 import QtCore
    from vislight_ui.app import make_window

    settings = QtCore.QSettings(str(tmp_path / f"{size[0]}.ini"),
                                QtCore.QSettings.Format.IniFormat)
    win = make_window(str(SCENES_DIR / "three_spheres.toml"), size, settings)
    qtbot.addWidget(win, before_close_func=lambda w: setattr(w, "ask_on_close", False))
    win.show()
    qtbot.waitExposed(win)
    _settle()
    return win


def _cut(win) -> list[str]:
    """What does not fit: each dock raised in turn, its panel against its scroll area."""
    from PySide6 import QtWidgets

    cut = []
    for name, dock in win.docks.items():
        if name == "Messages":
            continue
        dock.raise_()
        _settle(60)
        assert dock.isVisible(), name
        area = win.scroll_area(name)
        if area is None:  # the shader editor: its buttons must be in sight
            for b in (win.inspector.apply_button, win.inspector.clear_button):
                r = b.rect().translated(b.mapTo(dock, b.rect().topLeft()))
                if not dock.rect().contains(r):
                    cut.append(f"{name}: {b.text()}")
            continue
        need, have = area.widget().minimumSizeHint(), area.viewport().size()
        if need.width() > have.width() or need.height() > have.height():
            cut.append(f"{name}: needs {need.width()}x{need.height()}, "
                       f"has {have.width()}x{have.height()}")
        # what the user sees: a panel with word-wrapped text is laid out at its preferred
        # height for the width (not its minimum), and a scroll bar shows when that is more
        for bar in (area.verticalScrollBar(), area.horizontalScrollBar()):
            if bar.isVisible():
                size = area.widget().size()
                cut.append(f"{name}: scrolls ({size.width()}x{size.height()} in "
                           f"{have.width()}x{have.height()})")
    # and no dock tab's name is cut short
    for tb in win.findChildren(QtWidgets.QTabBar):
        if not tb.isVisible() or tb.window() is not win:
            continue
        for i in range(tb.count()):
            text = tb.tabText(i)
            if tb.tabRect(i).width() < tb.tabSizeHint(i).width() - 1:
                cut.append(f"tab {text!r} elided")
    return cut


@pytest.mark.parametrize("size", [(1400, 900), (1024, 700)])
def test_every_panel_fits_its_dock(qtbot, tmp_path, size):
    from gui_support import drag_across
    from PySide6 import QtCore

    win = _first_start_window(qtbot, tmp_path, size)
    try:
        assert (win.width(), win.height()) == size
        assert _cut(win) == []
        # the view keeps a useful size, and the three labelled spheres are in it
        vp = win.viewport
        assert vp.width() >= 340 and vp.height() >= 450, (vp.width(), vp.height())
        assert covered(vp.image()).mean() > 0.05
        # in use: a point probed with a real click (probe mode by its key, P), the error
        # measured (Compare now, clicked) with its heatmap, then numbers marked STALE by a
        # camera drag; the probe's table and the Metrics panel still fit
        win.activateWindow()
        qtbot.waitUntil(win.isActiveWindow, timeout=3000)
        qtbot.keyClick(win, QtCore.Qt.Key.Key_P)
        assert win.probe.active
        c = vp.interactor.rect().center()
        at = QtCore.QPoint(c.x() + vp.width() // 30, c.y() - vp.height() // 25)
        qtbot.mouseClick(vp.interactor, QtCore.Qt.MouseButton.LeftButton, pos=at)
        res = win.probe.result
        assert res is not None and res.index == 1 and len(res.lights) == 1
        assert "Is ks (r.v)^n" in win.probe.text.text()
        qtbot.keyClick(win, QtCore.Qt.Key.Key_P)  # probe mode off: a drag turns the camera
        mp = win.metrics_panel
        win.docks["Metrics"].raise_()
        _settle(60)
        qtbot.mouseClick(mp.compare_button, QtCore.Qt.MouseButton.LeftButton)
        assert mp.comparison is not None and mp.error_map is not None
        _settle(100)
        assert mp.error_map.isVisible()
        assert _cut(win) == []
        drag_across(vp.interactor, 8)
        assert mp.error_text.text().startswith("STALE")
        assert _cut(win) == []
    finally:
        win.doc.mark_clean()
        win.close()


@pytest.mark.parametrize("size", [(1400, 900), (1024, 700)])
def test_the_view_labels_do_not_overlap(qtbot, tmp_path, size):
    """View > Object labels (L) on three_spheres: each label above its own sphere, inside
    the view, no two closer than a few pixels (at 1024x700 the spheres are ~80 px apart and
    "1: Gouraud" is wider than that)."""
    from PySide6 import QtCore
    from vislight_ui.view_marks import ROW_GAP

    win = _first_start_window(qtbot, tmp_path, size)
    try:
        win.activateWindow()
        qtbot.waitUntil(win.isActiveWindow, timeout=3000)
        qtbot.keyClick(win, QtCore.Qt.Key.Key_L)
        assert win.marks.labels_on
        img = win.viewport.image()
        boxes = win.marks.label_boxes
        names = [t.GetInput() for t in win.marks._labels]
        assert names == ["0: flat", "1: Gouraud", "2: Phong"] and None not in boxes
        h, w = img.shape[:2]
        for x, y, bw, bh in boxes:
            assert 0 <= x and x + bw <= w and 0 <= y and y + bh <= h
        for i, (x0, y0, w0, h0) in enumerate(boxes):
            for x1, y1, w1, h1 in boxes[i + 1:]:
                apart_x = x1 >= x0 + w0 + 4 or x0 >= x1 + w1 + 4
                apart_y = y1 >= y0 + h0 + ROW_GAP - 0.5 or y0 >= y1 + h1 + ROW_GAP - 0.5
                assert apart_x or apart_y, (names, boxes)
        # each label is centred over its own sphere, and above it
        ren = win.viewport.view.renderer
        for (x, y, bw, _bh), oa in zip(boxes, win.viewport.view.objects):
            b = oa.actor.GetBounds()
            ren.SetWorldPoint((b[0] + b[1]) / 2, b[3], (b[4] + b[5]) / 2, 1.0)
            ren.WorldToDisplay()
            sx, sy, _ = ren.GetDisplayPoint()
            assert abs(x + bw / 2 - sx) <= 2.0 and y >= sy
        # and the text is drawn there: white pixels inside each box (row 0 at the top)
        for x, y, bw, bh in boxes:
            patch = img[h - int(y + bh):h - int(y), int(x):int(x + bw)]
            assert (patch.min(axis=2) > 200).sum() > 20
    finally:
        win.doc.mark_clean()
        win.close()


def test_shrinking_and_growing_the_window_keeps_the_zoom(gui_window):
    from PySide6 import QtWidgets

    win = gui_window(path=SCENES_DIR / "default.toml", size=(1040, 500))
    before = covered(win.viewport.image()).sum()
    win.resize(700, 400)
    _settle()
    win.resize(1040, 500)
    _settle()
    QtWidgets.QApplication.processEvents()
    after = covered(win.viewport.image()).sum()
    assert after == pytest.approx(before, rel=0.03)


def test_the_shader_buttons_stay_in_sight_after_apply(gui_window, qtbot):
    from PySide6 import QtCore

    win = gui_window(size=(1040, 600), hide=("Probe",))
    win.docks["Shader"].raise_()
    _settle(60)
    ins = win.inspector
    ins.snippet.setPlainText("fragOutput0.rgb = vec3(1.0) - fragOutput0.rgb;")
    qtbot.mouseClick(ins.apply_button, QtCore.Qt.MouseButton.LeftButton)
    _settle(60)
    dock = win.docks["Shader"]
    for b in (ins.apply_button, ins.clear_button):
        top_left = b.mapTo(dock, QtCore.QPoint(0, 0))
        assert dock.rect().contains(top_left) and b.isVisible()
    assert np.mean(covered(win.viewport.image())) > 0.05
