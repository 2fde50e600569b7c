"""Nothing lost in the GUI: unsaved edits are asked about, kept on exit and offered back."""

from __future__ import annotations

import os
import time

import pytest
from gui_support import GUI_SCENE, answer_dialog

from vislight.scene import autosave, load_scene

pytestmark = pytest.mark.gui

SCENE_TEXT = """\
# a hand-written scene
[window]
size = [320, 240]

[camera]
position = [0.0, 0.0, 2.6]

[[objects]]
shape = "sphere"   # the only object
resolution = 24
"""


def _scene_file(tmp_path, name="mine.toml"):
    path = tmp_path / name
    path.write_text(SCENE_TEXT)
    return path


def test_open_over_unsaved_edits_asks_save_discard_cancel(gui_window, tmp_path):
    win = gui_window()
    other = _scene_file(tmp_path, "other.toml")
    win.doc.set("objects.0.radius", 0.3)
    seen = []
    answer_dialog("Cancel", seen)
    assert not win.open_file(other)  # cancelled: the edits stay
    text, detail, default = seen[0]
    assert "untitled scene has unsaved changes" in text and "other.toml" in text
    assert default == "Save"  # Enter keeps the work
    assert win.doc.scene.objects[0].radius == 0.3 and win.doc.dirty and win.doc.can_undo
    # Discard: the other scene opens
    answer_dialog("Discard")
    assert win.open_file(other)
    assert win.doc.path == other and win.doc.scene.objects[0].resolution == 24
    # Save: the edits go into the file first, then the other file opens
    win.doc.set("objects.0.radius", 0.35)
    answer_dialog("Save")
    assert win.open_file(_scene_file(tmp_path, "third.toml"))
    assert load_scene(other).objects[0].radius == 0.35
    assert "# the only object" in other.read_text()


def test_new_and_recent_files_ask_too(gui_window, tmp_path):
    path = _scene_file(tmp_path)
    win = gui_window(path=path)
    win._add_recent(path)
    win.doc.set("objects.0.radius", 0.3)
    seen = []
    answer_dialog("Cancel", seen)
    win.recent_menu.actions()[0].trigger()
    assert "mine.toml has unsaved changes" in seen[0][0]
    assert win.doc.scene.objects[0].radius == 0.3
    answer_dialog("Cancel", seen)
    assert not win.new_scene()
    assert "A new scene replaces them" in seen[1][0]
    answer_dialog("Discard")
    assert win.new_scene()
    assert win.doc.path is None and not win.doc.dirty
    assert win.windowTitle().startswith("untitled")


def test_quit_asks_and_cancel_keeps_the_window(gui_window, tmp_path, qtbot):
    win = gui_window()
    win.doc.set("objects.0.radius", 0.3)
    seen = []
    answer_dialog("Cancel", seen)
    win.close()
    assert win.isVisible() and "Quitting vislight replaces them" in seen[0][0]
    answer_dialog("Discard")
    win.close()
    assert not win.isVisible()
    assert autosave.pending() == []  # discarded means discarded


def test_unsaved_edits_are_kept_when_the_session_ends_and_restored(gui_window):
    win = gui_window()
    win.doc.set("objects.0.material.shininess", 77.0)
    win.ask_on_close = False  # the session ends (logout, a crash minus the last minute)
    win.close()
    kept = autosave.pending()
    assert len(kept) == 1 and kept[0].scene.objects[0].material.shininess == 77.0

    win2 = gui_window()
    asked = []
    assert win2.offer_recovery(ask=lambda r: asked.append(r.describe()) or True)
    assert "untitled" in asked[0]
    assert win2.doc.scene.objects[0].material.shininess == 77.0 and win2.doc.dirty
    assert autosave.pending() == []  # offered once


