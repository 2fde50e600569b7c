"""The GUI's lights: the light list (add, remove, enable), a handle per light, spot cones,
and the probe's per-light terms."""

from __future__ import annotations

import numpy as np
import pytest
from gui_support import GUI_SCENE as SMALL_SCENE

from vislight.core.lighting import LightingParams, shade

pytestmark = pytest.mark.gui

TWO = {**{k: v for k, v in SMALL_SCENE.items() if k != "light"},
       "lights": [{"position": [1.5, 1.2, 2.0]},
                  {"type": "spot", "position": [-1.5, 1.0, 2.0], "direction": [1.5, -1.0, -2.0],
                   "spot_cutoff": 12.0, "spot_exponent": 5.0, "ambient": [0, 0, 0],
                   "diffuse": [0.2, 0.4, 1.0]}]}


def test_light_list_adds_removes_and_enables_without_compiling(gui_window):
    win = gui_window()
    panel, doc, view = win.light_panel, win.doc, win.viewport.view
    programs = view.builds.programs
    assert panel.list.count() == 1 and len(win.light_handles.handles) == 1
    before = win.viewport.image().astype(int)
    panel.add_light()
    assert len(doc.scene.lights) == 2 and panel.list.count() == 2 and panel.current == 1
    assert len(win.light_handles.handles) == 2
    # the new light is mirrored to the other side: the left half brightens
    after = win.viewport.image().astype(int)
    half = after.shape[1] // 2
    assert after[:, :half].mean() > before[:, :half].mean() + 5
    # edit the selected light: a blue spot light; its cone is drawn
    panel.type.setCurrentText("spot")
    assert doc.scene.lights[1].type == "spot" and doc.scene.lights[1].spot_cutoff == 30.0
    assert len(win.light_handles.cones) == 1
    panel.colors["diffuse"].channels.set_value([0.0, 0.0, 1.0])
    panel.colors["diffuse"].channels.value_changed.emit([0.0, 0.0, 1.0])
    assert doc.scene.lights[1].diffuse == [0.0, 0.0, 1.0]
    # disable it with its check box: the picture is the one-light picture again
    from PySide6 import QtCore

    panel.list.item(1).setCheckState(QtCore.Qt.CheckState.Unchecked)
    assert doc.scene.lights[1].enabled is False
    assert len(win.light_handles.cones) == 0
    assert not win.light_handles.handles[1].visible
    assert np.abs(win.viewport.image().astype(int) - before).max() <= 1
    panel.remove_light()
    assert len(doc.scene.lights) == 1 and len(win.light_handles.handles) == 1
    for _ in range(8):
        panel.add_light()
    assert len(doc.scene.lights) == 8 and not panel.add_button.isEnabled()
    assert view.builds.programs == programs  # not one shader compiled
    # one undo step per change
    win.undo_action.trigger()
    assert len(doc.scene.lights) == 7


def test_light_model_widgets_edit_lighting(gui_window):
    win = gui_window()
    panel, doc = win.light_panel, win.doc
    panel.local_viewer.setChecked(False)
    assert doc.scene.lighting.local_viewer is False
    panel.two_sided.setCurrentText("on")
    assert doc.scene.lighting.two_sided is True
    panel.global_ambient.channels.set_value([0.5, 0.5, 0.5])
    panel.global_ambient.channels.value_changed.emit([0.5, 0.5, 0.5])
    assert doc.scene.lighting.global_ambient == [0.5, 0.5, 0.5]


def test_probe_lists_each_lights_terms(gui_window):
    win = gui_window(TWO)
    probe, vp = win.probe, win.viewport
    img = vp.image()
    h, w = img.shape[:2]
    res = probe.pick(int(w * 0.45), int(h * 0.5))
    assert res is not None and [lp.index for lp in res.lights] == [0, 1]
    p = res.point
    n = p / np.linalg.norm(p)
    exact = shade(n[None], p[None], LightingParams.from_scene(win.doc.scene, 0))
    for lp, lt in zip(res.lights, exact.lights):
        for k in ("ambient", "diffuse", "specular"):
            assert getattr(lp, k) == pytest.approx(getattr(lt, k)[0], abs=4e-3), k
        assert lp.spot == pytest.approx(lt.spot[0, 0], abs=2e-3)
    assert 0.0 < res.lights[1].spot < 1.0  # inside the spot's cone, off its axis
    text = probe.text.text()
    assert "light 1 (spot)" in text and "spot =" in text and "att =" in text
    pixel = img[h - 1 - int(h * 0.5), int(w * 0.45)].astype(float)
    assert np.abs(pixel - 255 * res.total).max() <= 5.0


