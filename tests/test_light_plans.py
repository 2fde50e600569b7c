"""The programs written for a scene's model and lights against the programs for any lights.

A view draws with the program written for each object's model and the kinds of its lights
(``VL_MODEL``, ``VL_LIGHT_PLAN`` in ``lighting.glsl``: no loop, each light lit by the code
its kind needs); an interactive view (the GUI's) opens a scene with the written ones and
draws a later edit that needs a new one with the loop over any lights until the edits
pause. The oracle tests (POV-Ray, fixed-function GL, the exact reference) run on the
written programs, since an offscreen view draws with them from its first frame; these
tests hold the programs for any lights to the same pictures, so both are checked against
the oracles.

Which bug each would catch: a light kind lit by the wrong code (a directional light's unit
vector in the wrong column, a spot's cone dropped, an ambient counted twice or not at all
when it moves into the base colour), a model constant that does not match ``vlModel``, the
lambert program's dropped highlight, a plan that does not follow an edit.
"""

from __future__ import annotations

import numpy as np
import pytest

from vislight.core.resources import SCENES_DIR
from vislight.rendering.shader import installed, program_defines
from vislight.scene import apply_override, load_scene, parse_scene
from vislight.scene.uniforms import light_plan, plan_of, program_for

pytestmark = pytest.mark.render

#: one of each kind, with ambient colours (a directional light's moves into the base colour)
KINDS = [
    {"type": "directional", "direction": [-0.3, -0.5, -1.0], "diffuse": [0.5, 0.4, 0.3],
     "specular": [0.6, 0.6, 0.5], "ambient": [0.2, 0.1, 0.0]},
    {"type": "point", "position": [1.5, 1.2, 2.0], "attenuation": [0.6, 0.1, 0.05],
     "diffuse": [0.3, 0.6, 0.4], "ambient": [0.0, 0.1, 0.2]},
    {"type": "spot", "position": [-1.2, 0.8, 1.6], "direction": [1.2, -0.8, -1.6],
     "spot_cutoff": 20.0, "spot_exponent": 6.0, "diffuse": [0.3, 0.5, 0.9],
     "ambient": [0.1, 0.1, 0.1]},
    {"type": "directional", "direction": [0.4, 0.2, -1.0], "diffuse": [0.2, 0.2, 0.4]},
]


def _both(render, scene, **kw) -> tuple[np.ndarray, np.ndarray, list, list]:
    """``scene`` drawn as the GUI draws an edit: with the programs for any lights, then
    (after the pause) with the written ones.

    The interactive view opens the scene with no light on (its first frame builds that
    written program and the four loop programs); turning the scene's lights on is then an
    edit, drawn at once with a loop program.
    """
    _, view = render(apply_override(scene, "lights", []), interactive=True, **kw)
    view.set_scene(scene, "lights")
    before = view.image().astype(int)
    loops = [installed(oa.actor)[0] for oa in view.objects]
    assert view.plans_pending and view.build_plans()
    after = view.image().astype(int)
    planned = [installed(oa.actor)[0] for oa in view.objects]
    return before, after, loops, planned


@pytest.mark.parametrize("name", sorted(p.stem for p in SCENES_DIR.glob("*.toml")))
def test_each_shipped_scene_is_the_same_picture_with_its_written_program(name, render):
    scene = load_scene(SCENES_DIR / f"{name}.toml")
    w, h = scene.window.size
    k = 240 / max(w, h)
    before, after, loops, planned = _both(
        render, apply_override(scene, "window.size", [int(w * k), int(h * k)]),
        base_dir=SCENES_DIR)
    assert all(":" not in p for p in loops) and all(":" in p for p in planned), (loops, planned)
    assert before.max() > 60
    d = np.abs(before - after)
    assert d.max() <= 1 and d.mean() < 0.01, (name, d.max(), d.mean())


@pytest.mark.parametrize("model", ["lambert", "phong", "blinn-phong", "lecture"])
@pytest.mark.parametrize("interpolation", ["flat", "vertex", "fragment"])
def test_every_model_and_kind_of_light_is_the_same_picture(model, interpolation, render):
    scene = parse_scene({
        "window": {"size": [160, 120]}, "lights": KINDS,
        "lighting": {"global_ambient": [0.1, 0.1, 0.1]},
        "shading": {"model": model, "interpolation": interpolation},
        "objects": [{"resolution": 40, "material": {"ka": [0.3, 0.4, 0.5], "kd": [0.7, 0.5, 0.3],
                                                    "ks": [0.9, 0.9, 0.9], "shininess": 30}}],
    })
    before, after, loops, planned = _both(render, scene)
    base = "phong" if interpolation == "fragment" else "gouraud_flat"
    assert loops == [f"{base}_spot"] and planned == [f"{base}:{model}:dpsd"]
    assert before.max() > 60
    d = np.abs(before - after)
    assert d.max() <= 1 and d.mean() < 0.02, (d.max(), d.mean())


