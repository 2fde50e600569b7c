"""The Lessons dock: a lesson's scene in the window, tasks ticked from the document, progress."""

from __future__ import annotations

import pytest

from vislight.lessons import load_lessons
from vislight.scene import scene_to_dict

pytestmark = pytest.mark.gui

LESSONS = load_lessons()


def _ticks(panel) -> list[bool]:
    return [b.isChecked() for b in panel.task_boxes]


def test_every_task_is_ticked_in_the_dock_when_done_through_the_document(gui_window):
    win = gui_window()
    win.ask_unsaved = lambda text: "discard"  # Reset over the solved tasks' edits
    for lesson in LESSONS:
        assert win.show_lessons(lesson.number)
        panel = win.lessons
        assert panel.lesson.id == lesson.id
        assert scene_to_dict(win.doc.scene) == scene_to_dict(lesson.scene())
        assert win.doc.path is None, "Save must not write over the lesson file"
        assert _ticks(panel) == [False] * len(lesson.tasks), lesson.id
        for i, task in enumerate(lesson.tasks):
            panel.reset()
            assert not _ticks(panel)[i]
            for key, value in task.solution:
                win.doc.set(key, value)
            panel.flush()  # what the 120 ms timer does after the edits
            assert _ticks(panel)[i], task.id
        panel.reset()
        assert _ticks(panel) == [False] * len(lesson.tasks)
        assert all(t.id in panel.done_tasks() for t in lesson.tasks)
    assert "Lessons done: 12 of 12" in panel.progress.text()


def test_ticks_follow_edits_undo_and_the_timer(gui_window, qtbot):
    win = gui_window()
    win.show_lessons(7)
    panel = win.lessons
    assert "15.0°" in panel.live.text()  # half-width at n = 20: acos(2^(-1/20))
    win.doc.set("objects.0.material.shininess", 60.0)
    qtbot.waitUntil(lambda: _ticks(panel)[0], timeout=3000)
    assert "8.7°" in panel.live.text()
    win.doc.undo()
    qtbot.waitUntil(lambda: not _ticks(panel)[0], timeout=3000)
    assert "done before" in panel.task_labels[0].text()
    assert "Tasks done: 1 of 3" in panel.progress.text()


def test_next_previous_reset_and_remembered_lesson(gui_window):
    win = gui_window()
    win.ask_unsaved = lambda text: "discard"
    win.show_lessons(4)
    panel = win.lessons
    # n.l at the middle (0, 0, 0.5), light at (0.3, 0.6, 3): 2.5 / |(0.3, 0.6, 2.5)| = 0.966
    assert "0.966" in panel.live.text()
    win.doc.set("light.position", [0.0, 0.0, -3.0])
    panel.flush()
    assert "-1.000" in panel.live.text()
    panel.reset()
    assert win.doc.scene.light.position == [0.3, 0.6, 3.0]
    panel.next()
    assert panel.lesson.number == 5 and win.doc.scene.objects[0].shading.model == "lecture"
    panel.previous()
    panel.previous()
    assert panel.lesson.number == 3 and len(win.doc.scene.objects) == 3
    assert panel.remembered_lesson() == 3
    assert panel.chooser.currentIndex() == 2
    assert not panel.prev_button.isEnabled() or panel.lesson.number > 1


