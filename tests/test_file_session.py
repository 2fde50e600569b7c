"""The window's file rules without a window: vislight.session.FileSession.

Every rule about not losing work (ask before replacing it, discard forgets only what the
session kept, Open and New are undo steps, Save As cancelled saves nothing, no file the
scene reads is overwritten) is checked here with callbacks in place of the dialogs.
"""

from __future__ import annotations

import pytest

from vislight.core.errors import OutputError, SceneError
from vislight.scene import SceneDocument, autosave, save_scene
from vislight.scene.schema import Scene
from vislight.session import FileSession, Question, RecentFiles


def _session(doc, answers, **kw):
    asked: list[Question] = []

    def ask(q):
        asked.append(q)
        return answers.pop(0)

    return FileSession(doc, ask=ask, **kw), asked


def _edited(tmp_path, name="work.toml"):
    path = tmp_path / name
    save_scene(Scene(), path)
    doc = SceneDocument.open(path)
    doc.set("objects.0.radius", 0.3)
    return doc, path


def test_nothing_unsaved_asks_nothing(tmp_path):
    save_scene(Scene(), tmp_path / "a.toml")
    s, asked = _session(SceneDocument.open(tmp_path / "a.toml"), [])
    assert s.maybe_save("Opening b.toml") and asked == []


def test_cancel_keeps_the_edit_and_the_question_names_the_file(tmp_path):
    doc, path = _edited(tmp_path)
    s, asked = _session(doc, ["cancel"])
    assert s.maybe_save("Opening b.toml") is False
    assert doc.dirty and doc.get("objects.0.radius") == 0.3
    assert asked == [Question("Opening b.toml", path, False)]


def test_save_answer_writes_the_file_then_goes_on(tmp_path):
    doc, path = _edited(tmp_path)
    s, _ = _session(doc, ["save"])
    assert s.maybe_save("A new scene") and not doc.dirty
    assert "0.3" in path.read_text()


def test_untitled_save_asks_where_and_a_cancelled_save_as_saves_nothing(tmp_path):
    doc = SceneDocument()
    doc.set("objects.0.radius", 0.3)
    s, _ = _session(doc, ["save"], save_as=lambda: None)
    assert s.maybe_save("Quitting") is False and doc.dirty  # cancelled: nothing replaced
    target = tmp_path / "named.toml"
    s2, _ = _session(doc, ["save"], save_as=lambda: target)
    assert s2.maybe_save("Quitting") and target.exists() and doc.path == target


def test_discard_forgets_this_sessions_copies_only(tmp_path):
    doc, path = _edited(tmp_path)
    other = autosave.keep(Scene(), tmp_path / "other.toml")  # another window's work
    s, _ = _session(doc, ["discard"])
    assert s.keep_unsaved() is not None
    assert s.maybe_save("A new scene")
    assert doc.dirty  # still the document's own truth: the new scene replaces it next
    left = [r.source for r in autosave.pending()]
    assert left == [tmp_path / "other.toml"] and other.exists()


def test_discard_on_quitting_keeps_nothing_on_the_way_out(tmp_path):
    doc, path = _edited(tmp_path)
    s, _ = _session(doc, ["discard"])
    s.keep_unsaved()
    assert s.maybe_save("Quitting", leaving=True) and not doc.dirty
    assert s.keep_unsaved() is None and autosave.pending() == []


def test_discard_for_a_lesson_keeps_a_copy_of_its_own(tmp_path):
    doc, path = _edited(tmp_path)
    s, asked = _session(doc, ["discard"])
    assert s.maybe_save("Lesson 3's scene", keep=True)
    assert asked[0].keep
    kept = autosave.pending()
    assert [r.source for r in kept] == [path] and kept[0].scene.objects[0].radius == 0.3
    assert kept[0].path.stem.endswith("-replaced")


def test_a_broken_file_raises_before_anything_is_asked(tmp_path):
    doc, path = _edited(tmp_path)
    bad = tmp_path / "bad.toml"
    bad.write_text("[light]\nposition = [1, 2]\n")
    s, asked = _session(doc, [])
    with pytest.raises(SceneError, match="bad.toml"):
        s.open(bad)
    assert asked == [] and doc.path == path and doc.get("objects.0.radius") == 0.3


