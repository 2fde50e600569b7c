"""The GUI panels, driven by real input: each edits the model, the picture follows, undo works.

Values are typed into the real spin boxes, boxes are clicked, sliders dragged with the
mouse (QTest events on the widgets), never set with their signals blocked.
"""

from __future__ import annotations

import numpy as np
import pytest
from gui_support import centre, choose, covered, type_value, wheel, without_handles

from vislight.rendering.measure import read_coverage

pytestmark = pytest.mark.gui


def _undo_steps(doc) -> int:
    return len(doc._undo)


def _ctrl(qtbot, widget, key, shift=False):
    from PySide6 import QtCore

    mods = QtCore.Qt.KeyboardModifier.ControlModifier
    if shift:
        mods |= QtCore.Qt.KeyboardModifier.ShiftModifier
    qtbot.keyClick(widget, key, mods)


def test_material_colour_typed_then_undone_with_ctrl_z_in_the_spin_box(gui_window, qtbot):
    from PySide6 import QtCore

    win = gui_window()
    vp, doc = win.viewport, win.doc
    img0 = vp.image()
    h, w = img0.shape[:2]
    assert 150 <= h <= 420 and 200 <= w <= 420, (h, w)
    assert 0.1 < covered(img0).mean() < 0.9
    red = win.material_panel.colors["kd"].channels.boxes[0]
    type_value(qtbot, red, "0")
    assert doc.scene.objects[0].material.kd[0] == 0.0
    img1 = vp.image()
    assert centre(img1)[0] < centre(img0)[0] - 40
    assert abs(centre(img1)[1] - centre(img0)[1]) < 3
    # Ctrl+Z with the spin box still focused reaches Edit > Undo
    assert red.hasFocus()
    _ctrl(qtbot, red, QtCore.Qt.Key.Key_Z)
    assert doc.scene.objects[0].material.kd[0] == pytest.approx(0.8)
    assert np.abs(vp.image().astype(int) - img0).max() <= 1
    assert red.value() == pytest.approx(0.8)  # the widget followed
    _ctrl(qtbot, red, QtCore.Qt.Key.Key_Z, shift=True)  # redo
    assert doc.scene.objects[0].material.kd[0] == 0.0 and red.value() == 0.0


