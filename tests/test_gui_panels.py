"""The GUI panels: each edits the model, and the rendered view changes as it should."""

from __future__ import annotations

import numpy as np
import pytest
from gui_support import centre, covered, gui_window  # noqa: F401 - the fixture

from vislight.render.measure import read_coverage

pytestmark = pytest.mark.gui


def test_panels_edit_the_model_and_the_picture_follows(gui_window):  # noqa: F811
    win = gui_window()
    vp, doc = win.viewport, win.doc
    img0 = vp.image()
    h, w = img0.shape[:2]
    assert 150 <= h <= 420 and 200 <= w <= 420, (h, w)
    mask0 = covered(img0)
    assert 0.1 < mask0.mean() < 0.9

    # Material: the kd red channel to 0 -> the lit centre loses red, keeps green
    kd = win.material_panel.colors["kd"]
    kd.channels.boxes[0].setValue(0.0)
    assert doc.scene.objects[0].material.kd[0] == 0.0
    img1 = vp.image()
    assert centre(img1)[0] < centre(img0)[0] - 40
    assert abs(centre(img1)[1] - centre(img0)[1]) < 3

    # Edit > Undo brings the colour and the picture back; redo reapplies
    win.undo_action.trigger()
    assert doc.scene.objects[0].material.kd[0] == pytest.approx(0.8)
    assert np.abs(vp.image().astype(int) - img0).max() <= 1
    assert kd.channels.boxes[0].value() == pytest.approx(0.8)  # the widget followed
    win.redo_action.trigger()
    assert doc.scene.objects[0].material.kd[0] == 0.0
    win.undo_action.trigger()

    # Shading: specular off -> the white highlight goes: max green > 230 -> about 0.4*255
    assert vp.image()[..., 1].max() > 230
    win.shading_panel.terms["specular"].setChecked(False)
    assert doc.scene.shading.terms == ["ambient", "diffuse"]
    assert vp.image()[..., 1].max() <= round(255 * 0.4) + 2
    win.shading_panel.terms["specular"].setChecked(True)

    # Material preset: gold -> the centre turns gold (red > green > blue)
    win.material_panel.preset.setCurrentText("gold")
    m = doc.scene.objects[0].material
    assert m.kd == pytest.approx([0.75164, 0.60648, 0.22648]) and m.preset == "gold"
    c = centre(vp.image())
    assert c[0] > c[1] > c[2] + 40
    win.undo_action.trigger()  # one undo step restores the whole old material
    assert doc.scene.objects[0].material.kd == pytest.approx([0.8, 0.3, 0.2])

    # Shininess slider drag: many ticks, one undo step, the lobe follows
    sl = win.material_panel.shininess
    sl.drag_started.emit()
    for v in (30.0, 60.0, 200.0):
        sl.box.setValue(v)
    sl.drag_finished.emit()
    assert doc.scene.objects[0].material.shininess == 200.0
    win.lobe.flush()
    assert win.lobe.shininess == 200.0
    n_undo = len(doc._undo)
    win.undo_action.trigger()
    assert doc.scene.objects[0].material.shininess == 20.0 and len(doc._undo) == n_undo - 1

    # Light: Ia to zero with ka kept -> the unlit side goes black
    img = vp.image()
    dark = (~covered(img, (0, 0, 0))) & mask0  # nothing yet: ambient lifts every pixel
    assert dark.sum() == 0
    win.light_panel.colors["ambient"].channels.set_value([0, 0, 0])
    win.light_panel.colors["ambient"].channels.value_changed.emit([0.0, 0.0, 0.0])
    assert doc.scene.light.ambient == [0.0, 0.0, 0.0]
    assert covered(vp.image()).sum() < mask0.sum() - 50

    # Light type: directional from behind the sphere -> the front goes dark
    win.light_panel.direction.set_value([0, 0, 1])
    win.light_panel.direction.value_changed.emit([0.0, 0.0, 1.0])
    win.light_panel.type.setCurrentText("directional")
    assert doc.scene.light.type == "directional"
    assert centre(vp.image()).max() < 5
    win.light_panel.type.setCurrentText("point")

    # Transform: scale x 1.2 -> the silhouette (depth coverage) gets wider, not taller
    vp.render_now()
    mask0 = read_coverage(vp.interactor.ren_win)
    win.transform_panel.scale.boxes[0].setValue(1.2)
    assert doc.scene.objects[0].transform.scale == [1.2, 1.0, 1.0]
    cols = lambda m: np.nonzero(m.any(axis=0))[0]  # noqa: E731
    rows = lambda m: np.nonzero(m.any(axis=1))[0]  # noqa: E731
    vp.render_now()
    wide = read_coverage(vp.interactor.ren_win)
    assert np.ptp(cols(wide)) > 1.08 * np.ptp(cols(mask0))
    assert abs(np.ptp(rows(wide)) - np.ptp(rows(mask0))) <= 3
    # the readout: M, det, and the angle errors of both normal matrices
    win.transform_panel.update_errors()
    assert "det(M) = 1.2" in win.transform_panel.readout.text()
    err = win.transform_panel.last_errors
    assert err["model"] > 5.0 and err["inverse-transpose"] < 1e-6
    # the same numbers as `vislight normals` reports for this object
    from vislight.core.transforms import object_matrix
    from vislight.normals.computed import Surface
    from vislight.normals.diagnostics import object_report

    obj = doc.scene.objects[0]
    rep = object_report(vp.view.objects[0].mesh, Surface.of(obj), object_matrix(obj))
    for mode in ("model", "inverse-transpose"):
        assert err[mode] == pytest.approx(rep["normal_matrix"][mode]["angle_error_deg"]["max"])
    win.transform_panel.reset_button.click()
    assert doc.scene.objects[0].transform.scale == [1.0, 1.0, 1.0]

    # Scene: radius and resolution
    win.scene_panel.radius.setValue(0.3)
    assert doc.scene.objects[0].radius == 0.3
    assert covered(vp.image()).sum() < 0.5 * covered(img).sum()
    win.scene_panel.resolution.setValue(8)
    assert vp.view.triangles < 200 and vp.view.objects[0].resolution == 8
    win.scene_panel.auto.setChecked(True)  # "auto": the panel shows what the view chose
    assert doc.scene.objects[0].resolution == "auto"
    chosen = vp.view.objects[0].resolution
    assert chosen >= 3 and win.scene_panel.chosen.text() == f"(chose {chosen})"
    win.scene_panel.auto.setChecked(False)
    assert doc.scene.objects[0].resolution == chosen

    # Normals panel: the scene's [arrows] table drives the arrows overlay
    before = vp.image()
    win.normals_panel.show_arrows.setChecked(True)
    win.normals_panel.which.setCurrentText("both")
    assert doc.scene.arrows.show and doc.scene.arrows.which == "both"
    after = vp.image()
    assert win.arrows is not None and win.arrows.count > 10  # 8 segments: few vertices
    assert "arrows" in win.normals_panel.count.text()
    assert np.mean(np.any(after != before, axis=2)) > 0.002  # the arrows are drawn
    win.normals_panel.show_arrows.setChecked(False)
    assert np.abs(vp.image().astype(int) - before.astype(int)).max() <= 1


