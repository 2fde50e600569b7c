"""Light fields a light's type ignores: a one-line warning, and the GUI resets them.

A point light with a spot's ``spot_cutoff``, ``spot_exponent`` or ``direction``, a
directional light with ``attenuation``: the picture does not show them
(``tests/test_ignored_values.py`` pins that), so the file says something it does not do;
in OpenGL a cut-off on a positional light would even make it a spot. Every command warns
(``warning: FILE: [light].spot_cutoff, ...: ignored by a point light ...``), the GUI keeps the
warning in its message log, and switching a light's type in the GUI puts back the defaults
of the fields the new type ignores, as one undo step.
"""

from __future__ import annotations

import pytest

from vislight.rendering.preflight import load_checked

POINT_WITH_CONE = """[window]
size = [200, 150]
[light]
type = "point"
spot_cutoff = 12.0
spot_exponent = 60.0
direction = [1.0, 0.0, 0.0]
[[objects]]
resolution = 16
"""

DIRECTIONAL_ATTENUATED = """[[lights]]
type = "directional"
attenuation = [1.0, 0.5, 0.0]
[[lights]]
[[objects]]
resolution = 16
"""


def test_a_point_light_with_a_cone_warns_in_one_line_naming_the_fields(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text(POINT_WITH_CONE)
    _, warnings = load_checked(path)
    assert len(warnings) == 1, warnings
    w = warnings[0]
    assert w.startswith("[light].spot_cutoff, .spot_exponent, .direction: ignored by a point "
                        "light"), w
    assert 'set type = "spot" to make it a spot' in w and "\n" not in w


def test_a_directional_light_with_attenuation_warns_naming_the_light(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text(DIRECTIONAL_ATTENUATED)
    _, warnings = load_checked(path)
    assert warnings == [warnings[0]] and warnings[0].startswith(
        "[[lights]][0].attenuation: ignored by a directional light"), warnings
    assert 'set type = "point" or "spot"' in warnings[0]


def test_defaults_and_used_fields_say_nothing(tmp_path):
    """A saved file holds every field; defaults, and a spot's cone, are no news."""
    path = tmp_path / "s.toml"
    path.write_text('[[lights]]\ntype = "point"\nspot_cutoff = 180.0\nspot_exponent = 0.0\n'
                    '[[lights]]\ntype = "spot"\ndirection = [0.0, 0.0, -1.0]\n'
                    'spot_cutoff = 20.0\nattenuation = [1.0, 0.1, 0.0]\n'
                    '[[lights]]\ntype = "directional"\nattenuation = [1.0, 0.0, 0.0]\n'
                    '[[objects]]\nresolution = 16\n')
    assert load_checked(path)[1] == []


def test_a_set_override_that_adds_an_ignored_field_warns_too(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text("[[objects]]\nresolution = 16\n")
    _, warnings = load_checked(path, ["light.spot_cutoff=10"])
    assert len(warnings) == 1 and ".spot_cutoff: ignored by a point light" in warnings[0]


def test_the_shipped_scenes_have_no_ignored_fields():
    from vislight.core.resources import SCENES_DIR

    for path in sorted(SCENES_DIR.glob("*.toml")):
        assert load_checked(path)[1] == [], path


def test_the_command_line_prints_it_as_a_warning_and_goes_on(tmp_path, capfd):
    """``vislight paraview`` (no OpenGL): the warning line, the file named, exit 0."""
    from vislight.cli import main

    path = tmp_path / "s.toml"
    path.write_text(POINT_WITH_CONE)
    assert main(["paraview", str(path), "-o", str(tmp_path / "p.py")]) == 0
    err = capfd.readouterr().err
    assert f"warning: {path}: [light].spot_cutoff, .spot_exponent, .direction: ignored by a " \
           "point light" in err, err


@pytest.mark.gui
def test_switching_a_lights_type_resets_what_the_new_type_ignores(gui_window, tmp_path):
    from test_lights_gui import TWO

    win = gui_window(TWO)
    panel, doc = win.light_panel, win.doc
    panel.list.setCurrentRow(1)
    spot = doc.scene.lights[1].model_dump()
    steps = len(doc._undo)
    panel.type.setCurrentText("point")
    li = doc.scene.lights[1]
    assert li.type == "point"
    assert (li.spot_cutoff, li.spot_exponent, li.direction) == (180.0, 0.0, [-0.5, -0.4, -1.0])
    assert li.position == spot["position"] and li.diffuse == spot["diffuse"]  # kept
    assert len(doc._undo) == steps + 1  # one undo step ...
    win.undo_action.trigger()
    assert doc.scene.lights[1].model_dump() == spot  # ... that brings the cone back
    # to directional: the attenuation goes; back to a spot: a 30 degree cone
    doc.set("lights.0.attenuation", [1.0, 0.3, 0.0])
    panel.list.setCurrentRow(0)
    panel.type.setCurrentText("directional")
    assert doc.scene.lights[0].attenuation == [1.0, 0.0, 0.0]
    panel.type.setCurrentText("spot")
    assert doc.scene.lights[0].spot_cutoff == 30.0
    # what the GUI saves loads without a warning
    panel.list.setCurrentRow(1)
    panel.type.setCurrentText("point")
    out = tmp_path / "saved.toml"
    win.save_file(out)
    assert load_checked(out)[1] == []


@pytest.mark.gui
def test_the_gui_keeps_the_load_warning_in_its_message_log(gui_window, qtbot, tmp_path):
    from vislight_ui.app import make_window

    path = tmp_path / "s.toml"
    path.write_text(POINT_WITH_CONE)
    win = gui_window()
    assert win.open_file(path, ask=False)
    want = f"{path}: [light].spot_cutoff, .spot_exponent, .direction: ignored by a point light"
    assert any(t.startswith(want) for t in win.message_log.texts("warning")), \
        win.message_log.texts()
    # at start-up too (``vislight gui s.toml``), not only on stderr
    first = make_window(str(path), (800, 500))
    qtbot.addWidget(first, before_close_func=lambda w: setattr(w, "ask_on_close", False))
    assert any(t.startswith(want) for t in first.message_log.texts("warning")), \
        first.message_log.texts()
    first.ask_on_close = False
    first.close()
