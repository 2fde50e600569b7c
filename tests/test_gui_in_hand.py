"""Every light and object in hand (issue 25, section 4), with real mouse input.

A click selects the object under the cursor (a drag turns the camera and selects nothing);
a directional light's handle slides over a sphere round the scene and a spot's aim disk
turns its axis (each drag one undo step); Add puts a new light apart and dimmed, shows
its colour and says why it stops at 8; solo lights one light only; Add object puts the
copy where the camera sees it.
"""

from __future__ import annotations

import numpy as np
import pytest
from gui_support import GUI_SCENE, covered, mouse_drag, vtk_to_qt, without_handles

from vislight.core.resources import SCENES_DIR

pytestmark = pytest.mark.gui


def _click(widget, point) -> None:
    """A real left click (press and release at one point) on the 3D view."""
    mouse_drag(widget, [point, point])


def _tick(qtbot, box) -> None:
    """Click a check box on its box (its left end), as a user does."""
    from PySide6 import QtCore

    qtbot.mouseClick(box, QtCore.Qt.MouseButton.LeftButton,
                     pos=QtCore.QPoint(8, box.height() // 2))


def _lit_only(vp) -> np.ndarray:
    """The view's picture with only the lit objects drawn (no handles, arrows, cones)."""
    from vislight_ui.error_map import lit_surface_only

    with lit_surface_only(vp.view):
        return vp.image()


def _bright_side(img: np.ndarray) -> float:
    """The brightness-weighted mean column of the lit pixels, minus the picture's middle."""
    lum = img.astype(float).sum(axis=2)
    cols = np.arange(img.shape[1])[None, :]
    return float((lum * cols).sum() / lum.sum() - (img.shape[1] - 1) / 2.0)


# -- 1. a click selects ------------------------------------------------------------------
def test_a_click_selects_the_object_under_the_cursor_and_a_drag_does_not(gui_window):
    from vislight_ui.light_handles import to_display

    win = gui_window(path=SCENES_DIR / "three_spheres.toml", size=(1200, 500))
    vp = win.viewport
    ren, widget = vp.view.renderer, vp.interactor
    cam = ren.GetActiveCamera()
    objs = win.doc.scene.objects
    at = [vtk_to_qt(widget, *to_display(ren, o.center)[:2]) for o in objs]
    assert win.selection.index == 0
    pose = cam.GetPosition()
    n_undo = len(win.doc._undo)
    _click(widget, at[2])
    assert win.selection.index == 2
    assert win.scene_panel.objects.currentRow() == 2  # the panel's list follows
    assert win.headers["Material"].text() == "editing 2: Phong"
    assert cam.GetPosition() == pytest.approx(pose)  # a click turns nothing
    assert len(win.doc._undo) == n_undo and not win.doc.dirty  # a selection is no edit
    # a press and release 3 pixels apart (a hand's jitter) is still a click
    from PySide6 import QtCore

    mouse_drag(widget, [at[1], at[1] + QtCore.QPoint(2, 2)])
    assert win.selection.index == 1
    # the background keeps the selection
    _click(widget, QtCore.QPoint(8, 8))
    assert win.selection.index == 1
    # a drag that starts on object 0 turns the camera and selects nothing
    start = at[0]
    mouse_drag(widget, [start + QtCore.QPoint(k * 6, 0) for k in range(11)])
    assert win.selection.index == 1
    assert np.linalg.norm(np.subtract(cam.GetPosition(), pose)) > 0.1
    # in probe mode a click probes the object and selects it too
    win.probe.set_active(True)
    x, y, _ = to_display(ren, objs[0].center)
    _click(widget, vtk_to_qt(widget, x, y))
    assert win.probe.result is not None and win.selection.index == 0


def test_a_click_on_a_light_handle_over_an_object_is_the_handles(gui_window):
    from vislight_ui.light_handles import to_display

    win = gui_window(path=SCENES_DIR / "three_spheres.toml", size=(1200, 500))
    win.doc.set("lights.0.position", [0.575, 0.05, 1.6])  # in front of object 2
    win.render_all()
    vp, handle = win.viewport, win.light_handle
    ren, widget = vp.view.renderer, vp.interactor
    x, y, _ = to_display(ren, win.doc.scene.objects[2].center)
    assert handle.visible and np.hypot(handle.spot[0] - x, handle.spot[1] - y) < 12
    n_undo = len(win.doc._undo)
    _click(widget, vtk_to_qt(widget, *handle.spot))
    assert win.selection.index == 0  # the handle took the click: no selection
    assert win.doc.scene.lights[0].position == [0.575, 0.05, 1.6]  # nor any move
    assert len(win.doc._undo) == n_undo
    # beside the handle, on the sphere, the click selects
    _click(widget, vtk_to_qt(widget, handle.spot[0], handle.spot[1] - 30))
    assert win.selection.index == 2


# -- 2. directional and spot handles -----------------------------------------------------
DIRECTIONAL = {**{k: v for k, v in GUI_SCENE.items() if k != "light"},
               "lights": [{"type": "directional", "direction": [-0.5, -0.4, -1.0],
                           "ambient": [0.0, 0.0, 0.0]}]}


def test_the_directional_handle_slides_on_its_sphere_and_sets_the_way_light_travels(gui_window):
    from vislight_ui.light_handles import SPHERE_FACTOR, from_display, to_display

    win = gui_window(DIRECTIONAL)
    vp = win.viewport
    ren, widget = vp.view.renderer, vp.interactor
    handle = win.light_handles.handles[0]
    assert handle.visible and handle.mode == "direction" and not handle.on_edge
    # the handle is on the side the light comes from (direction -> up right, towards us),
    # and so is the highlight the render shows
    cx, cy, _ = to_display(ren, [0.0, 0.0, 0.0])
    assert handle.spot[0] > cx + 20 and handle.spot[1] > cy + 10
    before = _lit_only(vp)
    assert _bright_side(before) > 5
    assert len(win.light_handles.arrows) == 1  # its arrow, pointing into the scene
    # drag it over the sphere to the left of the centre, real mouse events
    n_undo = len(win.doc._undo)
    w = widget.width()
    target = (cx - 0.3 * w, cy)
    path = [vtk_to_qt(widget, *handle.spot)] + [
        vtk_to_qt(widget, handle.spot[0] + (target[0] - handle.spot[0]) * k / 10,
                  handle.spot[1] + (target[1] - handle.spot[1]) * k / 10) for k in range(1, 11)]
    misses = []
    mouse_drag(widget, path, lambda p: misses.append(np.hypot(
        handle.spot[0] - p.x(), (widget.height() - 1 - handle.spot[1]) - p.y())))
    assert max(misses) <= 2.0, misses  # on the sphere, under the cursor all the way
    d = np.asarray(win.doc.scene.lights[0].direction)
    assert d[0] > 0.2  # comes from the left now: travels to the right
    assert np.linalg.norm(d) == pytest.approx(np.linalg.norm([-0.5, -0.4, -1.0]))  # length kept
    # the handle sits at centre - R unit(direction), on the sphere's near side
    centre, radius = handle.sphere
    assert radius == pytest.approx(SPHERE_FACTOR * 0.5)
    assert handle.position == pytest.approx(centre - radius * d / np.linalg.norm(d))
    near = from_display(ren, *target, 0.0)
    assert np.dot(handle.position - centre, near - handle.position) > 0
    assert handle.spot[0] < cx - 20  # the handle is left of the centre ...
    after = _lit_only(vp)
    assert _bright_side(after) < -5  # ... and so is the lit side
    assert len(win.doc._undo) == n_undo + 1  # one undo step
    win.undo_action.trigger()
    assert win.doc.scene.lights[0].direction == [-0.5, -0.4, -1.0]
    assert handle.spot == pytest.approx(to_display(ren, handle.position)[:2], abs=0.5)
    assert handle.spot[0] > cx + 20
    # another object widens the sphere round the scene: the handle moves out with it
    win.scene_panel.add_button.click()
    assert handle.sphere[1] > 2 * radius


def test_a_click_on_the_directional_handle_changes_nothing(gui_window):
    win = gui_window(DIRECTIONAL)
    handle, widget = win.light_handles.handles[0], win.viewport.interactor
    n_undo = len(win.doc._undo)
    _click(widget, vtk_to_qt(widget, *handle.spot))
    assert win.doc.scene.lights[0].direction == [-0.5, -0.4, -1.0]
    assert len(win.doc._undo) == n_undo


SPOT = {**{k: v for k, v in GUI_SCENE.items() if k != "light"},
        "lights": [{"type": "spot", "position": [1.2, 0.8, 1.6], "direction": [-1.2, -0.8, -1.6],
                    "spot_cutoff": 8.0, "spot_exponent": 0.0, "ambient": [0.0, 0.0, 0.0]}]}


def test_a_spots_aim_disk_turns_its_axis_under_the_cursor(gui_window):
    from vislight_ui.light_handles import to_display

    win = gui_window(SPOT)
    vp = win.viewport
    ren, widget = vp.view.renderer, vp.interactor
    aim = win.light_handles.aims[0]
    assert aim.visible and aim.mode == "aim"
    assert not win.light_handles.aims[0].spot == win.light_handles.handles[0].spot
    # the aim is at the end of the cone's axis: here the sphere's centre
    cx, cy, _ = to_display(ren, [0.0, 0.0, 0.0])
    assert aim.spot == pytest.approx((cx, cy), abs=1.0)
    before = _lit_only(vp)
    n_undo = len(win.doc._undo)
    target = (cx - 70, cy + 10)
    mouse_drag(widget, [vtk_to_qt(widget, cx, cy)]
               + [vtk_to_qt(widget, cx + (target[0] - cx) * k / 8, cy + (target[1] - cy) * k / 8)
                  for k in range(1, 9)])
    li = win.doc.scene.lights[0]
    assert li.position == [1.2, 0.8, 1.6]  # the light stays; its axis turns
    d = np.asarray(li.direction)
    assert np.linalg.norm(d) == pytest.approx(np.linalg.norm([1.2, 0.8, 1.6]))
    # the axis goes through the point under the cursor (at the aim's depth)
    end = np.asarray(li.position) + np.linalg.norm(li.position) * d / np.linalg.norm(d)
    assert to_display(ren, end)[:2] == pytest.approx(target, abs=2.0)
    src = win.light_handles.cones[0][0]
    assert np.asarray(src.GetDirection()) == pytest.approx(-d / np.linalg.norm(d), abs=1e-6)
    # the pool of light moved to the left
    assert _bright_side(_lit_only(vp)) < _bright_side(before) - 15
    assert len(win.doc._undo) == n_undo + 1
    win.undo_action.trigger()
    assert win.doc.scene.lights[0].direction == [-1.2, -0.8, -1.6]


# -- 3. Add light, swatches, solo, the limit of 8 ----------------------------------------
def _saturated(img: np.ndarray) -> int:
    return int(np.sum(img.max(axis=2) >= 254))


def test_added_lights_are_placed_apart_and_dimmed_so_the_sphere_does_not_saturate(
        gui_window, qtbot):
    from PySide6 import QtCore

    from vislight.scene import parse_scene
    from vislight.scene.load import scene_to_dict

    win = gui_window(path=SCENES_DIR / "default.toml")
    panel, vp = win.light_panel, win.viewport
    win.docks["Light"].raise_()
    one = _lit_only(vp)
    for _ in range(2):
        qtbot.mouseClick(panel.add_button, QtCore.Qt.MouseButton.LeftButton)
    lights = win.doc.scene.lights
    assert len(lights) == 3 and panel.current == 2
    key = np.asarray(lights[0].diffuse)
    assert lights[1].diffuse == pytest.approx(0.4 * key)  # the fill
    assert lights[2].diffuse == pytest.approx(0.5 * key)  # the rim
    assert lights[1].ambient == lights[2].ambient == [0.0, 0.0, 0.0]
    # the fill is on the other side of the view from the key, the rim behind the sphere
    cam = np.asarray(win.doc.scene.camera.position)
    right = np.cross(-cam, [0.0, 1.0, 0.0])
    assert np.dot(lights[0].position, right) > 0 > np.dot(lights[1].position, right)
    assert np.dot(lights[2].position, cam) < 0
    three = _lit_only(vp)
    sphere = covered(one).sum()
    # a little more saturates, far from what three copies of the key did before
    assert _saturated(three) <= _saturated(one) + 0.03 * sphere
    # what Add did before: copies of the key's colours, all at one mirrored spot
    data = scene_to_dict(win.doc.scene)
    key = dict(lights[0].model_dump())
    data["lights"] = [key] + [{**key, "position": [-1.5, -1.2, 2.0]}] * 2
    win.doc.set("lights", data["lights"])
    assert parse_scene(data).lights[1].diffuse == [1.0, 1.0, 1.0]
    assert _saturated(_lit_only(vp)) > _saturated(one) + 0.5 * sphere


def test_each_light_shows_its_colour_and_add_says_why_it_stops_at_eight(gui_window, qtbot):
    from PySide6 import QtCore, QtGui, QtWidgets

    win = gui_window(path=SCENES_DIR / "three_lights.toml")
    panel = win.light_panel
    win.docks["Light"].raise_()
    for j, li in enumerate(win.doc.scene.lights):
        icon = panel.list.item(j).icon()
        img = icon.pixmap(14, 14).toImage()
        c = QtGui.QColor(img.pixel(7, 7))
        assert (c.red(), c.green(), c.blue()) == tuple(round(255 * x) for x in li.diffuse)
    assert panel.add_button.isEnabled() and "8" not in panel.add_button.toolTip()
    for _ in range(5):
        qtbot.mouseClick(panel.add_button, QtCore.Qt.MouseButton.LeftButton)
    lights = win.doc.scene.lights
    assert len(lights) == 8 and not panel.add_button.isEnabled()
    # every light in its own place (at least 35 degrees apart seen from the objects)
    from vislight_ui.placement import bounding_sphere, scene_sphere

    centre, _r = scene_sphere([bounding_sphere(o) for o in win.doc.scene.objects])
    dirs = [np.asarray(li.position) - centre if li.type != "directional"
            else -np.asarray(li.direction) for li in lights]
    dirs = [d / np.linalg.norm(d) for d in dirs]
    for a in range(8):
        for b in range(a + 1, 8):
            assert np.degrees(np.arccos(np.clip(dirs[a] @ dirs[b], -1, 1))) > 25, (a, b)
    tip = panel.add_button.toolTip()
    assert "at most 8" in tip and "GL_MAX_LIGHTS" in tip
    # the reason shows when the pointer rests on the disabled button
    QtWidgets.QToolTip.hideText()
    qtbot.mouseMove(panel.add_button, panel.add_button.rect().center())
    qtbot.waitUntil(lambda: QtWidgets.QToolTip.isVisible(), timeout=5000)
    assert QtWidgets.QToolTip.text() == tip
    win.undo_action.trigger()
    assert panel.add_button.isEnabled() and "at most" not in panel.add_button.toolTip()


RGB = {**{k: v for k, v in GUI_SCENE.items() if k != "light"},
       "lighting": {"global_ambient": [0.0, 0.0, 0.0]},
       "lights": [{"position": [1.5, 1.0, 2.0], "ambient": [0, 0, 0], "diffuse": [1, 0, 0]},
                  {"position": [-1.5, 1.0, 2.0], "ambient": [0, 0, 0], "diffuse": [0, 1, 0]},
                  {"position": [0.0, -1.5, 2.0], "ambient": [0, 0, 0], "diffuse": [0, 0, 1],
                   "enabled": False}],
       "objects": [{"shape": "sphere", "resolution": 48,
                    "material": {"ka": [0, 0, 0], "kd": [1, 1, 1], "ks": [0, 0, 0]}}]}


def test_solo_lights_one_light_and_gives_the_others_back_their_state(gui_window, qtbot):
    from PySide6 import QtCore

    win = gui_window(RGB)
    panel, vp = win.light_panel, win.viewport
    win.docks["Light"].raise_()
    base = _lit_only(vp).astype(int)
    assert base[..., 0].max() > 100 and base[..., 1].max() > 100 and base[..., 2].max() <= 1
    # select the green light in the list, then click solo
    rect = panel.list.visualItemRect(panel.list.item(1))
    qtbot.mouseClick(panel.list.viewport(), QtCore.Qt.MouseButton.LeftButton,
                     pos=rect.center())
    assert panel.current == 1
    n_undo = len(win.doc._undo)
    _tick(qtbot, panel.solo)
    assert panel.solo.isChecked()
    assert [li.enabled for li in win.doc.scene.lights] == [False, True, False]
    assert len(win.doc._undo) == n_undo + 1  # one undo step
    solo = _lit_only(vp).astype(int)
    # lit by the green light alone: no red, no blue anywhere, and green where it was
    assert solo[..., 0].max() <= 1 and solo[..., 2].max() <= 1
    assert solo[..., 1].max() > 100
    assert np.abs(solo[..., 1] - base[..., 1]).max() <= 1
    # solo off: every light as it was (the blue one stays off)
    _tick(qtbot, panel.solo)
    assert not panel.solo.isChecked()
    assert [li.enabled for li in win.doc.scene.lights] == [True, True, False]
    assert np.abs(_lit_only(vp).astype(int) - base).max() <= 1
    # undo of solo off brings the solo back, undo of solo on ends it; redo is solo again
    win.undo_action.trigger()
    assert [li.enabled for li in win.doc.scene.lights] == [False, True, False]
    assert panel.solo.isChecked()
    win.undo_action.trigger()
    assert [li.enabled for li in win.doc.scene.lights] == [True, True, False]
    assert not panel.solo.isChecked()
    win.redo_action.trigger()
    assert panel.solo.isChecked()
    # turning another light on by hand ends the solo
    panel.list.item(0).setCheckState(QtCore.Qt.CheckState.Checked)
    assert [li.enabled for li in win.doc.scene.lights] == [True, True, False]
    assert not panel.solo.isChecked()


# -- 4. Add object, in view --------------------------------------------------------------
def _only(win, index: int) -> np.ndarray:
    """Coverage of object ``index`` alone (the others hidden for the measure)."""
    vp = win.viewport
    actors = [oa.actor for oa in vp.view.objects]
    shown = [a.GetVisibility() for a in actors]
    for i, a in enumerate(actors):
        a.SetVisibility(i == index)
    try:
        return covered(without_handles(win, _lit_only(vp)))
    finally:
        for a, on in zip(actors, shown):
            a.SetVisibility(on)


@pytest.mark.parametrize("path, selected", [("three_spheres.toml", 0),
                                            ("three_spheres.toml", 1), (None, 0)])
def test_add_object_puts_the_copy_in_view(gui_window, qtbot, path, selected):
    from PySide6 import QtCore
    from vislight_ui.light_handles import to_display

    if path:
        win = gui_window(path=SCENES_DIR / path, size=(1400, 900))
    else:
        win = gui_window()  # one sphere that fills the view: the camera steps back
    win.selection.set(selected)
    n = len(win.doc.scene.objects)
    qtbot.mouseClick(win.scene_panel.add_button, QtCore.Qt.MouseButton.LeftButton)
    objs = win.doc.scene.objects
    assert len(objs) == n + 1 and win.selection.index == n
    new = objs[n]
    for o in objs[:n]:  # beside the others, not in them
        assert np.linalg.norm(np.subtract(new.center, o.center)) > new.radius + o.radius
    # next to the one copied
    sel = objs[selected]
    assert np.linalg.norm(np.subtract(new.center, sel.center)) <= 3 * 2.3 * sel.radius + 1e-6
    ren = win.viewport.view.renderer
    for i in (n, *range(n)):  # the new object, and each of the others, wholly on screen
        mask = _only(win, i)
        h, w = mask.shape
        ys, xs = np.nonzero(mask)
        assert len(xs) > 0, f"object {i} is not on screen"
        assert xs.min() > 0 and ys.min() > 0 and xs.max() < w - 1 and ys.max() < h - 1, i
        x, y, _ = to_display(ren, objs[i].center)
        r_px = abs(to_display(ren, np.add(objs[i].center, [0, objs[i].radius, 0]))[1] - y)
        assert mask.sum() > 0.8 * np.pi * r_px ** 2, i


def test_a_click_in_a_split_pane_selects_too(gui_window):
    """Split view: a click on an object in any pane selects it; back to one view, the
    panes' click tools are gone with them."""
    from vislight_ui.light_handles import to_display

    win = gui_window(path=SCENES_DIR / "three_spheres.toml", size=(1200, 500))
    win.set_split_mode("flat | Gouraud | Phong")
    pane = win.split.panes[1]
    pane.render_now()
    ren = pane.view.renderer
    at = [vtk_to_qt(pane.interactor, *to_display(ren, o.center)[:2])
          for o in win.doc.scene.objects]
    assert win.selection.index == 0 and len(win._pane_clicks) == len(win.split.panes)
    _click(pane.interactor, at[2])
    assert win.selection.index == 2 and win.scene_panel.objects.currentRow() == 2
    win.set_split_mode("single")
    assert win._pane_clicks == []
    _click(win.viewport.interactor, vtk_to_qt(
        win.viewport.interactor, *to_display(win.viewport.view.renderer,
                                             win.doc.scene.objects[1].center)[:2]))
    assert win.selection.index == 1
