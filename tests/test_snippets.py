"""User shader snippets: a compile error is one ShaderError with the line; the last good stays."""

from __future__ import annotations

import pytest

from vislight.core.errors import ShaderError
from vislight.rendering.snippets import parse_compile_log

MESA_LOG = """\
ERROR: In vtkShaderProgram.cxx, line 1282
238:   fragOutput0 = vec4(clamp(vlColor, 0.0, 1.0), opacity);
239:
240:   // user snippet
241:   float x = 1.0;
242:   fragOutput0.rgb = vec3(1.0) * nope;
ERROR: In vtkShaderProgram.cxx, line 1283
vtkShaderProgram (0x55): 0:242(32): error: `nope' undeclared
0:242(20): error: operands to arithmetic operators must be numeric
"""


def test_parse_mesa_log():
    errors = parse_compile_log(MESA_LOG)
    assert [(e.line, e.message) for e in errors] == [
        (2, "'nope' undeclared"),
        (2, "operands to arithmetic operators must be numeric"),
    ]


def test_parse_other_drivers_and_errors_outside_the_snippet():
    nvidia = "240:   // user snippet\n0(243) : error C1008: undefined variable \"nope\"\n"
    assert [(e.line, e.message) for e in parse_compile_log(nvidia)] == [
        (3, 'undefined variable "nope"')
    ]
    outside = "240:   // user snippet\n0:12(3): error: syntax error\n"
    assert parse_compile_log(outside)[0].line is None
    assert parse_compile_log("nothing here") == []


@pytest.fixture
def view():
    from vislight.rendering.scene_view import SceneView
    from vislight.scene import parse_scene

    v = SceneView(parse_scene({
        "window": {"size": [200, 150]},
        "objects": [{"resolution": 16}, {"center": [0.9, 0, 0], "radius": 0.2, "resolution": 8}],
    }))
    yield v
    v.close()


@pytest.mark.render
def test_snippet_compiles_fails_and_keeps_the_last_good(view, capfd):
    from vislight.rendering.snippets import SnippetSlot

    before = view.image()[75, 100].tolist()
    slot = SnippetSlot(view)
    slot.set("fragOutput0.rgb = vec3(0.0, 1.0, 0.0);")
    assert view.image()[75, 100].tolist() == [0, 255, 0] != before
    builds = view.builds.builds
    with pytest.raises(ShaderError) as info:
        slot.set("float x = 1.0;\nfragOutput0.rgb = vec3(x) * undefinedThing;")
    line = info.value.one_line()
    assert line.startswith("snippet: line 2: 'undefinedThing' undeclared"), line
    assert "\n" not in line
    assert view.image()[75, 100].tolist() == [0, 255, 0], "the last good snippet is gone"
    assert slot.good == "fragOutput0.rgb = vec3(0.0, 1.0, 0.0);"
    assert view.builds.builds == builds
    captured = capfd.readouterr()
    assert captured.err == "" and captured.out == "", "VTK printed the failure"


@pytest.mark.render
@pytest.mark.parametrize("bad", ["}", "fragOutput0 = ;", "#version 100", "void main() {}"])
def test_hostile_snippets_are_errors(view, bad, capfd):
    from vislight.rendering.snippets import SnippetSlot

    slot = SnippetSlot(view)
    reference = view.image()
    with pytest.raises(ShaderError):
        slot.set(bad)
    assert (view.image() == reference).all()
    assert capfd.readouterr().err == ""


@pytest.mark.render
def test_snippet_survives_a_rebuild_and_clears(view):
    from vislight.rendering.snippets import SnippetSlot

    plain = view.image()[75, 100].tolist()
    slot = SnippetSlot(view)
    slot.set("fragOutput0.rgb = vec3(1.0, 0.0, 1.0);")
    view.set_scene(view.scene, "")  # new actors
    assert view.image()[75, 100].tolist() == [255, 0, 255]
    slot.clear()
    assert view.image()[75, 100].tolist() == plain
