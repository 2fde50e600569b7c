"""The GUI's tools: files, probe, shader snippets, split view, metrics, screenshot."""

from __future__ import annotations

import argparse

import numpy as np
import pytest
from gui_support import GUI_SCENE, answer_dialog, covered, without_handles

from vislight.core.lighting import LightingParams, shade
from vislight.rendering.shader import snippet_of
from vislight.scene import load_scene, scene_to_dict

pytestmark = pytest.mark.gui


def test_open_save_round_trip_and_a_bad_file_keeps_the_scene(gui_window, tmp_path):
    win = gui_window()
    win.material_panel.colors["ks"].channels.boxes[2].setValue(0.25)
    win.transform_panel.shear.boxes[0].setValue(0.5)
    out = tmp_path / "edited.toml"
    assert win.save_file(out)
    assert not win.doc.dirty and win.windowTitle().startswith("edited.toml")
    saved = load_scene(out)
    assert saved.objects[0].material.ks[2] == 0.25
    assert saved.objects[0].transform.shear == [0.5, 0.0, 0.0]
    cam = win.viewport.view.renderer.GetActiveCamera()
    assert saved.camera.position == pytest.approx(cam.GetPosition())
    # a broken file: a one-line error naming the field; the last good scene stays
    bad = tmp_path / "bad.toml"
    bad.write_text('[light]\nposition = [1, 2]\n')
    before = scene_to_dict(win.doc.scene)
    assert not win.open_file(bad)
    assert "bad.toml" in win.last_error and "[light].position" in win.last_error
    assert scene_to_dict(win.doc.scene) == before
    # a valid file whose mesh is missing: the view cannot draw it -> back to the last good
    nomesh = tmp_path / "nomesh.toml"
    nomesh.write_text('[[objects]]\nshape = "mesh"\npath = "missing.stl"\n')
    assert not win.open_file(nomesh)
    assert scene_to_dict(win.doc.scene) == before
    # reopen what was saved: the same scene, and it is in the recent files
    win.doc.set("objects.0.radius", 0.2)
    answer_dialog("Discard")  # unsaved edits: asked first
    assert win.open_file(out)
    assert scene_to_dict(win.doc.scene) == scene_to_dict(saved)
    assert win.recent_files()[0] == str(out.resolve())
    # opening is one undo step: Undo brings back the discarded edit, unsaved, with its file
    assert win.doc.can_undo
    win.undo_action.trigger()
    assert win.doc.get("objects.0.radius") == 0.2 and win.doc.dirty
    assert win.windowTitle().startswith(f"{out.name} *")
    win.redo_action.trigger()
    assert scene_to_dict(win.doc.scene) == scene_to_dict(saved) and not win.doc.dirty
    png = tmp_path / "view.png"
    win.export_view(png)
    from PIL import Image

    img = np.asarray(Image.open(png).convert("RGB"))
    assert img.shape == win.viewport.image().shape and covered(img).mean() > 0.05
    assert win.export_window(tmp_path / "window.png")
    shot = Image.open(tmp_path / "window.png")
    assert shot.size == (win.width(), win.height())
    win.lobe.export(tmp_path / "lobe.svg")
    assert "<svg" in (tmp_path / "lobe.svg").read_text()[:500]


