"""Level of detail while dragging in the window: real mouse drags on the view and a slider.

Which level is drawn follows the measured frame times (``vp.frame_times``): the tests feed
the full frame's time so the choice is known (on this machine's llvmpipe a real full frame
of these scenes is slower than the target anyway), and check the level drawn against the
rule worked out by hand.
"""

from __future__ import annotations

import time

import numpy as np
import pytest
from vislight_ui.viewport import PREVIEW_RELEASE_MS

from vislight.lab.lod import FRAME_TARGET_S, HEADROOM, RENDER_SHARE, TRIANGLE_BUDGET

BIG = {"window": {"size": [320, 240]},
       "objects": [{"shape": "sphere", "resolution": 700}]}  # 489,300 triangles


def _slow(vp, ms: float) -> None:
    """Make the view's measured full frame ``ms`` milliseconds (five frames of it)."""
    vp.frame_times.clear()
    for _ in range(5):
        vp.frame_times.add(vp.view.triangles, ms)


def _big_window(gui_window, ms: float = 1000.0):
    """The 489,300-triangle sphere in a window, its full frame measured at ``ms``.

    Returns (window, viewport, the full mesh's triangles).
    """
    win = gui_window(BIG)
    vp = win.viewport
    win.render_all()
    full = vp.view.triangles
    _slow(vp, ms)
    return win, vp, full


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


def _release_to_full(qtbot, vp, release, full: int) -> float:
    """Release; check that the first frame drawn after it has the full meshes.

    Returns the seconds from the release to the end of that frame.
    """
    seen = []

    def on_frame(_ms):
        seen.append(vp.drawn_triangles)

    vp.rendered.connect(on_frame)
    t0 = time.perf_counter()
    try:
        release()
        qtbot.waitUntil(lambda: bool(seen), timeout=5000)
    finally:
        vp.rendered.disconnect(on_frame)
    assert seen[0] == full  # the very first frame after the release: the full mesh
    assert not vp.previewing and vp.drawn_triangles == full
    return time.perf_counter() - t0


def test_a_camera_drag_above_the_budget_draws_the_preview_then_the_full_mesh(gui_window, qtbot):
    win, vp, full = _big_window(gui_window)
    assert full > TRIANGLE_BUDGET and vp.drawn_triangles == full
    builds, programs = vp.view.builds.builds, vp.view.builds.programs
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
    _release_to_full(qtbot, vp, release, full)
    assert "preview" not in win.frame_label.text()
    # the preview's mapper drew with the programs VTK had: nothing compiled
    assert (vp.view.builds.builds, vp.view.builds.programs) == (builds, programs)
    assert f"{full:,} triangles" in win.frame_label.text()


def test_a_slider_drag_above_the_budget_previews_too(gui_window, qtbot):
    win, vp, full = _big_window(gui_window)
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
    _release_to_full(qtbot, vp, release, full)
    assert win.doc.scene.objects[0].material.shininess != before  # the drag edited it


def test_a_full_frame_within_the_target_draws_no_preview(gui_window, qtbot):
    win, vp, full = _big_window(gui_window, 0.5 * 1e3 * FRAME_TARGET_S)  # fast enough
    release = _press_move(qtbot, vp.interactor, steps=0)
    assert not vp.previewing and vp.drawn_triangles == full
    release()
    assert not vp.previewing and vp.drawn_triangles == full


def test_a_wheel_notch_keeps_the_preview_until_the_notches_stop(gui_window, qtbot):
    from gui_support import wheel

    win, vp, full = _big_window(gui_window)
    wheel(vp.interactor, 1)
    assert vp.previewing and vp.drawn_triangles < full  # a burst of notches stays coarse
    qtbot.waitUntil(lambda: not vp.previewing, timeout=PREVIEW_RELEASE_MS + 2000)
    assert vp.drawn_triangles == full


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


# -- a loaded mesh: a ladder of levels, sized by the measured frame time --------------------
#: sphere(0.5, 450) written as a mesh file: 202,050 triangles
MESH_SEGMENTS = 450
DIRECTIONAL = [{"type": "directional", "direction": [-0.5, -0.4, -1.0]}]


def _mesh_window(gui_window, qtbot, tmp_path, **scene):
    """A window on a 202k-triangle mesh file, its ladder built; (window, view, level sizes)."""
    import pyvista as pv

    from vislight.core.geometry import sphere

    mesh = sphere(0.5, MESH_SEGMENTS)
    faces = np.hstack([np.full((mesh.n_faces, 1), 3), mesh.faces]).ravel()
    pv.PolyData(mesh.points, faces).save(tmp_path / "ball.ply")
    win = gui_window({"window": {"size": [320, 240]}, **scene,
                      "objects": [{"shape": "mesh", "path": str(tmp_path / "ball.ply")}]})
    vp = win.viewport
    win.render_all()
    qtbot.waitUntil(lambda: bool(vp.lod.planned)
                    and vp.lod.ready_levels() == vp.lod.planned[0], timeout=60000)
    return win, vp, [poly.GetNumberOfCells() for poly in vp.lod.ladders[0]]