def test_specular_term_box_clicked_removes_the_highlight(gui_window, qtbot):
    from PySide6 import QtCore

    win = gui_window()
    vp = win.viewport
    assert vp.image()[..., 1].max() > 230
    box = win.shading_panel.terms["specular"]
    qtbot.mouseClick(box, QtCore.Qt.MouseButton.LeftButton, pos=QtCore.QPoint(6, box.height() // 2))
    assert win.doc.scene.shading.terms == ["ambient", "diffuse"]
    # kd green 0.3 * Id 1 at most, plus ka * Ia: nowhere near the white highlight
    assert without_handles(win, vp.image())[..., 1].max() <= round(255 * 0.4) + 2


def test_material_preset_chosen_by_keyboard_changes_the_whole_material(gui_window, qtbot):
    win = gui_window()
    combo = win.material_panel.preset
    choose(qtbot, combo, "gold")
    m = win.doc.scene.objects[0].material
    assert m.kd == pytest.approx([0.75164, 0.60648, 0.22648]) and m.preset == "gold"
    c = centre(win.viewport.image())
    assert c[0] > c[1] > c[2] + 40
    while win.doc.scene.objects[0].material.preset is not None and win.doc.can_undo:
        win.undo_action.trigger()  # the arrow keys passed other presets on the way
    assert win.doc.scene.objects[0].material.kd == pytest.approx([0.8, 0.3, 0.2])


def test_a_shininess_slider_drag_is_one_undo_step(gui_window, qtbot):
    from PySide6 import QtCore, QtGui, QtWidgets

    win = gui_window()
    slider = win.material_panel.shininess.slider
    n = _undo_steps(win.doc)
    left, none = QtCore.Qt.MouseButton.LeftButton, QtCore.Qt.KeyboardModifier.NoModifier
    handle = slider.style().subControlRect(
        QtWidgets.QStyle.ComplexControl.CC_Slider, _slider_option(slider),
        QtWidgets.QStyle.SubControl.SC_SliderHandle, slider).center()
    qtbot.mousePress(slider, left, none, handle)
    for dx in range(4, 60, 4):
        pos = QtCore.QPointF(handle.x() + dx, handle.y())
        ev = QtGui.QMouseEvent(QtCore.QEvent.Type.MouseMove, pos, slider.mapToGlobal(pos),
                               QtCore.Qt.MouseButton.NoButton, left, none)
        QtWidgets.QApplication.sendEvent(slider, ev)
    qtbot.mouseRelease(slider, left, none, QtCore.QPoint(handle.x() + 56, handle.y()))
    after = win.doc.scene.objects[0].material.shininess
    assert after > 20.0 * 1.5  # the log slider moved right
    assert _undo_steps(win.doc) == n + 1  # many ticks, one step
    win.lobe.flush()
    assert win.lobe.shininess == after
    win.undo_action.trigger()
    assert win.doc.scene.objects[0].material.shininess == 20.0


def _slider_option(slider):
    from PySide6 import QtWidgets

    opt = QtWidgets.QStyleOptionSlider()
    slider.initStyleOption(opt)
    return opt


def test_light_ambient_typed_to_zero_darkens_the_unlit_side(gui_window, qtbot):
    win = gui_window()
    vp = win.viewport
    mask0 = covered(vp.image())
    for box in win.light_panel.colors["ambient"].channels.boxes:
        type_value(qtbot, box, "0")
    assert win.doc.scene.light.ambient == [0.0, 0.0, 0.0]
    assert covered(vp.image()).sum() < mask0.sum() - 50


def test_transform_scale_typed_widens_the_silhouette_and_the_readout_follows(gui_window, qtbot):
    from vislight.core.transforms import object_matrix
    from vislight.normals.computed import Surface
    from vislight.normals.diagnostics import object_report

    win = gui_window()
    vp = win.viewport
    vp.render_now()
    mask0 = without_handles(win, read_coverage(vp.interactor.ren_win), False)
    type_value(qtbot, win.transform_panel.scale.boxes[0], "1.2")
    assert win.doc.scene.objects[0].transform.scale == [1.2, 1.0, 1.0]
    vp.render_now()
    wide = without_handles(win, read_coverage(vp.interactor.ren_win), False)

    def span(m, axis):
        idx = np.nonzero(m.any(axis=axis))[0]
        return idx.max() - idx.min()

    assert span(wide, 0) > 1.08 * span(mask0, 0)
    assert abs(span(wide, 1) - span(mask0, 1)) <= 3
    win.transform_panel.update_errors()
    assert "det(M) = 1.2" in win.transform_panel.readout.text()
    err = win.transform_panel.last_errors
    assert err["model"] > 5.0 and err["inverse-transpose"] < 1e-6
    obj = win.doc.scene.objects[0]
    rep = object_report(vp.view.objects[0].mesh, Surface.of(obj), object_matrix(obj))
    for mode in ("model", "inverse-transpose"):
        assert err[mode] == pytest.approx(rep["normal_matrix"][mode]["angle_error_deg"]["max"])
    win.transform_panel.reset_button.click()
    assert win.doc.scene.objects[0].transform.scale == [1.0, 1.0, 1.0]


def test_scene_radius_resolution_and_auto(gui_window, qtbot):
    from PySide6 import QtCore

    win = gui_window()
    vp, sp = win.viewport, win.scene_panel
    before = covered(vp.image()).sum()
    type_value(qtbot, sp.radius, "0.3")
    assert win.doc.scene.objects[0].radius == 0.3
    assert covered(vp.image()).sum() < 0.5 * before
    type_value(qtbot, sp.resolution, "8")
    assert vp.view.triangles < 200 and vp.view.objects[0].resolution == 8
    qtbot.mouseClick(sp.auto, QtCore.Qt.MouseButton.LeftButton, pos=QtCore.QPoint(6, 8))
    assert win.doc.scene.objects[0].resolution == "auto"
    chosen = vp.view.objects[0].resolution
    assert chosen >= 3 and sp.chosen.text() == f"(chose {chosen})"
    qtbot.mouseClick(sp.auto, QtCore.Qt.MouseButton.LeftButton, pos=QtCore.QPoint(6, 8))
    assert win.doc.scene.objects[0].resolution == chosen


def test_normals_arrows_are_drawn_and_removed(gui_window, qtbot):
    from PySide6 import QtCore

    win = gui_window()
    vp, npanel = win.viewport, win.normals_panel
    before = vp.image()
    qtbot.mouseClick(npanel.show_arrows, QtCore.Qt.MouseButton.LeftButton,
                     pos=QtCore.QPoint(6, 8))
    choose(qtbot, npanel.which, "both")
    assert win.doc.scene.arrows.show and win.doc.scene.arrows.which == "both"
    after = vp.image()
    assert win.arrows is not None and win.arrows.count > 10
    assert "arrows" in npanel.count.text()
    assert np.mean(np.any(after != before, axis=2)) > 0.002  # the arrows are drawn
    qtbot.mouseClick(npanel.show_arrows, QtCore.Qt.MouseButton.LeftButton,
                     pos=QtCore.QPoint(6, 8))
    assert np.abs(vp.image().astype(int) - before.astype(int)).max() <= 1


def test_the_wheel_scrolls_the_panel_and_edits_only_a_focused_box(gui_window, qtbot):
    win = gui_window(size=(1040, 400))
    box = win.material_panel.shininess.box
    area = win.scroll_area("Material")
    area.verticalScrollBar().setValue(0)
    n = _undo_steps(win.doc)
    win.viewport.interactor.setFocus()
    wheel(box, -2)
    assert win.doc.scene.objects[0].material.shininess == 20.0 and _undo_steps(win.doc) == n
    if area.verticalScrollBar().maximum() > 0:
        assert area.verticalScrollBar().value() > 0  # the panel scrolled instead
    box.setFocus()
    wheel(box, 1)
    assert win.doc.scene.objects[0].material.shininess != 20.0  # focused: the value changes


def test_a_rejected_edit_is_reported_and_the_model_kept(gui_window, qtbot):
    win = gui_window()
    sp = win.scene_panel
    choose(qtbot, sp.shape, "torus")
    assert win.doc.scene.objects[0].shape == "torus"
    n = _undo_steps(win.doc)
    type_value(qtbot, sp.tube_radius, "0.9")  # a tube larger than the radius is invalid
    assert win.doc.scene.objects[0].tube_radius != 0.9
    assert "tube_radius" in win.last_error and _undo_steps(win.doc) == n
    assert win.statusBar().currentMessage().startswith("error:")
    assert sp.tube_radius.value() == pytest.approx(win.doc.scene.objects[0].tube_radius)


def _equal_neighbours(img: np.ndarray) -> float:
    """Of horizontally adjacent covered pixel pairs, the fraction with the same colour."""
    m = covered(img)
    pair = m[:, 1:] & m[:, :-1]
    same = np.all(img[:, 1:] == img[:, :-1], axis=2)
    return float(same[pair].mean())


def test_shading_scope_this_object_makes_it_flat(gui_window, qtbot):
    win = gui_window()
    sp = win.shading_panel
    smooth = _equal_neighbours(win.viewport.image())
    choose(qtbot, sp.scope, "this object")
    choose(qtbot, sp.interpolation, "flat")
    assert win.doc.scene.objects[0].shading.interpolation == "flat"
    assert win.doc.scene.shading.interpolation == "fragment"
    # flat: one colour per facet, so most neighbouring pixels are equal; smooth shading
    # changes colour from pixel to pixel (measured 0.70 flat, 0.26 per fragment)
    flat = _equal_neighbours(win.viewport.image())
    assert flat > 0.55 and smooth < 0.4, (flat, smooth)
    assert any("flat shading" in w for w in win.metrics_panel.warnings.text().split("\n"))


def test_keys_in_the_view_do_not_close_or_restyle_it(gui_window, qtbot):
    from PySide6 import QtCore

    win = gui_window()
    vp = win.viewport
    before = vp.image()
    for key in (QtCore.Qt.Key.Key_Q, QtCore.Qt.Key.Key_W, QtCore.Qt.Key.Key_E):
        qtbot.keyClick(vp.interactor, key)
    assert not getattr(vp.interactor, "_closed", False)
    assert vp.view.objects[0].actor.GetProperty().GetRepresentation() == 2  # surface
    assert np.abs(vp.image().astype(int) - before.astype(int)).max() <= 1


def test_load_a_mesh_file_and_a_bad_one_leaves_no_dead_undo_step(gui_window, tmp_path, qtbot):
    import pyvista as pv

    path = tmp_path / "bunny.stl"
    pv.Icosphere(radius=0.45, nsub=3).save(path)
    win = gui_window()
    doc = win.doc
    assert win.scene_panel.load_mesh(str(path))
    obj = doc.scene.objects[0]
    assert obj.shape == "mesh" and obj.path == str(path) and obj.normals == "computed"
    # a mesh's normals: computed or the file's; there is no analytic surface to offer
    offered = {win.scene_panel.normals.itemData(r):
               win.scene_panel.normals.model().item(r).isEnabled()
               for r in range(win.scene_panel.normals.count())}
    assert offered == {"analytic": False, "computed": True, "file": True}
    # the Transform panel's angle errors say what a mesh's are measured against
    win.transform_panel.update_errors()
    assert "no exact surface" in win.transform_panel.errors.text()
    assert win.viewport.view.triangles == pv.read(path).n_cells
    assert win.scene_panel.path.text() == str(path)
    assert not win.scene_panel.resolution.isEnabled()
    assert covered(win.viewport.image()).mean() > 0.1
    n = _undo_steps(doc)
    # a file that is not a mesh: refused before it is committed
    bad = tmp_path / "bad.stl"
    bad.write_text("not a mesh")
    assert not win.scene_panel.load_mesh(str(bad))
    assert "bad.stl" in win.last_error
    assert doc.scene.objects[0].path == str(path) and _undo_steps(doc) == n
    assert win.viewport.view.triangles == pv.read(path).n_cells
    assert not doc.can_redo
    # undo goes back past the good mesh to the sphere; redo brings the good mesh back
    win.undo_action.trigger()
    assert not win.scene_panel.normals.model().item(
        win.scene_panel.normals.findData("file")).isEnabled()  # a sphere has no file
    assert doc.scene.objects[0].shape == "sphere" and win.viewport.view.triangles > 0
    win.redo_action.trigger()
    assert doc.scene.objects[0].path == str(path)
    assert win.viewport.view.triangles == pv.read(path).n_cells
    # a matrix that flattens the object to a line cannot be lit: the edit is refused
    type_value(qtbot, win.transform_panel.scale.boxes[1], "0")  # flat (rank 2) is allowed
    n = _undo_steps(doc)
    type_value(qtbot, win.transform_panel.scale.boxes[2], "0")  # a line (rank 1) is not
    assert "rank 1" in win.last_error and _undo_steps(doc) == n
    assert doc.scene.objects[0].transform.scale == [1.0, 0.0, 1.0]
    assert win.transform_panel.scale.value() == [1.0, 0.0, 1.0]  # the panel went back


def test_a_rotate_slider_drag_turns_half_a_degree_per_pixel_in_one_step(gui_window, qtbot):
    from PySide6 import QtCore, QtGui, QtWidgets

    win = gui_window()
    slider = win.transform_panel.rotate[0].slider
    n = _undo_steps(win.doc)
    left, none = QtCore.Qt.MouseButton.LeftButton, QtCore.Qt.KeyboardModifier.NoModifier
    c = slider.rect().center()
    qtbot.mousePress(slider, left, none, c)
    for dx in range(4, 38, 3):
        pos = QtCore.QPointF(c.x() + dx, c.y())
        ev = QtGui.QMouseEvent(QtCore.QEvent.Type.MouseMove, pos, slider.mapToGlobal(pos),
                               QtCore.Qt.MouseButton.NoButton, left, none)
        QtWidgets.QApplication.sendEvent(slider, ev)
    pos = QtCore.QPointF(c.x() + 37, c.y())
    QtWidgets.QApplication.sendEvent(slider, QtGui.QMouseEvent(
        QtCore.QEvent.Type.MouseMove, pos, slider.mapToGlobal(pos),
        QtCore.Qt.MouseButton.NoButton, left, none))
    qtbot.mouseRelease(slider, left, none, QtCore.QPoint(c.x() + 37, c.y()))
    rx = win.doc.scene.objects[0].transform.rotate[0]
    assert rx == pytest.approx(37 * 0.5, abs=0.8)  # was ~87 degrees for 37 px
    assert _undo_steps(win.doc) == n + 1
