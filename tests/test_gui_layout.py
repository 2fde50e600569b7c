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


def _eight_lights_scene(tmp_path):
    """three_spheres with 8 lights, each kind, as a learner who pressed Add seven times."""
    import tomllib

    data = tomllib.loads((SCENES_DIR / "three_spheres.toml").read_text())
    data.pop("light", None)
    kinds = [{"type": "point", "position": [2.0, 2.0, 3.0]},
             {"type": "directional", "direction": [1.0, -2.0, -3.0]},
             {"type": "spot", "position": [0.0, 3.0, 2.0], "direction": [0.0, -1.0, -0.6],
              "spot_cutoff": 25.0}]
    data["lights"] = [dict(kinds[i % 3], diffuse=[0.2, 0.2, 0.2], specular=[0.2, 0.2, 0.2])
                      for i in range(8)]
    import tomli_w

    path = tmp_path / "eight_lights.toml"
    path.write_text(tomli_w.dumps(data))
    return path


def _window_in(qtbot, tmp_path, size, lang, scene):
    from PySide6 import QtCore, QtWidgets
    from vislight_ui import translation
    from vislight_ui.app import make_window

    translation.install(QtWidgets.QApplication.instance(), lang)
    settings = QtCore.QSettings(str(tmp_path / f"{lang}{size[0]}.ini"),
                                QtCore.QSettings.Format.IniFormat)
    win = make_window(str(scene), size, settings)
    qtbot.addWidget(win, before_close_func=lambda w: setattr(w, "ask_on_close", False))
    win.show()
    qtbot.waitExposed(win)
    _settle()
    return win


@pytest.mark.parametrize("lang", ["en", "hr"])
@pytest.mark.parametrize("size", [(1400, 900), (1024, 700)])
def test_eight_lights_fit_in_both_languages(qtbot, tmp_path, size, lang):
    """The Light panel with 8 lights (its list, every field of a spot) in English and
    Croatian: nothing scrolls sideways, nothing is cut, the view keeps its size."""
    from PySide6 import QtWidgets
    from vislight_ui import translation

    win = _window_in(qtbot, tmp_path, size, lang, _eight_lights_scene(tmp_path))
    try:
        assert len(win.doc.scene.lights) == 8
        for j in (0, 1, 2):  # a point, a directional and a spot light selected in turn
            win.light_panel.list.setCurrentRow(j)
            _settle(60)
            assert _cut(win) == [], (j, lang)
        vp = win.viewport
        assert vp.width() >= 340 and vp.height() >= 450, (vp.width(), vp.height())
    finally:
        win.doc.mark_clean()
        win.close()
        translation.install(QtWidgets.QApplication.instance(), "en")


def _lesson_cut(win) -> list[str]:
    """What of the open lesson a learner cannot see without scrolling."""
    from PySide6 import QtCore

    panel, dock = win.lessons, win.lessons_dock
    area = dock.widget()
    view = area.viewport().rect()
    out = []
    for w in [panel.reset_button, panel.progress, *panel.task_labels]:
        if not w.isVisible():
            continue
        top = w.mapTo(area.viewport(), QtCore.QPoint(0, 0))
        r = QtCore.QRect(top, w.size())
        if not view.contains(r):
            out.append(f"lesson {panel.lesson.number}: {type(w).__name__} "
                       f"{w.text()[:40]!r} at y {r.top()}-{r.bottom()} of {view.height()}")
    if area.horizontalScrollBar().isVisible():
        out.append(f"lesson {panel.lesson.number}: scrolls sideways")
    return out


@pytest.mark.slow
@pytest.mark.parametrize("lang", ["en", "hr"])
@pytest.mark.parametrize("size", [(1400, 900), (1024, 700)])
def test_every_lesson_fits_with_the_view_in_sight(qtbot, tmp_path, size, lang):
    """Each lesson open in turn: its tasks and the solved / reset line are in sight, and
    the 3D view keeps the size the docs promise (>= 340x450)."""
    from PySide6 import QtWidgets
    from vislight_ui import translation

    from vislight.lessons import load_lessons

    win = _window_in(qtbot, tmp_path, size, lang, SCENES_DIR / "three_spheres.toml")
    win.ask_unsaved = lambda text: "discard"
    try:
        cut = []
        for n in range(1, len(load_lessons()) + 1):
            assert win.show_lessons(n)
            _settle(150)
            cut += _lesson_cut(win)
            vp = win.viewport
            if vp.width() < 340 or vp.height() < 450:
                cut.append(f"lesson {n}: the view is {vp.width()}x{vp.height()}")
        assert cut == [], cut
    finally:
        win.doc.mark_clean()
        win.close()
        translation.install(QtWidgets.QApplication.instance(), "en")


def test_resizing_lays_the_docks_out_again(qtbot, tmp_path):
    """1400x900 -> 1024x700 -> 1400x900 by resizing the window: compact and back, nothing
    cut at either size, the view kept at >= 340x450 at 1024x700."""
    win = _first_start_window(qtbot, tmp_path, (1400, 900))
    try:
        lobe = win.docks["Specular lobe"]
        assert win.tabifiedDockWidgets(lobe) == [win.docks["Vectors"]]
        assert not win.layout_.compact
        win.resize(1024, 700)
        _settle(400)
        assert win.layout_.compact and win.docks["Metrics"] in win.tabifiedDockWidgets(lobe)
        vp = win.viewport
        assert vp.width() >= 340 and vp.height() >= 450, (vp.width(), vp.height())
        assert _cut(win) == []
        win.resize(1400, 900)
        _settle(400)
        assert not win.layout_.compact and win.tabifiedDockWidgets(lobe) == [win.docks["Vectors"]]
        assert lobe.windowTitle() == "Specular lobe" and lobe.isVisible()
        assert _cut(win) == []
    finally:
        win.doc.mark_clean()
        win.close()


def test_a_remembered_layout_that_squeezes_the_view_is_corrected(qtbot, tmp_path):
    """A layout saved on a wide screen (the right column dragged to 800 px) reopened in a
    1024 px window: the side columns give the view back its 340 px."""
    from PySide6 import QtCore
    from vislight_ui.app import make_window

    ini = tmp_path / "wide.ini"
    settings = QtCore.QSettings(str(ini), QtCore.QSettings.Format.IniFormat)
    win = make_window(str(SCENES_DIR / "three_spheres.toml"), (1400, 900), settings)
    win.show()
    qtbot.waitExposed(win)
    _settle()
    win.resizeDocks([win.docks["Transform"]], [800], QtCore.Qt.Orientation.Horizontal)
    _settle(100)
    assert win.viewport.width() < 340  # the user made it so
    win.ask_on_close = False
    win.close()
    settings = QtCore.QSettings(str(ini), QtCore.QSettings.Format.IniFormat)
    again = make_window(str(SCENES_DIR / "three_spheres.toml"), (1024, 700), settings)
    qtbot.addWidget(again, before_close_func=lambda w: setattr(w, "ask_on_close", False))
    again.resize(1024, 700)
    again.show()
    qtbot.waitExposed(again)
    _settle(400)
    assert again.layout_._pending is None  # the remembered layout, corrected, not the default
    assert again.viewport.width() >= 340, again.viewport.width()