@pytest.mark.parametrize("interpolation", ["fragment", "vertex", "flat"])
def test_probe_numbers_are_on_screen_and_per_fragment_the_equations(gui_window, qtbot,
                                                      interpolation):
    win = gui_window()
    probe, vp = win.probe, win.viewport
    if interpolation != "fragment":
        win.doc.set("shading.interpolation", interpolation)
        win.doc.set("objects.0.resolution", 12)
    assert probe.pick(5, 5) is None  # the background
    img = vp.image()
    h, w = img.shape[:2]
    # click a lit point up and right of the centre (VTK display coords: origin bottom left)
    x, y = int(w * 0.58), int(h * 0.6)
    res = probe.pick(x, y)
    assert res is not None and res.index == 0
    p = res.point
    pixel = img[h - 1 - y, x].astype(float)
    if interpolation != "fragment":
        # a coarse sphere: the numbers are the screen's (Gouraud: the vertices' colours
        # interpolated; flat: the face normal), not the analytic sphere's
        assert res.interpolation == interpolation
        assert np.abs(pixel - 255 * res.total).max() <= 6.0  # half a pixel along the gradient
        return
    assert np.linalg.norm(p) == pytest.approx(0.5, abs=2e-3)  # on the sphere
    # the normal of the sphere at p (analytic), to the interpolation's accuracy
    assert np.degrees(np.arccos(np.clip(res.normal @ (p / np.linalg.norm(p)), -1, 1))) < 0.5
    params = LightingParams.from_scene(win.doc.scene, 0)
    exact = shade((p / np.linalg.norm(p))[None], p[None], params)
    for k in ("ambient", "diffuse", "specular"):
        assert getattr(res, k) == pytest.approx(getattr(exact, k)[0], abs=4e-3), k
    # and the numbers are what is on screen at that pixel (the pick is at the pixel's
    # corner, the fragment at its centre: half a pixel along the highlight's gradient;
    # measured up to 5.5/255 in a 420 px view)
    assert np.abs(pixel - 255 * res.total).max() <= 6.0
    text = probe.text.text()
    assert "Id kd (n.l)" in text and "Is ks (r.v)^n" in text
    assert len(probe._arrows) == 4  # n, l, r, v drawn
    # a miss clears it
    assert probe.pick(2, 2) is None and probe._arrows == []
    # probe mode: a real click on the view probes there, and does not turn the camera
    from PySide6 import QtCore

    win.probe_action.trigger()
    assert probe.active
    cam = vp.view.renderer.GetActiveCamera()
    pose = cam.GetPosition()
    qtbot.mouseClick(vp.interactor, QtCore.Qt.MouseButton.LeftButton,
                     pos=vp.interactor.rect().center())
    assert probe.result is not None and probe.result.index == 0
    assert cam.GetPosition() == pytest.approx(pose)
    win.probe_action.trigger()
    assert not probe.active


