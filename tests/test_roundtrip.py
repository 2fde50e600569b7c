"""Saving into a hand-written scene file changes only what was edited (tomlkit round trip)."""

from __future__ import annotations

import os
import stat

from vislight.scene import SceneDocument, load_scene
from vislight.scene.roundtrip import save_round_trip

HAND_WRITTEN = """\
# my lecture scene: the highlight on a gold sphere
[window]
size = [400, 300]

[light]
position = [1.0, 2.0, 4.0]   # above and to the right

[[objects]]
shape = "sphere"
label = "gold"
material = { preset = "gold" }

[[objects]]
shape = "torus"
center = [1.2, 0.0, 0.0]
"""


def _changed_lines(a: str, b: str) -> list[tuple[str, str]]:
    la, lb = a.splitlines(), b.splitlines()
    assert len(la) == len(lb), (a, b)
    return [(x, y) for x, y in zip(la, lb) if x != y]


def test_one_edit_changes_one_line_and_keeps_comments_and_mode(tmp_path):
    path = tmp_path / "lecture.toml"
    path.write_text(HAND_WRITTEN)
    os.chmod(path, 0o640)
    doc = SceneDocument.open(path)
    doc.set("objects.0.material.shininess", 80.0)
    doc.save()
    text = path.read_text()
    assert _changed_lines(HAND_WRITTEN, text) == [
        ('material = { preset = "gold" }', 'material = { preset = "gold" , shininess = 80.0}')
    ] or _changed_lines(HAND_WRITTEN, text)[0][1].count("shininess = 80.0") == 1
    assert len(_changed_lines(HAND_WRITTEN, text)) == 1
    assert "# above and to the right" in text and text.startswith("# my lecture scene")
    assert stat.S_IMODE(path.stat().st_mode) == 0o640
    assert load_scene(path) == doc.scene

    doc.set("light.position", [0.0, 3.0, 4.0])
    doc.save()
    lines = _changed_lines(HAND_WRITTEN, path.read_text())
    assert ("position = [1.0, 2.0, 4.0]   # above and to the right",
            "position = [0.0, 3.0, 4.0]   # above and to the right") in lines
    assert len(lines) == 2


def test_a_value_the_file_left_out_goes_into_its_table(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text(HAND_WRITTEN)
    doc = SceneDocument.open(path)
    doc.set("shading.interpolation", "vertex")  # no [shading] table in the file
    doc.set("objects.1.resolution", 24)
    doc.save()
    text = path.read_text()
    assert HAND_WRITTEN.splitlines()[0] in text
    assert "[shading]" in text and 'interpolation = "vertex"' in text
    assert "resolution = 24" in text
    assert len(text) < len(HAND_WRITTEN) + 80  # not the whole scene spelled out
    assert load_scene(path) == doc.scene


def test_adding_and_removing_objects_keeps_the_untouched_tables(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text(HAND_WRITTEN)
    doc = SceneDocument.open(path)
    objs = doc.get("objects")
    doc.set("objects", [objs[1]])  # the gold sphere goes
    doc.save()
    text = path.read_text()
    assert 'preset = "gold"' not in text and "# above and to the right" in text
    assert 'shape = "torus"\ncenter = [1.2, 0.0, 0.0]' in text  # its own table, as written
    assert load_scene(path) == doc.scene
    doc.set("objects", [*doc.get("objects"), dict(objs[0], center=[-1.0, 0.0, 0.0])])
    doc.save()
    assert load_scene(path) == doc.scene


def test_a_new_file_is_written_whole_with_one_line_vectors(tmp_path):
    doc = SceneDocument()
    out = tmp_path / "new.toml"
    save_round_trip(doc.scene, out)
    text = out.read_text()
    assert "center = [0.0, 0.0, 0.0]" in text
    assert load_scene(out) == doc.scene
    umask = os.umask(0)
    os.umask(umask)
    assert stat.S_IMODE(out.stat().st_mode) == 0o666 & ~umask
