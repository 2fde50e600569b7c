"""The scene model: loading, validation messages, overrides, saving, the document."""

from __future__ import annotations

import math

import pytest

from vislight.core.errors import SceneError
from vislight.core.resources import SCENES_DIR
from vislight.scene import (
    Scene,
    SceneDocument,
    apply_override,
    load_scene,
    parse_override,
    parse_scene,
    save_scene,
)
from vislight.scene.materials import load_presets

SHIPPED = sorted(SCENES_DIR.glob("*.toml"))


def test_shipped_scenes_exist_and_load():
    names = {p.stem for p in SHIPPED}
    for required in ("default", "three_spheres", "lecture_vs_corrected", "cylinder", "cone", "ellipsoid"):
        assert required in names
    for p in SHIPPED:
        scene = load_scene(p)
        assert scene.objects, p


def test_defaults_match_the_documented_format():
    s = Scene()
    assert s.window.size == [800, 600] and s.window.multisamples == 0
    assert s.camera.view_angle == 30.0
    assert s.shading.model == "phong" and s.shading.interpolation == "fragment"
    assert s.shading.terms == ["ambient", "diffuse", "specular"]
    assert s.shading.normal_matrix == "inverse-transpose"
    assert s.objects[0].material.shininess == 20.0


@pytest.mark.parametrize(
    ("data", "field", "words"),
    [
        ({"light": {"position": [1, 2]}}, "[light].position", "expected 3 numbers, got 2"),
        ({"ligth": {}}, "ligth", 'did you mean "light"'),
        ({"objects": [{"radus": 1}]}, "[[objects]][0].radus", 'did you mean "radius"'),
        ({"shading": {"model": "phongg"}}, "[shading].model", 'did you mean "phong"'),
        ({"objects": [{"material": {"preset": "gld"}}]}, "[[objects]][0].material.preset", '"gold"'),
        ({"objects": [{"resolution": 0}]}, "[[objects]][0].resolution", "3..2048"),
        ({"objects": [{"material": {"shininess": -1}}]}, "[[objects]][0].material.shininess", "greater"),
        ({"objects": [{"radius": math.nan}]}, "[[objects]][0].radius", "finite"),
        ({"window": {"size": [0, 0]}}, "[window].size", "pixels"),
        ({"camera": {"view_up": [0.3, 0.4, 2.5]}}, "[camera].view_up", "parallel"),
        ({"camera": {"position": [0, 0, 0], "focal_point": [0, 0, 0]}}, "[camera].position", "focal"),
        ({"objects": [{"shape": "mesh"}]}, "[[objects]][0].path", "path"),
        ({"objects": [{"material": {"kd": [1, 2, "a"]}}]}, "[[objects]][0].material.kd", "number"),
        ({"shading": {"terms": ["ambient", "glow"]}}, "[shading].terms", "glow"),
        ({"shading": {"interpolation": "gouraud"}}, "[shading].interpolation", '"vertex"'),
        ({"shading": {"normal_matrix": "naive"}}, "[shading].normal_matrix", '"model"'),
    ],
)
def test_errors_name_the_file_and_field(data, field, words):
    with pytest.raises(SceneError) as info:
        parse_scene(data, "scenes/x.toml")
    line = info.value.one_line()
    assert line.startswith(f"scenes/x.toml: {field}: "), line
    assert words in line
    assert "\n" not in line