def test_the_directional_ambient_is_in_the_base_colour_once(render):
    """Ambient only, from two directional lights: E = Ga*ka + sum A_i, by hand.

    ka = 0.5, Ga = 0.1, the lights' ambients 0.2 and 0.3 (red): 0.5 * (0.1 + 0.2 + 0.3) =
    0.3, so 76.5/255 everywhere on the sphere, in both programs.
    """
    lights = [{"type": "directional", "direction": [0, 0, -1], "ambient": [0.2, 0, 0]},
              {"type": "directional", "direction": [1, 0, -1], "ambient": [0.3, 0, 0]}]
    scene = parse_scene({"window": {"size": [80, 60]}, "lights": lights,
                         "lighting": {"global_ambient": [0.1, 0.0, 0.0]},
                         "shading": {"terms": ["ambient"]},
                         "objects": [{"resolution": 24, "material": {"ka": [0.5, 0, 0]}}]})
    before, after, _, planned = _both(render, scene)
    assert planned == ["phong:phong:dd"]
    for img in (before, after):
        red = img[..., 0][img[..., 0] > 0]
        assert red.size > 500 and set(np.unique(red)) <= {76, 77}, np.unique(red)


def test_the_plan_follows_the_edits_and_no_light_on_is_a_plan_too(render):
    scene = parse_scene({"window": {"size": [80, 60]}, "lights": KINDS[:2],
                         "objects": [{"resolution": 24}]})
    _, view = render(scene)  # an offscreen view: the written program at once
    assert installed(view.objects[0].actor)[0] == "phong:phong:dp"
    for key, value, program in [
        ("lights.0.type", "point", "phong:phong:pp"),
        ("shading.model", "blinn-phong", "phong:blinn-phong:pp"),
        ("shading.interpolation", "vertex", "gouraud_flat:blinn-phong:pp"),
        ("lights.1.enabled", False, "gouraud_flat:blinn-phong:p"),
        ("lights.0.enabled", False, "gouraud_flat:blinn-phong:"),
    ]:
        view.set_scene(apply_override(view.scene, key, value), key)
        img = view.image()
        assert installed(view.objects[0].actor)[0] == program, key
    assert img.max() <= 1  # no light on, no ambient: black (the default emission is 0)


def test_plan_names_and_defines():
    spot = {"type": "spot", "position": [0, 0, 2], "direction": [0, 0, -1]}  # no cone: a point
    scene = parse_scene({"lights": [{"type": "directional", "direction": [0, 0, -1]},
                                    {**spot, "spot_cutoff": 30.0}, spot,
                                    {"position": [1, 1, 1], "enabled": False}]})
    assert light_plan(scene.lights) == "dsp"
    assert plan_of(scene, 0) == "phong:dsp"
    assert program_for("flat", plan="lecture:dsp") == "gouraud_flat:lecture:dsp"
    assert program_defines("phong:lambert:dsp") == (
        "#define VL_MODEL 0\n#define VL_LIGHT_PLAN VL_D(0) VL_S(1) VL_P(2)\n")
    for bad in ("phong:gouraud:p", "phong:phong:x", "phong:phong:" + "p" * 9):
        with pytest.raises(ValueError, match="BASE:MODEL:LIGHTS"):
            program_defines(bad)


def test_a_slow_view_builds_the_written_program_in_the_edits_own_frame(render):
    """After a frame of COMPILE_IN_FRAME_MS or more (a big mesh), the compile is a fraction
    of the frame the edit waits for anyway: no second full frame after the pause."""
    from vislight.rendering.scene_view import COMPILE_IN_FRAME_MS

    scene = parse_scene({"window": {"size": [80, 60]}, "objects": [{"resolution": 24}]})
    _, view = render(scene, interactive=True)
    view.set_scene(apply_override(view.scene, "shading.model", "lambert"), "shading.model")
    assert installed(view.objects[0].actor)[0] == "phong" and view.plans_pending
    view.frame_ms.append(COMPILE_IN_FRAME_MS)  # as if the last frame had been that slow
    view.plans_pending = False
    view.set_scene(apply_override(view.scene, "shading.model", "lecture"), "shading.model")
    assert installed(view.objects[0].actor)[0] == "phong:lecture:p"
    assert not view.plans_pending
