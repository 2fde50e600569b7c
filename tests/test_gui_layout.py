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


@pytest.mark.parametrize("size", [(1400, 900), (1024, 700)])
def test_every_panel_fits_its_dock(qtbot, tmp_path, size):
    win = _first_start_window(qtbot, tmp_path, size)
    try:
        assert (win.width(), win.height()) == size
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
        # and no dock tab's name is cut short
        from PySide6 import QtWidgets

        for tb in win.findChildren(QtWidgets.QTabBar):
            if not tb.isVisible() or tb.window() is not win:
                continue
            for i in range(tb.count()):
                text = tb.tabText(i)
                if tb.tabRect(i).width() < tb.tabSizeHint(i).width() - 1:
                    cut.append(f"tab {text!r} elided")
        assert cut == []
        # the view keeps a useful size, and the three labelled spheres are in it
        vp = win.viewport
        assert vp.width() >= 340 and vp.height() >= 450, (vp.width(), vp.height())
        assert covered(vp.image()).mean() > 0.05
    finally:
        win.doc.dirty = False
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