def test_a_rejected_edit_is_reported_and_the_model_kept(gui_window):  # noqa: F811
    win = gui_window()
    before = win.doc.scene
    # a torus whose tube is larger than its radius is invalid
    win.scene_panel.shape.setCurrentText("torus")
    win.scene_panel.tube_radius.setValue(0.9)
    assert win.doc.scene.objects[0].tube_radius != 0.9
    assert "tube_radius" in win.last_error
    assert win.statusBar().currentMessage().startswith("error:")
    assert before.objects[0].shape == "sphere"


def test_shading_scope_edits_the_object_override(gui_window):  # noqa: F811
    win = gui_window()
    sp = win.shading_panel
    sp.scope.setCurrentText("this object")
    sp.interpolation.setCurrentText("flat")
    assert win.doc.scene.objects[0].shading.interpolation == "flat"
    assert win.doc.scene.shading.interpolation == "fragment"
    # flat faces: neighbouring pixels inside one facet are equal; few distinct colours
    img = win.viewport.image()
    inside = img[covered(img)]
    assert len(np.unique(inside, axis=0)) < 0.5 * inside.shape[0]
    assert any("flat shading" in w for w in win.metrics_panel.warnings.text().split("\n"))


def test_keys_in_the_view_do_not_close_or_restyle_it(gui_window, qtbot):  # noqa: F811
    from PySide6 import QtCore

    win = gui_window()
    vp = win.viewport
    before = vp.image()
    for key in (QtCore.Qt.Key.Key_Q, QtCore.Qt.Key.Key_W, QtCore.Qt.Key.Key_E):
        qtbot.keyClick(vp.interactor, key)
    assert not getattr(vp.interactor, "_closed", False)
    assert vp.view.objects[0].actor.GetProperty().GetRepresentation() == 2  # surface
    assert np.abs(vp.image().astype(int) - before.astype(int)).max() <= 1


def test_load_a_mesh_file_into_the_current_object(gui_window, tmp_path):  # noqa: F811
    import pyvista as pv

    path = tmp_path / "bunny.stl"
    pv.Icosphere(radius=0.45, nsub=3).save(path)
    win = gui_window()
    assert win.scene_panel.load_mesh(str(path))
    obj = win.doc.scene.objects[0]
    assert obj.shape == "mesh" and obj.path == str(path) and obj.normals == "computed"
    assert win.viewport.view.triangles == pv.read(path).n_cells
    assert win.scene_panel.path.text() == str(path)
    assert not win.scene_panel.resolution.isEnabled()
    assert covered(win.viewport.image()).mean() > 0.1
    # a file that is not a mesh: one line naming it; the model and the view keep the last
    # good object
    bad = tmp_path / "bad.stl"
    bad.write_text("not a mesh")
    win.scene_panel.load_mesh(str(bad))
    assert "bad.stl" in win.last_error
    assert win.doc.scene.objects[0].path == str(path)
    assert win.viewport.view.triangles == pv.read(path).n_cells
    # a matrix that flattens the object to a line cannot be lit: the edit is refused
    win.transform_panel.scale.boxes[1].setValue(0.0)  # flat (rank 2) is allowed
    win.transform_panel.scale.boxes[2].setValue(0.0)  # a line (rank 1) is not
    assert "rank 1" in win.last_error
    assert win.doc.scene.objects[0].transform.scale == [1.0, 0.0, 1.0]
    assert win.transform_panel.scale.value() == [1.0, 0.0, 1.0]  # the panel went back
