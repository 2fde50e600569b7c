"""User text is data in the GUI: a file name or an object label that looks like HTML shows
as the characters it is, in every label and dialog (Qt renders anything that looks like
rich text as HTML in a QLabel or QMessageBox unless told otherwise)."""

from __future__ import annotations

import pytest

pytestmark = pytest.mark.gui

#: a file name with markup, quotes, a backslash and an emoji (no slash: it is a file name)
MARK = '<b>B<img src="nope.png"> \'q\' """ a\\N 😀'
LABEL = "<i>L</i>&amp;<b>x</b>"
SCENE = f'''[window]
size = [320, 240]

[[objects]]
shape = "sphere"
resolution = 16
label = "{LABEL}"
'''


def _labels_showing(win, text):
    from PySide6 import QtWidgets

    return [lab for lab in win.findChildren(QtWidgets.QLabel) if text in lab.text()]


def _rendered_as_text(label) -> bool:
    from PySide6 import QtCore

    return label.textFormat() == QtCore.Qt.TextFormat.PlainText


def test_names_and_labels_that_look_like_html_show_as_text(gui_window, tmp_path, monkeypatch):
    from PySide6 import QtWidgets

    path = tmp_path / f"{MARK}.toml"
    path.write_text(SCENE)
    win = gui_window(path=path, size=(1200, 800), hide=())
    win.doc.set("objects.0.material.shininess", 55.0)  # unsaved: the dialogs name the file
    win.render_all()
    QtWidgets.QApplication.processEvents()
    shown = _labels_showing(win, "<i>L</i>") + _labels_showing(win, MARK)
    assert shown, "no label shows the object's label or the file name: nothing was checked"
    for lab in shown:
        assert _rendered_as_text(lab), f"{lab.objectName() or lab}: {lab.text()!r} is rich text"

    boxes = []

    def fake_exec(box):
        boxes.append(box)
        return QtWidgets.QMessageBox.StandardButton.Cancel

    monkeypatch.setattr(QtWidgets.QMessageBox, "exec", fake_exec)
    assert win.maybe_save("open another scene") is False  # Cancel keeps the edit
    win._ask_restore_dialog(type("Rec", (), {"source": path, "saved_at": 0.0})())
    assert len(boxes) == 2
    for box in boxes:
        texts = [lab for lab in box.findChildren(QtWidgets.QLabel) if MARK in lab.text()]
        assert texts, [lab.text() for lab in box.findChildren(QtWidgets.QLabel)]
        for lab in texts:
            assert _rendered_as_text(lab), f"dialog label {lab.text()!r} is rich text"


def test_the_lessons_question_names_a_hostile_file_as_text(gui_window, tmp_path, monkeypatch):
    """Reset / Next in the Lessons dock over an edited file asks; the question names the file
    (with a newline, quotes, a backslash, markup and an emoji in it) as the characters it is."""
    from PySide6 import QtWidgets

    name = f"{MARK}\nline two"
    path = tmp_path / f"{name}.toml"
    path.write_text(SCENE)
    win = gui_window(path=path, size=(1200, 800), hide=())
    win.doc.set("objects.0.material.shininess", 55.0)
    boxes = []

    def fake_exec(box):
        boxes.append(box)
        return QtWidgets.QMessageBox.StandardButton.Cancel

    monkeypatch.setattr(QtWidgets.QMessageBox, "exec", fake_exec)
    win.show_lessons(1)  # asks before the lesson's scene replaces the edited file
    QtWidgets.QApplication.processEvents()
    assert win.doc.path == path and win.doc.dirty  # Cancel kept the user's scene
    assert boxes, "no question was asked"
    for box in boxes:
        texts = [lab for lab in box.findChildren(QtWidgets.QLabel) if MARK in lab.text()]
        assert texts and any("line two" in lab.text() for lab in texts)
        for lab in texts:
            assert _rendered_as_text(lab), f"dialog label {lab.text()!r} is rich text"


def test_a_hostile_data_array_name_is_data(gui_window, tmp_path):
    """A mesh file whose array's name holds markup, quotes, a backslash, a newline and an
    emoji: the "colour by" combo lists the name as it is, choosing it colours the mesh,
    and the scene file saved keeps the name as a TOML string."""
    import tomllib

    import pyvista as pv

    name = 'el<b>ev</b> "q" \'\'\' a\\N\nline 😀'
    mesh = pv.Icosphere(radius=0.5, nsub=3)
    mesh.point_data[name] = mesh.points[:, 2]
    path = tmp_path / "mesh.vtk"  # (VTK's XML writer does not escape a name's quotes)
    mesh.save(path)
    scene = tmp_path / "s.toml"
    scene.write_text('[window]\nsize = [320, 240]\n[[objects]]\nshape = "mesh"\n'
                     'path = "mesh.vtk"\n')
    win = gui_window(path=scene)
    combo = win.scene_panel.data_colors.scalars
    texts = [combo.itemText(i) for i in range(combo.count())]
    assert name in texts, texts
    before = win.viewport.image()
    combo.setCurrentIndex(texts.index(name))
    assert win.doc.scene.objects[0].scalars == name
    assert (win.viewport.image() != before).any()  # coloured by it
    out = tmp_path / "saved.toml"
    assert win.save_file(out)
    assert tomllib.loads(out.read_text())["objects"][0]["scalars"] == name


def test_a_mesh_file_with_a_hostile_name_loads_and_shows_as_text(gui_window, tmp_path):
    """Markup, quotes, a backslash, an emoji and a newline in a mesh file's name: loaded,
    drawn, its angle errors computed, and every label that names it shows the characters."""
    import pyvista as pv

    path = tmp_path / f"{MARK}\nline two.ply"
    pv.Sphere(radius=0.4, theta_resolution=20, phi_resolution=16).save(path)
    win = gui_window(size=(1200, 800), hide=())
    assert win.scene_panel.load_mesh(str(path))
    assert win.doc.scene.objects[0].path == str(path)
    assert win.viewport.view.triangles > 0
    win.transform_panel.update_errors()
    assert "no exact surface" in win.transform_panel.errors.text()
    shown = _labels_showing(win, MARK)
    assert shown, "no label shows the mesh file's name: nothing was checked"
    for lab in shown:
        assert _rendered_as_text(lab), f"{lab.text()!r} is rich text"