DIRECTIONAL = {**{k: v for k, v in SMALL_SCENE.items() if k != "light"},
               "lights": [{"type": "directional", "direction": [1.0, -2.0, -3.0]}]}


def test_a_directional_light_reads_as_the_way_its_light_travels(gui_window):
    """Issue 25: "directional from (...)" named the opposite of l."""
    win = gui_window(DIRECTIONAL)
    panel = win.light_panel
    item = panel.list.item(0)
    assert item.text() == "0: directional along (1, -2, -3)"
    assert "l = -direction = (-1, 2, 3)" in item.toolTip()
    assert "travels" in panel.direction.toolTip() and "l = -direction" in panel.direction.toolTip()
    h, w = win.viewport.image().shape[:2]
    win.probe.set_active(True)
    res = win.probe.pick(w // 2, h // 2)
    assert res is not None
    assert res.lights[0].l == pytest.approx(np.array([-1.0, 2.0, 3.0]) / 14 ** 0.5, abs=1e-6)
    assert "l = unit(-direction) = (-0.267,  0.535,  0.802)" in win.probe.text.text()


def test_direction_boxes_keep_what_the_user_did_not_touch(gui_window, qtbot):
    """Issue 25: the boxes clamped [1, -2, -3] to (1, -1, -1) and the first edit wrote it."""
    from gui_support import type_value

    win = gui_window(DIRECTIONAL)
    win.docks["Light"].raise_()
    boxes = win.light_panel.direction.boxes
    assert [b.value() for b in boxes] == [1.0, -2.0, -3.0]
    type_value(qtbot, boxes[0], "0.5")
    assert win.doc.scene.lights[0].direction == [0.5, -2.0, -3.0]
    win.doc.set("lights.0.direction", [0.5, -2.0, -0.123456])  # more decimals than shown
    type_value(qtbot, boxes[1], "-1.5")
    assert win.doc.scene.lights[0].direction == [0.5, -1.5, -0.123456]
    # the attenuation boxes are named as the equation names them
    assert [b.prefix() for b in win.light_panel.attenuation.boxes] == ["kc ", "kl ", "kq "]


def test_the_written_programs_wait_for_a_pause_and_no_click_waits_for_one(gui_window, qtbot):
    """The view draws with a program written for the scene's model and lights once the
    edits pause (ui/viewport.py, PLAN_PAUSE_MS); an edit that needs a new one draws at once
    with the loop program built in the first frame, so the click compiles nothing, and the
    written one follows after the pause, with the same picture."""
    from vislight.rendering.shader import installed
    from vislight.scene.uniforms import program_name

    win = gui_window()
    view = win.viewport.view

    def drawn():
        return installed(view.objects[0].actor)[0]

    def written():
        return program_name(view.scene, 0, planned=True)

    qtbot.waitUntil(lambda: drawn() == written(), timeout=10_000)
    first = drawn()
    programs = view.builds.programs
    win.light_panel.add_light()
    clicked = win.viewport.image().astype(int)
    assert ":" not in drawn() and view.plans_pending  # the loop, for any lights
    assert view.builds.programs == programs, "the click compiled a shader"
    qtbot.waitUntil(lambda: drawn() == written() != first, timeout=10_000)
    assert view.builds.programs == programs + 1  # built after the pause
    assert np.abs(win.viewport.image().astype(int) - clicked).max() <= 1
    # back to lights drawn before: their program is built, so it draws at once
    win.undo_action.trigger()
    win.viewport.image()
    assert drawn() == first and not view.plans_pending
    assert view.builds.programs == programs + 1