def test_load_scene_reports_toml_syntax_and_missing_files(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[light\nposition = 1")
    with pytest.raises(SceneError, match="not valid TOML"):
        load_scene(bad)
    with pytest.raises(SceneError, match="no such file"):
        load_scene(tmp_path / "missing.toml")


def test_presets_fill_the_material_and_explicit_keys_win():
    presets = load_presets()
    for name in ("brass", "bronze", "chrome", "copper", "gold", "silver", "pewter", "emerald", "jade",
                 "obsidian", "pearl", "ruby", "turquoise", "red_plastic", "black_rubber"):
        assert name in presets
    s = parse_scene({"objects": [{"material": {"preset": "gold", "shininess": 5.0}}]})
    m = s.objects[0].material
    assert m.kd == presets["gold"]["kd"]
    assert m.shininess == 5.0


def test_override_parses_toml_values_and_validates():
    s = Scene()
    key, value = parse_override("objects.0.resolution=16")
    assert (key, value) == ("objects.0.resolution", 16)
    s2 = apply_override(s, key, value)
    assert s2.objects[0].resolution == 16 and s.objects[0].resolution == 64
    s3 = apply_override(s, *parse_override("shading.interpolation=vertex"))
    assert s3.shading.interpolation == "vertex"
    s4 = apply_override(s, *parse_override("light.position=[0, 1, 2]"))
    assert s4.light.position == [0.0, 1.0, 2.0]
    with pytest.raises(SceneError, match="interpolation"):
        apply_override(s, "shading.interpolation", "gouraud")
    with pytest.raises(SceneError, match="no such"):
        apply_override(s, "objects.3.radius", 1.0)


def test_override_of_a_missing_item_or_section_says_what_there_is():
    s = Scene()
    with pytest.raises(SceneError) as exc:
        apply_override(s, "objects.5.resolution", 16)
    assert exc.value.one_line().endswith("[[objects]][5]: no such item; there is one, index 0")
    with pytest.raises(SceneError, match=r'lihgt: no such field; did you mean "lights"\?'):
        apply_override(s, "lihgt.position", [0, 1, 2])
    with pytest.raises(SceneError, match=r"no such item; there are 3, indices 0\.\.2"):
        apply_override(s, "light.position.3", 1.0)


def test_save_and_load_round_trip(tmp_path):
    for p in SHIPPED:
        s = load_scene(p)
        out = tmp_path / p.name
        save_scene(s, out)
        assert load_scene(out) == s


def test_object_shading_overrides_scene_defaults():
    s = load_scene(SCENES_DIR / "three_spheres.toml")
    assert [s.shading_for(i).interpolation for i in range(3)] == ["flat", "vertex", "fragment"]
    assert all(s.shading_for(i).model == "phong" for i in range(3))


def test_document_edits_emit_and_undo(tmp_path):
    doc = SceneDocument(Scene())
    seen = []
    doc.changed.connect(seen.append)
    doc.set("objects.0.material.shininess", 50.0)
    doc.set("shading.model", "blinn-phong")
    assert seen == ["objects.0.material.shininess", "shading.model"]
    assert doc.dirty
    with pytest.raises(SceneError):
        doc.set("shading.model", "nope")
    assert doc.scene.shading.model == "blinn-phong"  # a bad edit leaves the scene as it was
    assert doc.undo() and doc.scene.shading.model == "phong"
    assert doc.undo() and doc.scene.objects[0].material.shininess == 20.0
    assert not doc.undo()
    assert doc.redo() and doc.scene.objects[0].material.shininess == 50.0
    path = doc.save(tmp_path / "s.toml")
    assert load_scene(path) == doc.scene and not doc.dirty


def test_set_overrides_need_not_come_in_a_valid_order():
    from vislight.cli.common import apply_overrides

    s = Scene()
    # shape = "mesh" alone is invalid (no path); with the path given after it, both go in
    s2 = apply_overrides(s, [("objects.0.shape", "mesh"), ("objects.0.path", "m.ply")])
    assert (s2.objects[0].shape, s2.objects[0].path) == ("mesh", "m.ply")
    # a later override of the same key wins over an earlier one that failed
    s3 = apply_overrides(s, [("objects.0.shape", "mesh"), ("objects.0.path", "m.ply"),
                             ("objects.0.shape", "cone")])
    assert s3.objects[0].shape == "cone"
    # what stays invalid is the first error, named by its own --set
    with pytest.raises(SceneError) as exc:
        apply_overrides(s, [("objects.0.radius", "abc"), ("objects.0.shape", "cone")])
    assert exc.value.one_line().startswith("--set objects.0.radius: [[objects]][0].radius")
    with pytest.raises(SceneError, match="needs a path"):
        apply_overrides(s, [("objects.0.shape", "mesh")])


def test_undo_of_a_preset_brings_back_the_colours_it_filled():
    """A preset edit changes ka, kd, ks and shininess too: Undo restores them all."""
    from vislight.scene import SceneDocument
    from vislight.scene.load import scene_to_dict

    doc = SceneDocument()
    before = scene_to_dict(doc.scene)
    doc.set("objects.0.material.preset", "gold")
    assert doc.get("objects.0.material.shininess") == 51.2
    assert doc.undo() and scene_to_dict(doc.scene) == before
    assert doc.redo() and doc.get("objects.0.material.preset") == "gold"
    assert doc.get("objects.0.material.kd") == [0.75164, 0.60648, 0.22648]
    doc.set("objects.0.material.kd", [1.0, 0.0, 0.0])  # a plain edit: still its own key
    assert doc._undo[-1] == [("objects.0.material.kd", [0.75164, 0.60648, 0.22648],
                              [1.0, 0.0, 0.0])]


def test_a_mesh_object_says_its_normals_are_computed_not_analytic():
    """A mesh has no analytic surface: "analytic" (the shapes' default) was drawn as computed
    normals and shown as "analytic" in the Scene panel; the object now says "computed"."""
    def obj(**kw):
        return parse_scene({"objects": [kw]}).objects[0]

    assert obj(shape="mesh", path="m.ply").normals == "computed"
    assert obj(shape="mesh", path="m.ply", normals="analytic").normals == "computed"
    assert obj(shape="mesh", path="m.ply", normals="file").normals == "file"
    assert obj(shape="sphere").normals == "analytic"
    assert obj(shape="cone", normals="computed").normals == "computed"
