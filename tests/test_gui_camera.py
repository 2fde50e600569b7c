"""The camera has one owner, the document: real drags and wheel turns in the view end in one
document change each, and saving, the recovery copy, the spot cones and the probe read it
from there."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
from gui_support import drag_across, wheel

from vislight.core.resources import SCENES_DIR
from vislight.scene import autosave, load_scene
from vislight.scene.document import same_view

pytestmark = pytest.mark.gui


def _pose(cam) -> tuple:
    return (*cam.GetPosition(), *cam.GetFocalPoint(), *cam.GetViewUp())


def _draws_the_document(doc, cam) -> bool:
    """Whether VTK's camera shows the document's (the view angle is the view's own)."""
    drawn = {"position": cam.GetPosition(), "focal_point": cam.GetFocalPoint(),
             "view_up": cam.GetViewUp(), "view_angle": doc.scene.camera.view_angle}
    return same_view(doc.get("camera"), drawn)


def _settle(ms: int = 200) -> None:
    from PySide6 import QtCore, QtWidgets

    deadline = QtCore.QDeadlineTimer(ms)
    while not deadline.hasExpired():
        QtWidgets.QApplication.processEvents(QtCore.QEventLoop.ProcessEventsFlag.AllEvents, 20)


def _changes(win) -> list:
    seen: list = []
    win.doc.changed.connect(seen.append)
    return seen


def test_a_drag_is_one_camera_change_out_of_the_undo_history_and_save_writes_it(
        gui_window, qtbot, tmp_path):
    from PySide6 import QtCore

    path = tmp_path / "default.toml"
    shutil.copy(SCENES_DIR / "default.toml", path)
    win = gui_window(path=path)
    vp = win.viewport
    cam = vp.view.renderer.GetActiveCamera()
    start = win.doc.get("camera")
    win.doc.set("objects.0.material.shininess", 45.0)  # one edit: one undo step
    seen = _changes(win)
    drag_across(vp.interactor, 70, 25)  # rotate with the left button
    assert seen == ["camera"]  # one change for the whole drag, not one per frame
    assert seen[0].camera
    assert not np.allclose(win.doc.scene.camera.position, start["position"])
    assert _draws_the_document(win.doc, cam)  # the document is what is drawn
    assert win.doc.dirty and win.windowTitle().startswith("default.toml *")
    # camera moves are not undo steps: Ctrl+Z takes back the shininess, the view stays
    rotated = win.doc.get("camera")
    qtbot.keyClick(win, QtCore.Qt.Key.Key_Z, QtCore.Qt.KeyboardModifier.ControlModifier)
    assert win.doc.scene.objects[0].material.shininess != 45.0
    assert win.doc.get("camera") == rotated and not win.doc.can_undo
    # a wheel notch over the view: one more change, closer to the focal point
    seen.clear()
    wheel(vp.interactor, 1)
    assert seen == ["camera"]
    d = np.linalg.norm(np.subtract(win.doc.scene.camera.position, rotated["position"]))
    assert d > 1e-3
    zoomed = win.doc.get("camera")
    # Ctrl+S: the file has the camera the user left (rotated, zoomed), the scene's angle
    qtbot.keyClick(win, QtCore.Qt.Key.Key_S, QtCore.Qt.KeyboardModifier.ControlModifier)
    assert not win.doc.dirty
    saved = load_scene(path).camera
    assert saved.position == pytest.approx(zoomed["position"])
    assert saved.view_up == pytest.approx(zoomed["view_up"])
    assert saved.view_angle == start["view_angle"]


def test_a_click_and_a_document_camera_make_no_echo(gui_window, qtbot):
    """No feedback loop: the document's camera applied to VTK fires nothing back, and a
    press and release without a move (or VTK's unit view-up) is no change."""
    from PySide6 import QtCore

    win = gui_window()
    vp = win.viewport
    cam = vp.view.renderer.GetActiveCamera()
    seen = _changes(win)
    # a camera set on the document (a file's, a script's): drawn, one change, no echo
    assert win.doc.set_camera({"position": [0.4, 1.0, 2.2], "view_up": [0.0, 3.0, 0.0]})
    _settle()
    assert seen == ["camera"]
    assert cam.GetPosition() == pytest.approx((0.4, 1.0, 2.2))
    # a click (press, release, no move) runs the style's Start/EndInteraction: no change,
    # although VTK keeps the view-up as a unit vector ([0, 1, 0], not [0, 3, 0])
    left = QtCore.Qt.MouseButton.LeftButton
    qtbot.mouseClick(vp.interactor, left, pos=vp.interactor.rect().center())
    _settle()
    assert seen == ["camera"]
    assert win.doc.scene.camera.view_up == [0.0, 3.0, 0.0]


def test_resizing_the_window_leaves_the_stored_camera(gui_window):
    """Shrink then grow: the view widens its drawn angle to fit, the document's camera (and
    its view angle) is untouched, and a later drag stores the scene's angle, not the
    widened one."""
    win = gui_window(path=SCENES_DIR / "default.toml", size=(1040, 500))
    vp = win.viewport
    cam = vp.view.renderer.GetActiveCamera()
    before = win.doc.get("camera")
    seen = _changes(win)
    win.resize(640, 420)
    _settle(400)
    assert cam.GetViewAngle() > before["view_angle"] + 1.0  # narrower: widened to fit
    win.resize(1040, 500)
    _settle(400)
    assert seen == [] and win.doc.get("camera") == before and not win.doc.dirty
    assert _draws_the_document(win.doc, cam)
    win.resize(640, 420)
    _settle(400)
    drag_across(vp.interactor, 50)
    assert seen == ["camera"]
    assert win.doc.scene.camera.view_angle == before["view_angle"]
    assert cam.GetViewAngle() > before["view_angle"] + 1.0


def test_the_recovery_copy_keeps_the_rotated_camera(gui_window, tmp_path):
    path = tmp_path / "mine.toml"
    shutil.copy(SCENES_DIR / "default.toml", path)
    win = gui_window(path=path)
    drag_across(win.viewport.interactor, 80, -30)
    rotated = win.doc.get("camera")
    assert win.doc.dirty  # a camera move is unsaved work: the file's [camera] differs
    assert win.keep_unsaved() is not None  # what the minute timer and the exit do
    win.ask_on_close = False
    win.close()
    again = gui_window(path=path)
    assert again.doc.get("camera") != rotated  # the file still has its own camera
    assert again.offer_recovery(ask=lambda rec: True)
    assert again.doc.get("camera") == rotated
    cam = again.viewport.view.renderer.GetActiveCamera()
    assert _draws_the_document(again.doc, cam)
    assert autosave.pending() == []


def test_the_spot_cone_reaches_the_new_focal_point_after_a_pan(gui_window):
    from PySide6 import QtCore

    win = gui_window(path=SCENES_DIR / "spotlight.toml", size=(1040, 500))
    cones = win.light_handles.cones
    assert len(cones) == 2
    light = np.asarray(win.doc.scene.lights[0].position, float)

    def expected_height() -> float:
        focal = np.asarray(win.doc.scene.camera.focal_point, float)
        return float(np.clip(np.linalg.norm(light - focal), 0.3, 3.0))

    before = cones[0][0].GetHeight()
    assert before == pytest.approx(expected_height())
    seen = _changes(win)
    # the middle button pans: the focal point moves with the view
    drag_across(win.viewport.interactor, 0, 120, button=QtCore.Qt.MouseButton.MiddleButton)
    assert seen == ["camera"]
    focal = np.asarray(win.doc.scene.camera.focal_point, float)
    assert np.linalg.norm(focal) > 0.1  # it moved
    cam = win.viewport.view.renderer.GetActiveCamera()
    assert cam.GetFocalPoint() == pytest.approx(tuple(focal))
    assert cones[0][0].GetHeight() == pytest.approx(expected_height())
    assert abs(cones[0][0].GetHeight() - before) > 0.02


def test_reset_camera_and_split_panes_write_the_document(gui_window, qtbot):
    from PySide6 import QtCore

    win = gui_window(size=(1200, 400))
    home = win.doc.get("camera")
    seen = _changes(win)
    win.set_split_mode("flat | Gouraud | Phong")
    assert seen == []  # showing the panes changes no camera: they start from the document
    drag_across(win.split.panes[2].interactor, -60)
    assert seen == ["camera"]
    pane_cam = win.split.camera
    assert _draws_the_document(win.doc, pane_cam)
    # back to one view: it shows where the panes left the camera
    win.set_split_mode("single")
    main_cam = win.viewport.view.renderer.GetActiveCamera()
    assert _draws_the_document(win.doc, main_cam)
    # View > Reset camera (R): one change, back to the file's camera, drawn
    seen.clear()
    win.activateWindow()
    qtbot.keyClick(win, QtCore.Qt.Key.Key_R)
    assert seen == ["camera"]
    assert win.doc.get("camera") == home
    assert main_cam.GetPosition() == pytest.approx(tuple(home["position"]))


def test_the_probe_follows_the_camera_at_the_same_point(gui_window):
    """After the camera moves (a real middle-button pan while probing) the probed point
    stays the same surface point, seen from the document's new eye: v points at it."""
    from PySide6 import QtCore

    win = gui_window()
    vp, probe = win.viewport, win.probe
    w, h = vp.interactor.ren_win.GetSize()
    probe.set_active(True)
    first = probe.pick(int(w * 0.55), int(h * 0.55))
    assert first is not None
    point = first.point.copy()
    seen = _changes(win)
    drag_across(vp.interactor, 50, 30, button=QtCore.Qt.MouseButton.MiddleButton)
    assert seen == ["camera"]
    res = probe.result
    assert res is not None and res is not first and res.point == pytest.approx(point)
    eye = np.asarray(win.doc.scene.camera.position, float)
    want = (eye - point) / np.linalg.norm(eye - point)
    assert res.v == pytest.approx(want, abs=1e-9)
    assert not np.allclose(res.v, first.v, atol=1e-3)
    assert len(probe._arrows) == 4  # still drawn, at the same point
    assert probe._arrows[0].GetPosition() == pytest.approx(tuple(point))
    # probe mode off: the arrows go, the numbers keep following the camera
    probe.set_active(False)
    drag_across(vp.interactor, -40)
    assert probe._arrows == [] and probe.result.point == pytest.approx(point)
    eye = np.asarray(win.doc.scene.camera.position, float)
    assert probe.result.v == pytest.approx((eye - point) / np.linalg.norm(eye - point))
