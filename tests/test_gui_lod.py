"""Level of detail while dragging in the window: real mouse drags on the view and a slider."""

from __future__ import annotations

import time

import numpy as np
from vislight_ui.viewport import PREVIEW_RELEASE_MS

from vislight.lab.lod import TRIANGLE_BUDGET

BIG = {"window": {"size": [320, 240]},
       "objects": [{"shape": "sphere", "resolution": 700}]}  # 489,300 triangles


def _press_move(qtbot, widget, steps: int = 6, at=None):
    """Press the left button at ``at`` (the middle) of ``widget`` and move it (no release)."""
    from PySide6 import QtCore, QtGui, QtWidgets

    c = at or widget.rect().center()
    left, none = QtCore.Qt.MouseButton.LeftButton, QtCore.Qt.KeyboardModifier.NoModifier
    qtbot.mousePress(widget, left, none, c)
    for k in range(1, steps + 1):
        pos = QtCore.QPointF(c.x() + 6 * k, c.y() + 2 * k)
        ev = QtGui.QMouseEvent(QtCore.QEvent.Type.MouseMove, pos, widget.mapToGlobal(pos),
                               QtCore.Qt.MouseButton.NoButton, left, none)
        QtWidgets.QApplication.sendEvent(widget, ev)
        QtWidgets.QApplication.processEvents()
    return lambda: qtbot.mouseRelease(widget, left, none,
                                      QtCore.QPoint(c.x() + 6 * steps, c.y() + 2 * steps))


def _full_within(qtbot, vp, full: int) -> float:
    """Seconds from now (the release) until the full meshes are back in the view.

    The full frame drawn then comes on top (about a frame's time: the timer starts the
    render right after the swap); the test checks it is drawn.
    """
    t0 = time.perf_counter()
    frames = vp.render_count
    qtbot.waitUntil(lambda: vp.drawn_triangles == full and not vp.previewing, timeout=2000)
    assert vp.render_count > frames  # the full picture was drawn
    return vp.preview_stopped_at - t0


def test_a_camera_drag_above_the_budget_draws_the_preview_then_the_full_mesh(gui_window, qtbot):
    win = gui_window(BIG)
    vp = win.viewport
    win.render_all()
    full = vp.view.triangles
    assert full > TRIANGLE_BUDGET and vp.drawn_triangles == full
    cam = vp.view.renderer.GetActiveCamera()
    pose = cam.GetPosition()
    frames = vp.render_count
    release = _press_move(qtbot, vp.interactor)
    # during the drag: the coarse sphere, and the status bar says so
    assert vp.previewing
    assert vp.drawn_triangles <= TRIANGLE_BUDGET < full
    assert vp.render_count > frames  # frames were drawn while dragging
    assert cam.GetPosition() != pose  # the camera turned
    win._on_frame(vp.last_ms)
    assert win.frame_label.text().startswith("preview")
    assert f"{vp.drawn_triangles:,} triangles" in win.frame_label.text()
    release()
    waited = _full_within(qtbot, vp, full)
    assert waited < 0.3  # back to the full mesh within 0.3 s of the release
    assert PREVIEW_RELEASE_MS < 300
    assert "preview" not in win.frame_label.text()
    assert f"{full:,} triangles" in win.frame_label.text()


def test_a_slider_drag_above_the_budget_previews_too(gui_window, qtbot):
    win = gui_window(BIG)
    vp = win.viewport
    win.render_all()
    full = vp.view.triangles
    from PySide6 import QtWidgets

    slider = win.material_panel.shininess.slider
    opt = QtWidgets.QStyleOptionSlider()
    slider.initStyleOption(opt)
    handle = slider.style().subControlRect(
        QtWidgets.QStyle.ComplexControl.CC_Slider, opt,
        QtWidgets.QStyle.SubControl.SC_SliderHandle, slider).center()
    before = win.doc.scene.objects[0].material.shininess
    release = _press_move(qtbot, slider, steps=4, at=handle)
    assert vp.previewing and vp.drawn_triangles <= TRIANGLE_BUDGET
    release()
    assert win.doc.scene.objects[0].material.shininess != before  # the drag edited it
    assert _full_within(qtbot, vp, full) < 0.3


def test_below_the_budget_a_drag_changes_nothing(gui_window, qtbot):
    win = gui_window()
    vp = win.viewport
    win.render_all()
    full = vp.view.triangles
    assert full <= TRIANGLE_BUDGET
    release = _press_move(qtbot, vp.interactor)
    assert not vp.previewing and vp.drawn_triangles == full
    release()
    qtbot.wait(PREVIEW_RELEASE_MS + 50)
    assert not vp.previewing and vp.drawn_triangles == full
    assert "preview" not in win.frame_label.text()


def test_a_mesh_file_is_previewed_by_its_decimated_copy(gui_window, qtbot, tmp_path,
                                                         monkeypatch):
    import pyvista as pv
    from vislight_ui.viewport import QtViewport

    from vislight.core.geometry import sphere

    mesh = sphere(0.5, 180)  # 32,040 triangles, written as a mesh file
    faces = np.hstack([np.full((mesh.n_faces, 1), 3), mesh.faces]).ravel()
    pv.PolyData(mesh.points, faces).save(tmp_path / "ball.ply")
    monkeypatch.setattr(QtViewport, "preview_budget", 8000)
    win = gui_window({"window": {"size": [320, 240]},
                      "objects": [{"shape": "mesh", "path": str(tmp_path / "ball.ply")}]})
    vp = win.viewport
    win.render_all()
    full = vp.view.triangles
    assert full > 8000
    qtbot.waitUntil(lambda: 0 in vp.lod.previews, timeout=20000)  # built in a thread
    release = _press_move(qtbot, vp.interactor)
    assert vp.previewing
    assert 6000 <= vp.drawn_triangles <= 9000  # the decimated copy, about the budget
    release()
    assert _full_within(qtbot, vp, full) < 0.3
