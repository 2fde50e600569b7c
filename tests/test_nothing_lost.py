"""Nothing lost: atomic saves, broken files never overwritten, unsaved work kept on exit."""

from __future__ import annotations

import errno
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from vislight.core.errors import SceneError
from vislight.scene import Scene, SceneDocument, autosave, load_scene, parse_scene, save_scene
from vislight.scene import load as load_module


@pytest.fixture
def scene():
    return parse_scene({"window": {"size": [200, 150]}, "objects": [{"radius": 0.3}]})


@pytest.fixture
def recovery(tmp_path, monkeypatch):
    folder = tmp_path / "recovery"
    monkeypatch.setenv(autosave.ENV, str(folder))
    return folder


class _FailingFile:
    """Writes the first few bytes of what it is given, then fails like a full disk."""

    def __init__(self, f):
        self.f = f

    def write(self, text):
        self.f.write(text[:7])
        self.f.flush()
        raise OSError(errno.ENOSPC, "No space left on device")

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.f.close()


def test_failure_mid_write_keeps_the_old_file(tmp_path, scene, monkeypatch):
    path = tmp_path / "s.toml"
    save_scene(scene, path)
    before = path.read_bytes()
    from vislight.core import atomic_write

    def failing_open(*args, **kwargs):
        return _FailingFile(open(*args, **kwargs))

    monkeypatch.setattr(atomic_write, "open", failing_open, raising=False)
    bigger = parse_scene({"objects": [{"radius": 0.4}, {"shape": "cone"}]})
    with pytest.raises(OSError, match="s.toml: cannot write: no space left"):
        save_scene(bigger, path)
    assert path.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.toml"], "a temporary file was left"


@pytest.mark.parametrize("error", [OSError(errno.EXDEV, "cross-device"), KeyboardInterrupt()])
def test_failed_rename_keeps_the_old_file(tmp_path, scene, monkeypatch, error):
    path = tmp_path / "s.toml"
    save_scene(scene, path)
    before = path.read_bytes()

    def fail(*_args):
        raise error

    monkeypatch.setattr(load_module.os, "replace", fail)
    with pytest.raises(type(error)):
        save_scene(parse_scene({}), path)
    assert path.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["s.toml"]


def test_killed_while_saving_leaves_a_whole_file(tmp_path):
    """A process killed (SIGKILL) in the middle of saving leaves one of the whole versions."""
    path = tmp_path / "s.toml"
    code = (
        "import sys\n"
        "from vislight.scene import parse_scene, save_scene\n"
        "a = parse_scene({'objects': [{'radius': 0.1 * (i + 1)} for i in range(40)]})\n"
        "b = parse_scene({'objects': [{'shape': 'cone'}]})\n"
        "save_scene(a, sys.argv[1]); print('ready', flush=True)\n"
        "while True:\n"
        "    save_scene(b, sys.argv[1]); save_scene(a, sys.argv[1])\n"
    )
    proc = subprocess.Popen([sys.executable, "-c", code, str(path)], stdout=subprocess.PIPE)
    try:
        assert proc.stdout.readline().strip() == b"ready"
        time.sleep(0.3)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
    assert len(load_scene(path).objects) in (1, 40)


def test_a_file_that_fails_to_load_is_never_overwritten(tmp_path, scene):
    path = tmp_path / "mine.toml"
    broken = b'[camera]\nview_angle = 30\n[[objects]]\nshape = "sphear"  # one typo\n'
    path.write_bytes(broken)
    with pytest.raises(SceneError) as info:
        load_scene(path)
    assert "[[objects]][0].shape" in info.value.one_line()
    with pytest.raises(SceneError, match="not overwritten") as info:
        save_scene(scene, path)
    assert info.value.one_line().startswith(f"{path}: [[objects]][0].shape: not overwritten")
    assert path.read_bytes() == broken
    save_scene(scene, path, overwrite_invalid=True)  # asked for explicitly
    assert load_scene(path) == scene