def test_an_untitled_recovery_stays_untitled_when_a_file_is_opened(gui_window, tmp_path):
    """`vislight gui FILE` with an untitled recovery: restoring it never puts it under FILE."""
    from vislight.scene import parse_scene

    autosave.keep(parse_scene(dict(GUI_SCENE, objects=[{"radius": 0.2}])), None)
    path = _scene_file(tmp_path)
    win = gui_window(path=path)
    text, detail = win.restore_question(autosave.pending()[0])
    assert "untitled" in text and str(path) in detail  # names what it replaces
    seen = []
    answer_dialog("Restore", seen)
    assert win.offer_recovery()
    assert seen[0][2] == "Restore"  # the default button keeps the work
    assert win.doc.path is None and win.doc.scene.objects[0].radius == 0.2
    assert win.windowTitle().startswith("untitled *")
    before = path.read_text()
    # Ctrl+S asks where (a dialog); the file stays as it was
    win.save_file(tmp_path / "restored.toml")
    assert path.read_text() == before and load_scene(tmp_path / "restored.toml").objects[0].radius == 0.2


def test_a_recovery_of_a_file_saved_since_is_not_offered(gui_window, tmp_path):
    win = gui_window()
    win.doc.set("objects.0.radius", 0.4)
    assert win.keep_unsaved() is not None  # the minute timer kept the untitled work
    assert win.save_file(tmp_path / "s.toml")  # Save As: the work is in s.toml now
    win.ask_on_close = False
    win.close()
    assert autosave.pending() == []

    # a recovery of a file that was saved (by anyone) after it was kept
    path = _scene_file(tmp_path)
    autosave.keep(load_scene(path), path)
    later = time.time() + 5
    os.utime(path, (later, later))
    assert autosave.pending() == []


def test_a_declined_recovery_is_forgotten(gui_window):
    win = gui_window()
    win.doc.set("objects.0.radius", 0.3)
    win.ask_on_close = False
    win.close()
    win2 = gui_window()
    assert not win2.offer_recovery(ask=lambda r: False)
    assert win2.doc.scene.objects[0].radius == 0.5 and autosave.pending() == []


def test_open_refuses_what_the_cli_refuses_and_the_log_keeps_it(gui_window, tmp_path, qtbot):
    from PySide6 import QtCore

    bad = tmp_path / "light_on_surface.toml"
    bad.write_text('[light]\nposition = [0.5, 0.0, 0.0]\n[[objects]]\nshape = "sphere"\n')
    win = gui_window()
    before = win.doc.scene
    assert not win.open_file(bad)
    assert win.doc.scene is before
    assert "light" in win.last_error
    win.statusBar().clearMessage()  # the status bar forgets; the log does not
    assert any("light_on_surface.toml" in m for m in win.message_log.texts("error"))
    assert win.log_button.text() == "1 message"
    assert not win.docks["Messages"].isVisible()
    qtbot.mouseClick(win.log_button, QtCore.Qt.MouseButton.LeftButton)
    assert win.docks["Messages"].isVisible()
    assert "light_on_surface.toml" in win.message_log.list.item(0).text()


def test_file_dialogs_open_in_the_scenes_folder(gui_window, tmp_path, monkeypatch):
    from PySide6 import QtWidgets

    folder = tmp_path / "lecture"
    folder.mkdir()
    win = gui_window(path=_scene_file(folder))
    asked = []
    monkeypatch.setattr(QtWidgets.QFileDialog, "getOpenFileName",
                        lambda *a: asked.append(a[2]) or ("", ""))
    monkeypatch.setattr(QtWidgets.QFileDialog, "getSaveFileName",
                        lambda *a: asked.append(a[2]) or ("", ""))
    win._on_open_click()
    win._on_save_as_click()
    win._on_export_view_click()
    assert asked == [str(folder), str(folder / "mine.toml"), str(folder)]


def test_a_removed_working_folder_breaks_no_dialog(gui_window, tmp_path, monkeypatch):
    """The working folder deleted while the app runs: the file dialogs open in the home
    folder and an untitled scene's mesh folder is a path, not an exception in a slot."""
    import os
    from pathlib import Path

    win = gui_window()
    win.doc.path = None  # an untitled scene: its folders are the working folder's
    gone = tmp_path / "gone"
    gone.mkdir()
    here = os.getcwd()
    os.chdir(gone)
    try:
        gone.rmdir()
        assert win.dialog_dir() == str(Path.home())
        assert win.dialog_dir("scene.toml") == str(Path.home() / "scene.toml")
        assert win.doc.base_dir == Path(".")
        win.doc.set("objects.0.radius", 0.3)  # an edit still goes through, drawn
        assert win.doc.get("objects.0.radius") == 0.3
    finally:
        os.chdir(here)