def test_a_loaded_mesh_drag_draws_the_level_its_measured_frame_time_sizes(gui_window, qtbot,
                                                                           tmp_path):
    win, vp, levels = _mesh_window(gui_window, qtbot, tmp_path)
    full = vp.view.triangles
    assert full > TRIANGLE_BUDGET
    # the ladder: about 1k, 4k, 16k and 64k triangles (64k <= half the mesh < 256k)
    assert len(levels) == 4
    for n, want in zip(levels, (1000, 4000, 16000, 64000)):
        assert 0.6 * want <= n <= 1.3 * want
    # the render budget: 90 % of a 1/15 s frame less the 15 % assumed outside the render
    target = 1e3 * FRAME_TARGET_S * (HEADROOM - (1.0 - RENDER_SHARE))  # 50 ms
    assert target == pytest.approx(50.0)
    # by hand: a 400 ms full frame is 400 / 202,050 ms a triangle, so ~13k triangles take
    # ~26 ms (meets) and ~52k ~103 ms (does not): level 2; at 1600 ms a frame level 2 takes
    # ~103 ms, level 1 (~3.3k) ~26 ms: level 1, coarser
    for ms, k in ((400.0, 2), (1600.0, 1)):
        assert levels[k] * ms / full <= target < levels[k + 1] * ms / full
        _slow(vp, ms)
        release = _press_move(qtbot, vp.interactor, steps=0)
        assert vp.previewing and vp.drawn_triangles == levels[k]
        _release_to_full(qtbot, vp, release, full)


def test_a_drag_whose_preview_frames_are_slow_goes_coarser(gui_window, qtbot, tmp_path):
    win, vp, levels = _mesh_window(gui_window, qtbot, tmp_path)
    full = vp.view.triangles
    _slow(vp, 400.0)
    release = _press_move(qtbot, vp.interactor, steps=0)
    assert vp.drawn_triangles == levels[2]
    for _ in range(5):  # its frames measured at 120 ms, not the ~26 predicted (a busy machine)
        vp.frame_times.add(levels[2], 120.0)
    # one real move: its frame is drawn at level 2, then the level is chosen again: the line
    # through (13k, 120 ms) and (202k, 400 ms) gives ~107 ms at level 1 and ~103 ms at
    # level 0, none meets: the coarsest
    release_too = _press_move(qtbot, vp.interactor, steps=1)
    assert vp.previewing and vp.drawn_triangles == levels[0]
    release_too()
    del release
    assert not vp.previewing and vp.drawn_triangles == full


def test_labels_light_handles_and_the_probe_work_while_a_preview_is_drawn(gui_window, qtbot,
                                                                         tmp_path):
    from vislight_ui.light_handles import handle_sphere

    win, vp, levels = _mesh_window(gui_window, qtbot, tmp_path, lights=DIRECTIONAL,
                                   camera={"position": [0.0, 0.0, 4.0]})
    win.labels_action.trigger()
    full = vp.view.triangles
    handle = win.light_handles.handles[0]
    w, h = vp.interactor.ren_win.GetSize()

    def marks():
        vp.render_now()
        return (list(win.marks.label_boxes), handle_sphere(vp.view), handle.spot,
                win.probe.pick(w // 2, h // 2, vp, arrows=False))

    labels, sphere, spot, probed = marks()
    assert labels[0] is not None and handle.visible and probed is not None
    _slow(vp, 1000.0)
    release = _press_move(qtbot, vp.interactor, steps=0)
    assert vp.previewing and vp.drawn_triangles in levels
    labels_p, sphere_p, spot_p, probed_p = marks()
    # the level keeps the mesh's bounding box: the label, the handle's sphere and the handle
    # stay where the full mesh puts them; the probe picks the full mesh, not the level
    assert labels_p == labels
    assert np.array_equal(sphere_p[0], sphere[0]) and sphere_p[1] == sphere[1]
    assert spot_p == pytest.approx(spot)
    assert np.array_equal(probed_p.point, probed.point)
    assert np.array_equal(probed_p.normal, probed.normal)
    # the camera turns: the handle follows it, the label is placed as for the full mesh
    release()
    release = _press_move(qtbot, vp.interactor, steps=12)
    assert vp.previewing and vp.drawn_triangles < full
    labels_p, sphere_p, spot_p, _ = marks()
    vp.lod.stop()  # the full mesh at the same camera
    labels_f, sphere_f, spot_f, _ = marks()
    # moved with the camera, where the full mesh puts them
    assert labels_p == labels_f and labels_p != labels
    assert sphere_p[1] == sphere_f[1]
    assert spot_p == pytest.approx(spot_f) and spot_p != pytest.approx(spot, abs=1.0)
    release()


def test_a_light_handle_drag_above_the_budget_previews_too(gui_window, qtbot):
    """Dragging a light's handle over a big scene draws the preview, as a camera drag does."""
    from gui_support import vtk_to_qt

    win, vp, full = _big_window(gui_window)
    handle = win.light_handle
    widget = vp.interactor
    at = vtk_to_qt(widget, *handle.spot)
    before = list(win.doc.scene.lights[0].position)
    release = _press_move(qtbot, widget, steps=4, at=at)
    assert handle.dragging and vp.previewing and vp.drawn_triangles <= TRIANGLE_BUDGET
    _release_to_full(qtbot, vp, release, full)
    assert list(win.doc.scene.lights[0].position) != before  # the drag moved the light
