"""Nothing lost in the GUI: unsaved edits are kept on exit and offered back on start."""

from __future__ import annotations

import pytest
from gui_support import gui_window  # noqa: F401 - the fixture

from vislight.scene import autosave

pytestmark = pytest.mark.gui


def test_unsaved_edits_are_kept_on_exit_and_restored(gui_window, tmp_path):  # noqa: F811
    win = gui_window()
    win.doc.set("objects.0.material.shininess", 77.0)
    assert win.doc.dirty
    win.close()
    kept = autosave.pending()
    assert len(kept) == 1 and kept[0].scene.objects[0].material.shininess == 77.0

    win2 = gui_window()
    asked = []
    assert win2.offer_recovery(ask=lambda r: asked.append(r.describe()) or True)
    assert "untitled" in asked[0]
    assert win2.doc.scene.objects[0].material.shininess == 77.0 and win2.doc.dirty
    assert autosave.pending() == []  # offered once


def test_a_saved_scene_leaves_no_recovery_and_a_declined_one_is_forgotten(gui_window, tmp_path):  # noqa: F811
    win = gui_window()
    win.doc.set("objects.0.radius", 0.4)
    assert win.save_file(tmp_path / "s.toml")
    win.close()
    assert autosave.pending() == []

    win = gui_window()
    win.doc.set("objects.0.radius", 0.3)
    win.close()
    win2 = gui_window()
    assert not win2.offer_recovery(ask=lambda r: False)
    assert win2.doc.scene.objects[0].radius == 0.5 and autosave.pending() == []


def test_open_refuses_what_the_cli_refuses(gui_window, tmp_path):  # noqa: F811
    bad = tmp_path / "light_on_surface.toml"
    bad.write_text('[light]\nposition = [0.5, 0.0, 0.0]\n[[objects]]\nshape = "sphere"\n')
    win = gui_window()
    before = win.doc.scene
    assert not win.open_file(bad)
    assert win.doc.scene is before
    assert "light" in win.last_error