def test_the_live_formula_follows_the_probe(gui_window):
    win = gui_window(size=(1040, 500))
    win.show_lessons(4)
    panel = win.lessons
    win.render_all()
    assert "middle" in panel.live_title.text()
    w, h = win.viewport.interactor.ren_win.GetSize()
    win.probe.set_active(True)
    res = win.probe.pick(w // 2, h // 2)
    assert res is not None
    win.render_all()
    panel.update_formula()
    assert "probed point" in panel.live_title.text()
    ndl = float(res.normal @ res.l / (res.normal @ res.normal) ** 0.5)
    assert f"{ndl:.3f}" in panel.live.text()


def test_a_lesson_does_not_silently_replace_unsaved_work(gui_window):
    win = gui_window()
    win.doc.set("objects.0.radius", 0.3)
    assert win.doc.dirty
    asked = []
    win.ask_unsaved = lambda text: asked.append(text) or "cancel"
    assert not win.show_lessons(2)
    assert asked and win.doc.scene.objects[0].radius == 0.3
    assert "Lesson 2's scene replaces them" in asked[0]
    win.ask_unsaved = lambda text: "discard"
    assert win.show_lessons(2)
    # an unedited lesson scene is replaced without asking
    win.ask_unsaved = lambda text: pytest.fail("asked about an unedited lesson scene")
    assert win.show_lessons(3)


def _scene_file(tmp_path, name="ellipsoid.toml"):
    path = tmp_path / name
    path.write_text('[camera]\nposition = [0.0, 0.0, 2.6]\n\n[[objects]]\nshape = "sphere"\n'
                    'resolution = 24\n[objects.transform]\nscale = [1.0, 0.6, 0.6]\n')
    return path


def _click(qtbot, button):
    from PySide6 import QtCore

    assert button.isVisible() and button.isEnabled(), button.text()
    qtbot.mouseClick(button, QtCore.Qt.MouseButton.LeftButton)


def _undo(qtbot, win, redo=False):
    """Ctrl+Z (Ctrl+Shift+Z: redo) typed into the window."""
    from PySide6 import QtCore

    mods = QtCore.Qt.KeyboardModifier.ControlModifier
    if redo:
        mods |= QtCore.Qt.KeyboardModifier.ShiftModifier
    qtbot.keyClick(win, QtCore.Qt.Key.Key_Z, mods)


def test_reset_over_an_edited_file_asks_keeps_a_copy_and_is_one_undo_step(gui_window, qtbot,
                                                                           tmp_path):
    """Issue 25: "Reset the scene" replaced an opened, edited file without a question."""
    from vislight.scene import autosave

    path = _scene_file(tmp_path)
    win = gui_window()
    assert win.show_lessons(4)
    panel = win.lessons
    assert win.open_file(path)  # the lesson's scene was unedited: nothing to ask
    win.doc.set("objects.0.radius", 0.3)
    assert win.windowTitle().startswith("ellipsoid.toml *")
    asked = []
    win.ask_unsaved = lambda text: asked.append(text) or "cancel"
    _click(qtbot, panel.reset_button)
    assert len(asked) == 1 and "ellipsoid.toml has unsaved changes" in asked[0]
    assert win.doc.path == path and win.doc.scene.objects[0].radius == 0.3
    assert autosave.pending() == []
    win.ask_unsaved = lambda text: asked.append(text) or "discard"
    _click(qtbot, panel.reset_button)
    assert scene_to_dict(win.doc.scene) == scene_to_dict(LESSONS[3].scene())
    assert win.doc.path is None and panel.scene_loaded
    kept = autosave.pending()  # Discard keeps a recovery copy of the replaced edits
    assert [(k.source, k.scene.objects[0].radius) for k in kept] == [(path, 0.3)]
    assert win.keep_unsaved() is None  # the lesson's clean scene: its copy stays
    assert len(autosave.pending()) == 1
    # one undo step: back to the edited file, still unsaved; once more, the file as saved
    _undo(qtbot, win)
    assert win.doc.path == path and win.doc.scene.objects[0].radius == 0.3
    assert win.windowTitle().startswith("ellipsoid.toml *")
    panel.flush()
    assert not panel.scene_loaded and "another scene" in panel.progress.text()
    _undo(qtbot, win)
    assert win.windowTitle().startswith("ellipsoid.toml - ")
    assert not win.doc.dirty


def test_next_previous_and_reset_inside_a_lesson_ask_and_undo(gui_window, qtbot):
    """Edits to a lesson's scene: Next / Previous / the chooser / Reset ask, Undo brings them."""
    win = gui_window()
    assert win.show_lessons(4)
    panel = win.lessons
    win.doc.set("light.position", [0.0, 2.0, 3.0])
    answers = []
    win.ask_unsaved = lambda text: answers.append(text) or "cancel"
    _click(qtbot, panel.next_button)
    assert panel.lesson.number == 4 and win.doc.scene.light.position == [0.0, 2.0, 3.0]
    panel.chooser.activated.emit(6)  # lesson 7 chosen in the combo box
    assert panel.lesson.number == 4 and panel.chooser.currentIndex() == 3
    _click(qtbot, panel.reset_button)
    assert win.doc.scene.light.position == [0.0, 2.0, 3.0]
    assert len(answers) == 3 and "The lesson's own scene replaces them" in answers[2]
    assert all("Undo" in a for a in answers)  # the question says Discard is not lost
    win.ask_unsaved = lambda text: "discard"
    _click(qtbot, panel.next_button)
    assert panel.lesson.number == 5
    _undo(qtbot, win)  # lesson 4's edited scene, and lesson 4 in the dock
    assert win.doc.scene.light.position == [0.0, 2.0, 3.0]
    assert panel.lesson.number == 4 and panel.scene_loaded
    _click(qtbot, panel.reset_button)
    assert win.doc.scene.light.position == [0.3, 0.6, 3.0]
    _undo(qtbot, win)
    assert win.doc.scene.light.position == [0.0, 2.0, 3.0]
    _click(qtbot, panel.prev_button)
    assert panel.lesson.number == 3
    _undo(qtbot, win)
    assert panel.lesson.number == 4 and win.doc.scene.light.position == [0.0, 2.0, 3.0]


def test_keeping_the_scene_leaves_a_working_lessons_dock(gui_window, qtbot):
    """Issue 25: "No" to the lesson's question left an empty dock whose Next did nothing."""
    win = gui_window()
    win.doc.set("objects.0.radius", 0.3)
    win.ask_unsaved = lambda text: "cancel"
    assert not win.show_lessons(2)
    panel = win.lessons
    assert win.doc.scene.objects[0].radius == 0.3
    assert panel.lesson.number == 2 and LESSONS[1].title["en"] in panel.text.toPlainText()
    assert panel.reset_button.text() == "Load the lesson's scene"
    assert not any(_ticks(panel)) and "another scene" in panel.progress.text()
    asked = []
    win.ask_unsaved = lambda text: asked.append(text) or "discard"
    _click(qtbot, panel.next_button)
    assert asked and panel.lesson.number == 3 and panel.scene_loaded
    assert scene_to_dict(win.doc.scene) == scene_to_dict(LESSONS[2].scene())
    assert panel.reset_button.text() == "Reset the scene"


def test_undoing_back_to_the_saved_scene_clears_the_star(gui_window, qtbot, tmp_path):
    from gui_support import type_value

    win = gui_window(path=_scene_file(tmp_path))
    assert win.windowTitle().startswith("ellipsoid.toml - ")
    type_value(qtbot, win.scene_panel.radius, "0.3")
    type_value(qtbot, win.scene_panel.radius, "0.35")
    assert win.windowTitle().startswith("ellipsoid.toml * ")
    _undo(qtbot, win)
    assert win.windowTitle().startswith("ellipsoid.toml * ")
    _undo(qtbot, win)
    assert win.doc.scene.objects[0].radius == 0.5
    assert win.windowTitle().startswith("ellipsoid.toml - ")
    _undo(qtbot, win, redo=True)  # unsaved again
    assert win.windowTitle().startswith("ellipsoid.toml * ")


def test_lesson_number_out_of_range_is_one_line(capsys):
    from vislight_ui.main import main

    assert main(["lesson", "13"]) == 2
    err = capsys.readouterr().err.strip()
    assert err == "error: --lesson: no lesson 13; there are lessons 1..12"


def test_lesson_screenshots_in_both_languages(tmp_path):
    """``vislight lesson N --screenshot`` (as the docs make them), English and Croatian."""
    import os
    import subprocess
    import sys

    import numpy as np
    from PIL import Image

    shots = {}
    for lang in ("en", "hr"):
        out = tmp_path / f"lesson4.{lang}.png"
        cmd = [sys.executable, "-m", "vislight_ui.main", "lesson", "4", "--screenshot", str(out),
               "--lang", lang, "--size", "1200x800"]
        env = {**os.environ, "HOME": str(tmp_path)}  # the user's settings stay untouched
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120, env=env)
        assert proc.returncode == 0, proc.stderr
        assert proc.stdout.strip() == f"wrote {out}"
        shots[lang] = np.asarray(Image.open(out).convert("RGB"))
    en, hr = shots["en"], shots["hr"]
    assert en.shape == hr.shape == (800, 1200, 3)
    for img in (en, hr):
        assert img.std() > 20, "a window, not a blank picture"
    assert (np.abs(en.astype(int) - hr.astype(int)).max(axis=2) > 40).mean() > 0.005, \
        "the Croatian window reads differently"