def test_probe_in_split_view_probes_the_pane_clicked_with_screen_size_arrows(gui_window, qtbot):
    from PySide6 import QtCore
    from vislight_ui.light_handles import to_display
    from vislight_ui.probe import ARROW_PX

    win = gui_window(size=(1300, 500))
    win.set_split_mode("lecture | corrected")
    probe, panes = win.probe, win.split.panes
    win.render_all()
    win.probe_action.trigger()
    for pane, interpolation, model in ((panes[0], "vertex", "lecture"),
                                       (panes[1], "fragment", "phong")):
        widget = pane.interactor
        pose = pane.view.renderer.GetActiveCamera().GetPosition()
        at = widget.rect().center() + QtCore.QPoint(widget.width() // 12, -widget.height() // 12)
        img = pane.image()  # before the arrows cover the point
        qtbot.mouseClick(widget, QtCore.Qt.MouseButton.LeftButton, pos=at)
        res = probe.result
        assert res is not None and res.index == 0
        # that pane's method was evaluated, and the numbers are that pane's pixel
        assert res.interpolation == interpolation
        assert pane.view.scene.objects[0].shading.model == model
        assert pane.pane_title in probe.text.text()
        assert np.abs(img[at.y(), at.x()].astype(float) - 255 * res.total).max() <= 8.0
        assert probe._arrow_view is pane and len(probe._arrows) == 4
        assert pane.view.renderer.GetActiveCamera().GetPosition() == pytest.approx(pose)
    # the arrows are ARROW_PX long on screen, also zoomed out
    ren = panes[1].view.renderer
    cam = ren.GetActiveCamera()
    for dolly in (1.0, 0.4):
        cam.Dolly(dolly)
        win.render_all()
        size = probe._arrows[0].GetScale()[0]
        p = res.point
        tip = p + size * np.asarray(cam.GetViewUp())  # an arrow across the screen
        x0, y0, _ = to_display(ren, p)
        x1, y1, _ = to_display(ren, tip)
        assert np.hypot(x1 - x0, y1 - y0) == pytest.approx(ARROW_PX, abs=1.5)
    # probe mode off: the arrows go
    win.probe_action.trigger()
    assert probe._arrows == []
    assert not any(k.startswith("probe-") for k in win.split.panes[1].interactor.actors)
    win.set_split_mode("single")
    assert probe.viewports == [win.viewport]


def test_a_broken_snippet_keeps_the_last_good_shader(gui_window):
    win = gui_window()
    ins, vp = win.inspector, win.viewport
    base = vp.image()
    assert ins.apply_snippet("fragOutput0.rgb = vec3(1.0) - fragOutput0.rgb;")
    inverted = vp.image()
    mask = without_handles(win, covered(base), False)  # the handle is not the shader's
    assert np.abs(inverted[mask].astype(int) - (255 - base[mask].astype(int))).max() <= 2
    assert "fragOutput0" in vp.view.builds.last_fragment and "user snippet" in \
        vp.view.builds.last_fragment
    assert "user snippet" in ins.vtk_fragment.toPlainText()  # the assembled source tab
    assert "main()" in ins.vtk_vertex.toPlainText()
    broken = "fragOutput0.rgb = vec3(0.0);\nvec3 oops = undefined_thing * 2.0;"
    assert not ins.apply_snippet(broken)
    line, msg = ins.last_error
    assert line == 2 and "undefined_thing" in msg
    assert "line 2" in ins.status.text()
    after = vp.image()
    assert np.abs(after.astype(int) - inverted.astype(int)).max() <= 1
    # a rebuild (another object: new actors) keeps the good snippet on every actor, and
    # the camera where the user left it (stepped back along its view to show the new
    # object: the same focal point and direction)
    cam = vp.view.renderer.GetActiveCamera()
    cam.Azimuth(10.0)
    win.store_camera(vp)  # as the end of a drag does
    focal, way = cam.GetFocalPoint(), cam.GetDirectionOfProjection()
    win.scene_panel.add_button.click()
    assert cam.GetFocalPoint() == pytest.approx(focal)
    assert cam.GetDirectionOfProjection() == pytest.approx(way)
    assert len(vp.view.objects) == 2
    vp.render_now()
    good = "fragOutput0.rgb = vec3(1.0) - fragOutput0.rgb;"
    assert all(snippet_of(oa.actor) == good for oa in vp.view.objects)
    win.undo_action.trigger()
    win._on_reset_camera_click()
    assert ins.apply_snippet("")
    assert np.abs(vp.image().astype(int) - base.astype(int)).max() <= 1
    assert "Our GLSL" in [ins.tabs.tabText(i) for i in range(ins.tabs.count())]
    assert "lighting.glsl" in ins.ours.toPlainText()


def _drag(qtbot, widget, dx: int) -> None:
    """A left-button mouse drag across ``widget``, as Qt delivers it."""
    from PySide6 import QtCore, QtGui, QtWidgets

    c = widget.rect().center()
    left, none = QtCore.Qt.MouseButton.LeftButton, QtCore.Qt.KeyboardModifier.NoModifier
    qtbot.mousePress(widget, left, none, c)
    for x in range(5, dx, 5):
        pos = QtCore.QPointF(c.x() + x, c.y())
        ev = QtGui.QMouseEvent(QtCore.QEvent.Type.MouseMove, pos, widget.mapToGlobal(pos),
                               QtCore.Qt.MouseButton.NoButton, left, none)
        QtWidgets.QApplication.sendEvent(widget, ev)
        QtWidgets.QApplication.processEvents()
    qtbot.mouseRelease(widget, left, none, QtCore.QPoint(c.x() + dx, c.y()))
    QtWidgets.QApplication.processEvents()


def test_split_view_cameras_stay_linked(gui_window, qtbot):
    win = gui_window(size=(1200, 400))
    win.set_split_mode("flat | Gouraud | Phong")
    split = win.split
    assert split is not None and len(split.panes) == 3
    win.render_all()
    cams = [p.view.renderer.GetActiveCamera() for p in split.panes]
    counts = [p.render_count for p in split.panes]
    start = list(win.doc.scene.camera.position)
    _drag(qtbot, split.panes[1].interactor, 60)  # rotate with the mouse in the middle pane
    assert all(p.render_count > n for p, n in zip(split.panes, counts))  # all redrawn
    positions = [np.asarray(c.GetPosition()) for c in cams]
    assert all(np.allclose(positions[0], q) for q in positions[1:])
    assert not np.allclose(positions[0], start)
    # the pane's drag went into the document, and the (hidden) main view follows it
    assert win.doc.scene.camera.position == pytest.approx(positions[0])
    main_cam = win.viewport.view.renderer.GetActiveCamera()
    assert main_cam.GetPosition() == pytest.approx(positions[0])
    imgs = [p.image() for p in split.panes]
    w = min(i.shape[1] for i in imgs)  # the panes may differ by a pixel
    imgs = [i[:, :w] for i in imgs]
    # the same silhouette, different shading: flat facets vs smooth
    m0, m2 = covered(imgs[0]), covered(imgs[2])
    assert (m0 ^ m2).mean() < 0.02
    inside = m0 & m2
    assert np.abs(imgs[0][inside].astype(int) - imgs[2][inside].astype(int)).mean() > 1.0
    # a model edit reaches every pane
    win.material_panel.colors["kd"].channels.boxes[1].setValue(0.9)
    assert all(p.view.scene.objects[0].material.kd[1] == 0.9 for p in split.panes)
    assert split.panes[0].view.scene.objects[0].shading.interpolation == "flat"
    # the other modes: two panes each, showing different pictures of a stretched sphere
    win.doc.set("objects.0.transform.scale", [1.0, 1.6, 1.0])
    for mode in ("lecture | corrected", "model | inverse-transpose"):
        win.set_split_mode(mode)
        a, b = (p.image() for p in win.split.panes)
        w = min(a.shape[1], b.shape[1])  # the panes may differ by a pixel
        a, b = a[:, :w], b[:, :w]
        assert len(win.split.panes) == 2
        assert np.abs(a.astype(int) - b.astype(int)).mean() > 1.0, mode
    win.set_split_mode("single")
    assert win.split is None


def test_metrics_show_frames_builds_warnings_and_the_reference_error(gui_window):
    scene = dict(GUI_SCENE, objects=[{"shape": "sphere", "resolution": 64}])
    win = gui_window(scene)
    mp = win.metrics_panel
    win.viewport.render_now()
    assert mp.frames and "triangles" in mp.numbers.text()
    assert f"{win.viewport.view.triangles:,}" in mp.numbers.text()
    assert mp.warnings.text() == "none"
    assert mp.compare_now()
    assert mp.comparison.error.mean < 2.0  # a fine sphere per fragment is close to exact
    assert mp.error_map.last is not None
    # the heatmap over the view: the picture changes; a camera move hides the stale map
    plain = win.viewport.image()
    mp.overlay_box.setChecked(True)
    heat = win.viewport.image()
    assert np.mean(np.any(heat != plain, axis=2)) > 0.2
    win.viewport.view.renderer.GetActiveCamera().Azimuth(5.0)
    assert not mp.overlay.visible
    win._on_reset_camera_click()  # View > Reset camera (R)
    assert np.abs(win.viewport.image().astype(int) - plain.astype(int)).max() <= 1
    mp.overlay_box.setChecked(False)
    # Gouraud at 8 segments with a sharp highlight: warned, and far from the reference
    win.doc.set("objects.0.resolution", 8)
    win.doc.set("shading.interpolation", "vertex")
    win.doc.set("objects.0.material.shininess", 200.0)
    assert "vertex interpolation" in mp.warnings.text()
    win.viewport.render_now()
    assert mp.compare_now()
    assert mp.comparison.error.mean > 2.0
    assert "the same: every object uses\n  the inverse transpose" in mp.error_text.text()


def test_screenshot_command_writes_the_window(qtbot, tmp_path):
    from PIL import Image
    from vislight_ui.app import run_app

    from vislight.core.resources import SCENES_DIR

    out = tmp_path / "shot.png"
    args = argparse.Namespace(scene=str(SCENES_DIR / "default.toml"), screenshot=str(out),
                              size="900x600")
    assert run_app(args) == 0
    img = np.asarray(Image.open(out).convert("RGB"))
    assert img.shape[:2] == (600, 900)
    # the lit sphere (red-orange) is in the picture, not a black or empty view
    r, g, b = (img[..., i].astype(int) for i in range(3))
    assert np.sum((r > 150) & (r > g + 60) & (g > b - 10)) > 2000


def _handle_pixels(img: np.ndarray, spot, radius: float) -> int:
    """Pixels drawn (not background) in a box around the handle at VTK display ``spot``."""
    from gui_support import covered

    h = img.shape[0]
    x, y, r = int(round(spot[0])), h - 1 - int(round(spot[1])), int(radius) + 6
    return int(covered(img[max(y - r, 0):y + r + 1, max(x - r, 0):x + r + 1]).sum())


def test_light_handle_stays_under_the_cursor_in_one_undo_step(gui_window):
    from gui_support import mouse_drag, vtk_to_qt
    from vislight_ui.light_handles import to_display

    # a light in view, up and right of the sphere
    win = gui_window({**GUI_SCENE, "light": {"position": [0.4, 0.3, 0.8]}})
    vp, handle = win.viewport, win.light_handle
    ren, widget = vp.view.renderer, vp.interactor
    before = vp.image()
    assert handle.visible and not handle.on_edge
    x0, y0, _ = to_display(ren, win.doc.scene.light.position)
    assert handle.spot == pytest.approx((x0, y0), abs=0.5)
    n_undo = len(win.doc._undo)
    cam = ren.GetActiveCamera()
    pose = cam.GetPosition()
    depth0 = float(np.dot(np.subtract(win.doc.scene.light.position, pose),
                          cam.GetDirectionOfProjection()))
    # a long drag right to left across the view, real mouse events
    start = vtk_to_qt(widget, x0, y0)
    w = widget.width()
    path = [start] + [vtk_to_qt(widget, x, y0 - 0.3 * (x0 - x))
                      for x in np.linspace(x0, 0.08 * w, 12)[1:]]
    misses = []

    def check(p):
        x, y, _ = to_display(ren, win.doc.scene.light.position)
        misses.append(np.hypot(x - p.x(), (widget.height() - 1 - y) - p.y()))

    mouse_drag(widget, path, check)
    assert max(misses) <= 2.0, misses  # under the cursor all the way
    assert cam.GetPosition() == pytest.approx(pose)  # the camera did not turn
    assert len(win.doc._undo) == n_undo + 1
    light = np.asarray(win.doc.scene.light.position)
    # moved in the plane through the light parallel to the screen: same depth, not far off
    depth = float(np.dot(light - pose, cam.GetDirectionOfProjection()))
    assert depth == pytest.approx(depth0, abs=1e-6)
    assert -0.6 < light[0] < -0.2 and abs(light[1]) < 0.5
    after = vp.image()
    # the lit side moved from the right half to the left half
    half = before.shape[1] // 2
    assert before[:, half:].mean() > before[:, :half].mean()
    assert after[:, :half].mean() > after[:, half:].mean()
    win.undo_action.trigger()
    assert win.doc.scene.light.position == [0.4, 0.3, 0.8]
    assert handle.spot == pytest.approx((x0, y0), abs=0.5)


def test_light_handle_is_reachable_and_a_fixed_size_on_screen(gui_window):
    from gui_support import mouse_drag, vtk_to_qt
    from vislight_ui.light_handles import HANDLE_RADIUS_PX

    from vislight.core.resources import SCENES_DIR

    win = gui_window(path=SCENES_DIR / "three_spheres.toml")
    vp, handle = win.viewport, win.light_handle
    ren, widget = vp.view.renderer, vp.interactor
    img = vp.image()
    # the light (1, 2, 4) is behind the camera (z = 3.2): the handle waits at the edge
    assert handle.visible and handle.on_edge
    h, w = img.shape[:2]
    x, y = handle.spot
    assert 0 < x < w and 0 < y < h
    area = _handle_pixels(img, handle.spot, HANDLE_RADIUS_PX)
    assert area > 0.5 * np.pi * HANDLE_RADIUS_PX ** 2
    # zoomed far out, the handle keeps its size in pixels
    cam = ren.GetActiveCamera()
    cam.Dolly(0.15)
    far = vp.image()
    assert not handle.on_edge  # the camera moved back past the light: it is in view
    assert abs(_handle_pixels(far, handle.spot, HANDLE_RADIUS_PX) - area) <= 0.2 * area
    cam.Dolly(1 / 0.15)
    vp.render_now()
    # grabbed at the edge, it comes into view under the cursor (at the focal plane's depth)
    target = (0.6 * w, 0.7 * h)
    mouse_drag(widget, [vtk_to_qt(widget, x, y), vtk_to_qt(widget, *target)])
    assert not handle.on_edge
    assert handle.spot == pytest.approx(target, abs=2.0)
    light = np.asarray(win.doc.scene.lights[0].position)
    assert 0.0 < light[1] < 2.0 and abs(light[2]) < 0.5


def test_the_layout_is_remembered(gui_window, tmp_path):
    from PySide6 import QtCore

    win = gui_window()
    win.docks["Metrics"].raise_()
    win.docks["Normals"].hide()
    win.close()
    settings = QtCore.QSettings(str(tmp_path / "settings.ini"), QtCore.QSettings.Format.IniFormat)
    assert settings.value("state") is not None
    again = gui_window()
    assert again.layout_._pending is None  # the saved layout was used, not the default one
    assert again.docks["Normals"].isHidden()


def test_auto_resolution_is_rechosen_when_the_edits_pause(gui_window, qtbot):
    """An edit that changes what "auto" needs re-chooses it after a pause, and the Scene
    panel shows the new choice."""
    scene = {"window": {"size": [320, 240]}, "shading": {"interpolation": "vertex"},
             "objects": [{"resolution": "auto", "material": {"shininess": 5.0}}]}
    win = gui_window(scene)
    before = win.viewport.view.objects[0].resolution
    assert f"chose {before}" in win.scene_panel.chosen.text()
    with qtbot.waitSignal(win.viewport.auto_changed, timeout=10_000):
        win.doc.set("objects.0.material.shininess", 300.0)
    after = win.viewport.view.objects[0].resolution
    assert after != before and f"chose {after}" in win.scene_panel.chosen.text()


def _naive_stretched_sphere() -> dict:
    """A sphere scaled (1, 1, 3), its normals by the naive model matrix."""
    return dict(GUI_SCENE, shading={"normal_matrix": "model"},
                camera={"position": [2.6, 0.0, 0.0], "view_up": [0.0, 0.0, 1.0]},
                light={"position": [1.5, -2.0, 2.5]},
                objects=[{"shape": "sphere", "resolution": 64, "radius": 0.3,
                          "transform": {"scale": [1.0, 1.0, 3.0]}}])


def test_the_reference_panel_shows_both_errors_marks_stale_and_runs_live(gui_window, qtbot):
    """A sphere scaled (1, 1, 3) lit with the naive model matrix: against the exact surface
    lit the same way it is close; against the correct (inverse-transpose) lighting it is
    far off."""
    from PySide6 import QtCore

    scene = _naive_stretched_sphere()
    win = gui_window(scene, size=(1040, 500))
    mp = win.metrics_panel
    win.docks["Metrics"].raise_()
    assert mp.compare_now()
    same, correct = mp.comparison.error, mp.correct_comparison.error
    assert same.mean < 2.0 and correct.mean > 4.0 * max(same.mean, 0.5), (same, correct)
    text = mp.error_text.text()
    assert "lit the same way" in text and "inverse-transpose" in text and "STALE" not in text
    # the user turns the camera (a real drag): the document's camera changes once, and
    # the numbers are marked stale
    changes = []
    win.doc.changed.connect(changes.append)
    _drag(qtbot, win.viewport.interactor, 40)
    left = QtCore.Qt.MouseButton.LeftButton
    assert changes == ["camera"]
    assert mp.stale and mp.error_text.text().startswith("STALE")
    # live at this view size (over the live limit): measured at a reduced size
    w, h = win.viewport.view.plotter.ren_win.GetSize()
    assert w * h > 320 * 240
    mp.comparison = None
    qtbot.mouseClick(mp.live, left, pos=QtCore.QPoint(6, mp.live.height() // 2))
    qtbot.waitUntil(lambda: mp.comparison is not None, timeout=10_000)
    assert "size)" in mp.error_text.text() and not mp.stale


def test_in_the_matrix_split_each_pane_draws_its_own_normals(gui_window):
    scene = dict(GUI_SCENE, arrows={"show": True, "which": "model", "density": 12.0},
                 objects=[{"shape": "sphere", "resolution": 24,
                           "transform": {"scale": [1.0, 1.8, 1.0]}}])
    win = gui_window(scene, size=(1200, 400))
    win.set_split_mode("model | inverse-transpose")
    panes = win.split.panes
    assert [p.view.scene.arrows.which for p in panes] == ["model", "inverse-transpose"]
    from vislight.rendering.arrows import NormalArrows

    for p, mode in zip(panes, ("model", "inverse-transpose")):
        p.image()
        arrows = NormalArrows.of(p.view)
        assert arrows.modes() == (mode,) and arrows.count > 10
    # "both" with colour by error: said to be off
    win.doc.set("arrows.which", "both")
    cb = win.normals_panel.color_by_error
    assert not cb.isEnabled() and "coloured by matrix" in cb.toolTip()
    assert [p.view.scene.arrows.which for p in win.split.panes] == ["both", "both"]


def test_compare_measures_the_lit_surface_only(gui_window):
    """Issue 25: the normals' arrows counted as rendering error (mean 5.51 vs 0.51)."""
    scene = dict(GUI_SCENE, objects=[{"shape": "sphere", "resolution": 64}])
    win = gui_window(scene)
    mp = win.metrics_panel
    assert mp.compare_now()
    plain = mp.comparison.error.mean, mp.comparison.error.pixels
    win.doc.set("arrows.show", True)
    win.doc.set("arrows.density", 4.0)
    win.viewport.render_now()
    assert win.arrows.count > 50
    shown = win.viewport.image()
    assert mp.compare_now()
    assert (mp.comparison.error.mean, mp.comparison.error.pixels) == pytest.approx(plain)
    assert np.abs(win.viewport.image().astype(int) - shown).max() <= 1, "the arrows come back"


def test_metrics_forget_another_scene_and_go_stale_with_the_picture(gui_window, qtbot, tmp_path):
    """Issue 25: New / Open / Load mesh kept the old numbers; a snippet left them fresh."""
    import pyvista as pv
    from PySide6 import QtCore

    scene = dict(GUI_SCENE, objects=[{"shape": "sphere", "resolution": 64}])
    win = gui_window(scene)
    win.ask_unsaved = lambda text: "discard"
    mp = win.metrics_panel
    win.docks["Metrics"].raise_()
    left = QtCore.Qt.MouseButton.LeftButton

    def measured():
        qtbot.mouseClick(mp.compare_button, left)
        assert mp.comparison is not None and not mp.stale
        assert "mean" in mp.error_text.text()
        qtbot.waitUntil(mp.error_map.isVisible, timeout=3000)

    measured()
    assert win.inspector.apply_snippet("fragOutput0.rgb = vec3(1.0) - fragOutput0.rgb;")
    win.viewport.render_now()
    assert mp.error_text.text().startswith("STALE: the shader snippet changed")
    assert win.inspector.apply_snippet("")
    win.viewport.render_now()
    assert not mp.stale and not mp.error_text.text().startswith("STALE")
    win.doc.set("objects.0.material.shininess", 50.0)
    assert mp.error_text.text().startswith("STALE: the scene changed")
    win.doc.undo()
    assert not mp.error_text.text().startswith("STALE")
    for replace in (lambda: win.new_scene(),
                    lambda: win.open_file(_default_scene_copy(tmp_path)),
                    lambda: _load_mesh(win, tmp_path, pv)):
        measured()
        assert replace()
        text = mp.error_text.text()
        assert mp.comparison is None and "mean" not in text and "STALE" not in text, text
        assert mp.error_map.isHidden() and mp.error_map.last is None


def _default_scene_copy(tmp_path):
    from vislight.core.resources import DEFAULT_SCENE

    path = tmp_path / "copy.toml"
    path.write_text(open(DEFAULT_SCENE).read())
    return path


def _load_mesh(win, tmp_path, pv):
    path = tmp_path / "ball.stl"
    pv.Icosphere(radius=0.45, nsub=3).save(path)
    return win.scene_panel.load_mesh(str(path))


def test_the_heatmap_shows_the_real_error_of_naive_normals_and_reads_out_a_pixel(gui_window,
                                                                                 qtbot):
    """Naive normals: the heatmap and the overlay show the error against the correct
    lighting (tens of 1/255), not the near-zero "lit the same way" one, unless the user
    picks that; hovering the heatmap and the view reads out the pixel under the mouse."""
    from PySide6 import QtCore

    scene = _naive_stretched_sphere()
    win = gui_window(scene, size=(1040, 500))
    mp = win.metrics_panel
    win.docks["Metrics"].raise_()
    assert mp.compare_now()
    assert mp.map_choice.isVisible() and mp.shown_map == "correct"
    shown = mp.error_map.last
    assert np.nanmax(shown) > 10 and shown is mp.maps["correct"]
    assert np.nanmax(mp.maps["same"]) < np.nanmax(shown) / 3  # the two really differ
    mp.map_choice.setCurrentIndex(0)  # the user's choice: lit the same way
    assert mp.shown_map == "same" and mp.error_map.last is mp.maps["same"]
    mp.map_choice.setCurrentIndex(1)
    # hover the heatmap at its brightest pixel: the read-out names it and its value
    err = mp.maps["correct"]
    row, col = np.unravel_index(np.nanargmax(err), err.shape)
    canvas = mp.error_map.canvas
    mp.error_map.canvas.draw()
    x, y = mp.error_map.ax.transData.transform((col, row))
    ratio = canvas.device_pixel_ratio
    pos = QtCore.QPoint(round(x / ratio), round((canvas.figure.bbox.height - y) / ratio))
    from PySide6 import QtGui, QtWidgets

    move = QtGui.QMouseEvent(QtCore.QEvent.Type.MouseMove, QtCore.QPointF(pos),
                             QtCore.QPointF(canvas.mapToGlobal(pos)), QtCore.Qt.MouseButton.NoButton,
                             QtCore.Qt.MouseButton.NoButton, QtCore.Qt.KeyboardModifier.NoModifier)
    QtWidgets.QApplication.sendEvent(canvas, move)  # what a mouse over the heatmap sends
    qtbot.waitUntil(lambda: "error" in mp.hover_text.text(), timeout=3000)
    import re

    m = re.match(r"pixel \((\d+), (\d+)\): error ([\d.]+)/255", mp.hover_text.text())
    assert m, mp.hover_text.text()
    c, r, got = int(m[1]), int(m[2]), float(m[3])
    # the pixel under the mouse, to the map's scale: the heatmap draws the view's
    # several hundred rows in about a hundred screen pixels
    per_px = err.shape[0] / (mp.error_map.ax.get_window_extent().height / ratio)
    assert abs(c - col) <= per_px + 1 and abs(r - row) <= per_px + 1, (c, r, col, row, per_px)
    assert abs(got - float(err[r, c])) <= 0.05  # and its value, as measured
    # and over the 3D view, with the overlay on: the pixel under the mouse
    mp.overlay_box.setChecked(True)
    assert mp.overlay is not None and mp.overlay.visible
    iren = win.viewport.interactor
    h = win.viewport.view.plotter.ren_win.GetSize()[1]
    mid_row, mid_col = err.shape[0] // 2, err.shape[1] // 2
    iren.SetEventInformation(mid_col, h - 1 - mid_row)
    iren.InvokeEvent("MouseMoveEvent")
    want = mp.pixel_text(mid_row, mid_col)
    assert want and mp.hover_text.text() == want