def test_document_save_over_a_broken_file_keeps_both(tmp_path, scene):
    target = tmp_path / "notes.toml"
    target.write_text("not a scene at all = = =\n")
    doc = SceneDocument(scene)
    doc.set("objects.0.radius", 0.25)
    with pytest.raises(SceneError):
        doc.save(target)
    assert target.read_text() == "not a scene at all = = =\n"
    assert doc.dirty and doc.path is None  # the work is still there, still unsaved
    assert doc.save(tmp_path / "other.toml") == tmp_path / "other.toml"
    assert load_scene(tmp_path / "other.toml").objects[0].radius == 0.25


def test_valid_files_are_still_overwritten(tmp_path, scene):
    path = tmp_path / "s.toml"
    save_scene(parse_scene({}), path)
    save_scene(scene, path)
    assert load_scene(path) == scene


# -- autosave ------------------------------------------------------------------------------

def test_unsaved_scene_is_kept_and_offered_back(tmp_path, recovery, scene):
    source = tmp_path / "work.toml"
    save_scene(scene, source)
    doc = SceneDocument.open(source)
    doc.set("objects.0.material.shininess", 77.0)
    kept = autosave.keep_document(doc)  # the app exits
    assert kept is not None and kept.parent == recovery
    assert load_scene(source).objects[0].material.shininess != 77.0  # the file is untouched
    offers = autosave.pending()  # the next start
    assert len(offers) == 1
    offer = offers[0]
    assert offer.source == source.absolute() and offer.scene == doc.scene
    assert "unsaved changes to" in offer.describe() and str(source) in offer.describe()
    autosave.discard(offer)
    assert autosave.pending() == []


def test_a_saved_document_leaves_no_recovery(tmp_path, recovery, scene):
    source = tmp_path / "work.toml"
    save_scene(scene, source)
    doc = SceneDocument.open(source)
    doc.set("objects.0.radius", 0.2)
    autosave.keep_document(doc)
    doc.save()
    assert autosave.keep_document(doc) is None
    assert autosave.pending() == []


def test_each_source_has_its_own_slot(tmp_path, recovery, scene):
    a = autosave.keep(scene, tmp_path / "a.toml")
    time.sleep(0.01)
    b = autosave.keep(parse_scene({}), None)
    assert a != b
    offers = autosave.pending()
    assert [o.path for o in offers] == [b, a]  # newest first
    assert offers[1].source == (tmp_path / "a.toml").absolute() and offers[0].source is None


def test_a_broken_recovery_is_moved_aside_not_deleted(recovery, scene):
    path = autosave.keep(scene, None)
    path.write_text("[[[ garbage")
    assert autosave.pending() == []
    aside = [p for p in recovery.iterdir() if p.name.endswith(".broken")]
    assert any(p.read_text() == "[[[ garbage" for p in aside)
    assert autosave.keep(scene, None) == path  # the slot works again
    assert len(autosave.pending()) == 1


def test_recovery_dir_is_the_user_state_folder_not_the_cache(monkeypatch, tmp_path):
    """Cache cleaners purge ~/.cache; a recovery is the user's work: the state folder."""
    monkeypatch.delenv(autosave.ENV, raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))
    if sys.platform.startswith("linux"):
        assert autosave.recovery_dir() == tmp_path / "state" / "vislight" / "recovery"
    assert "cache" not in autosave.recovery_dir().parts
    monkeypatch.setenv(autosave.ENV, str(tmp_path / "x"))
    assert autosave.recovery_dir() == Path(tmp_path / "x")


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="XDG folders")
def test_recoveries_an_older_version_kept_in_the_cache_are_moved_over(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))
    old = tmp_path / "cache" / "vislight" / "recovery"
    monkeypatch.setenv(autosave.ENV, str(old))  # written where 0.x wrote it
    autosave.keep(Scene(), tmp_path / "work.toml")
    monkeypatch.delenv(autosave.ENV)
    kept = autosave.pending()
    assert [r.source for r in kept] == [tmp_path / "work.toml"]
    assert kept[0].path.parent == tmp_path / "state" / "vislight" / "recovery"
    assert not list(old.glob("*.toml"))  # moved, not copied: offered once
