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
    from vislight_ui.lessons import attach

    panel = attach(win)
    asked = []
    panel.confirm = lambda: asked.append(1) or False
    assert not panel.show_lesson(2)
    assert asked and win.doc.scene.objects[0].radius == 0.3
    panel.confirm = lambda: True
    assert panel.show_lesson(2)
    # edits of the lesson's own scene are replaced without asking
    win.doc.set("objects.0.radius", 0.4)
    panel.confirm = lambda: pytest.fail("asked about the lesson's own scene")
    assert panel.show_lesson(3)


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