def test_open_and_new_are_one_undo_step_each(tmp_path):
    doc, path = _edited(tmp_path)
    other = tmp_path / "other.toml"
    save_scene(Scene(objects=[{"shape": "torus"}]), other)
    recent: dict = {}
    s, _ = _session(doc, ["discard", "cancel"],
                    recent=RecentFiles(lambda: recent.get("r"), lambda v: recent.update(r=v)))
    opened = s.open(other)
    assert opened is not None and doc.path == other and doc.scene.objects[0].shape == "torus"
    assert recent["r"] == [str(other.resolve())]
    assert doc.undo()  # the edited work is back, with its file, still unsaved
    assert doc.path == path and doc.get("objects.0.radius") == 0.3 and doc.dirty
    assert s.new() is False  # asked again (the work is unsaved again): cancelled
    assert doc.redo() and doc.path == other and not doc.dirty
    assert s.new() and doc.path is None
    assert doc.undo() and doc.path == other


def test_save_forgets_the_recovery_of_the_work(tmp_path):
    doc, path = _edited(tmp_path)
    s, _ = _session(doc, [])
    s.keep_unsaved()
    assert [r.source for r in autosave.pending()] == [path]
    s.save()
    assert autosave.pending() == []


def test_nothing_the_scene_reads_can_be_the_save_target(tmp_path):
    mesh = tmp_path / "part.stl"
    mesh.write_bytes(b"solid x\nendsolid x\n")
    lesson = tmp_path / "lesson.toml"
    lesson.write_text("# a lesson\n")
    doc = SceneDocument(Scene(objects=[{"shape": "mesh", "path": str(mesh)}]))
    s, _ = _session(doc, [], extra_inputs=lambda: [lesson])
    assert s.input_files() == [mesh, lesson]
    for target in (mesh, lesson):
        before = target.read_bytes()
        with pytest.raises(OutputError):
            s.save(target)
        assert target.read_bytes() == before


def test_restore_and_decline(tmp_path):
    doc, path = _edited(tmp_path)
    s, _ = _session(doc, [])
    s.keep_unsaved()
    fresh = SceneDocument()
    s2, _ = _session(fresh, [])
    rec = s2.pending_recovery()
    assert rec is not None and rec.source == path
    s2.restore(rec)
    assert fresh.path == path and fresh.dirty and fresh.get("objects.0.radius") == 0.3
    assert s2.pending_recovery() is None
    s.keep_unsaved()
    s2.decline(s2.pending_recovery())
    assert s2.pending_recovery() is None


def test_recent_files_survive_a_broken_stored_value(tmp_path):
    box = {"r": str(tmp_path / "one.toml")}  # QSettings gives a lone string for a 1-list
    r = RecentFiles(lambda: box["r"], lambda v: box.update(r=v), limit=3)
    assert r.files() == [str(tmp_path / "one.toml")]
    for i in range(5):
        r.add(tmp_path / f"{i}.toml")
    assert r.files() == [str((tmp_path / f"{i}.toml").resolve()) for i in (4, 3, 2)]
    box["r"] = None
    assert r.files() == []


def test_a_shipped_scene_is_never_written(tmp_path):
    """File > Open example then Save: Save asks where (as Save As); the shipped file stays."""
    from vislight.core.resources import SCENES_DIR

    shipped = SCENES_DIR / "cone.toml"
    before = shipped.read_bytes()
    doc = SceneDocument.open(shipped)
    doc.set("objects.0.radius", 0.3)
    asked = []
    s, _ = _session(doc, [], save_as=lambda: asked.append(1) or None)
    assert s.save() is None and asked == [1]  # Save asked where; cancelled: nothing written
    with pytest.raises(OutputError, match="shipped with vislight"):
        s.save(shipped)  # Save As onto it: refused in one line
    mine = tmp_path / "my_cone.toml"
    s2, _ = _session(doc, [], save_as=lambda: mine)
    assert s2.save() == mine and "0.3" in mine.read_text()
    assert shipped.read_bytes() == before
