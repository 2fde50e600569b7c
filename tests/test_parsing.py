"""Parsing the user's words: ASCII digits only, one key=value per --set, booleans are booleans."""

from __future__ import annotations

import pytest

from vislight.core.errors import SceneError
from vislight.scene import parse_override, parse_scene

BOOLEANS = ["lights.0.enabled", "lighting.local_viewer", "objects.0.visible", "arrows.show",
            "arrows.color_by_error"]


def _at(key: str, value):
    """A scene dict with ``value`` at the dotted ``key``."""
    head, *rest = key.split(".")
    if head in ("lights", "objects"):
        return {head: [{rest[1]: value}]}
    return {head: {rest[0]: value}}


@pytest.mark.parametrize("key", BOOLEANS)
@pytest.mark.parametrize("value", ["off", "on", "yes", "true", 1, 0, 1.0])
def test_a_boolean_field_takes_only_true_or_false(key, value):
    with pytest.raises(SceneError, match="valid boolean"):
        parse_scene(_at(key, value))


@pytest.mark.parametrize("key", BOOLEANS)
def test_true_and_false_are_taken(key):
    for value in (True, False):
        parse_scene(_at(key, value))


@pytest.mark.parametrize("text", ["objects.0.radius=0.3\n[camera]\nview_angle = 5",
                                  "objects.0.radius=0.3\r\nlight.x=1", "a\n.b=1"])
def test_one_key_value_per_set(text):
    with pytest.raises(SceneError, match="one key=value per --set"):
        parse_override(text)


@pytest.mark.render
def test_unicode_digits_are_no_index_and_no_number(tmp_path, capsys, monkeypatch):
    from vislight.cli import main

    (tmp_path / "s.toml").write_text("[window]\nsize = [40, 30]\n[[objects]]\nresolution = 8\n")
    out = str(tmp_path / "o.png")
    assert main(["render", str(tmp_path / "s.toml"), "-o", out, "--set", "objects.².radius=1"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no such item" in err and "internal" not in err
    for name, value in (("VISLIGHT_MAX_TRIANGLES", "²"), ("VISLIGHT_MEMORY_AVAILABLE", "³")):
        monkeypatch.setenv(name, value)
        assert main(["render", str(tmp_path / "s.toml"), "-o", out]) == 0, capsys.readouterr()
        monkeypatch.delenv(name)