def test_a_task_reads_the_shading_the_view_draws(gui_window, qtbot):
    """Issue 25: with the Shading scope on "this object" a met task stayed unticked."""
    from gui_support import choose
    from PySide6 import QtCore

    win = gui_window()
    assert win.show_lessons(8)
    panel, sp = win.lessons, win.shading_panel
    win.docks["Shading"].raise_()
    choose(qtbot, sp.scope, "this object")  # as an earlier lesson left it
    for term in ("diffuse", "specular"):
        qtbot.mouseClick(sp.terms[term], QtCore.Qt.MouseButton.LeftButton,
                         pos=QtCore.QPoint(6, 8))
    scene = win.doc.scene
    assert scene.shading_for(0).terms == ["ambient"] and scene.shading.terms != ["ambient"]
    panel.flush()
    assert _ticks(panel)[1], "the view shows the ambient term alone"
    # the terms back (the same scope): the task is no longer met
    qtbot.mouseClick(sp.terms["diffuse"], QtCore.Qt.MouseButton.LeftButton,
                     pos=QtCore.QPoint(6, 8))
    panel.flush()
    assert not _ticks(panel)[1]


def test_show_me_does_each_task_in_one_undo_step(gui_window, qtbot):
    """Every task of every lesson: a real click on its "show me" ticks it; one Undo unticks
    it and brings back the scene before."""
    from PySide6 import QtCore

    win = gui_window()
    win.ask_unsaved = lambda text: "discard"
    for lesson in LESSONS:
        assert win.show_lessons(lesson.number)
        panel = win.lessons
        win.lessons_dock.raise_()
        assert len(panel.show_buttons) == len(lesson.tasks)
        for i, task in enumerate(lesson.tasks):
            panel.reset()
            before = scene_to_dict(win.doc.scene)
            assert not _ticks(panel)[i]
            button = panel.show_buttons[i]
            qtbot.mouseClick(button, QtCore.Qt.MouseButton.LeftButton)
            assert _ticks(panel)[i], (lesson.id, task.id)
            win.undo_action.trigger()
            panel.flush()
            assert scene_to_dict(win.doc.scene) == before, task.id
            assert not _ticks(panel)[i], task.id
