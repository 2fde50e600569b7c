"""Several lights, spot lights, attenuation, emission, global ambient, the infinite viewer
and two-sided lighting: OpenGL's fixed-function model (OpenGL 2.1, section 2.14.1).

The numpy equations are checked against values derived by hand (each derivation is in the
test); the GLSL against the exact reference and against VTK's own lighting (an
independent implementation of the same attenuation and spot model).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from vislight.core.errors import SceneError
from vislight.core.lighting import LightingParams, shade
from vislight.scene import apply_override, parse_scene

KD = [0.5, 0.4, 0.3]
KS = [0.9, 0.8, 0.7]
KA = [0.2, 0.3, 0.4]


def params(lights, camera=(0.0, 0.0, 5.0), model="phong", lighting=None, **material):
    mat = {"ka": KA, "kd": KD, "ks": KS, "shininess": 10.0, **material}
    s = parse_scene({"camera": {"position": list(camera)}, "lights": lights,
                     "lighting": lighting or {}, "shading": {"model": model},
                     "objects": [{"material": mat}]})
    return LightingParams.from_scene(s, 0)


UP = np.array([[0.0, 0.0, 1.0]])


def at(x, y=0.0, z=0.0):
    return np.array([[x, y, z]], float)


# -- hand-derived values --------------------------------------------------------------------


def test_spot_factor_inside_and_outside_the_cone():
    # a spot at (0, 0, 2) pointing down (-z), cutoff 30 deg, exponent 4, above the plane
    # z = 0 (normal +z). At (x, 0, 0): -l.s = cos(angle) = 2 / sqrt(4 + x^2); the point is
    # inside the cone while atan(x / 2) <= 30 deg, i.e. x <= 2 tan 30 = 1.1547.
    spot = {"type": "spot", "position": [0, 0, 2], "direction": [0, 0, -1], "spot_cutoff": 30,
            "spot_exponent": 4, "ambient": [0.5, 0.5, 0.5], "diffuse": [1, 1, 1],
            "specular": [0, 0, 0]}
    p = params([spot])
    # x = 1: cos = 2/sqrt 5, spot = (2/sqrt 5)^4 = 16/25; n.l = 2/sqrt 5 as well, so
    # diffuse = kd * (2/sqrt 5) * 16/25 and ambient = 0.5 * ka * 16/25 (GL spots the ambient too)
    t = shade(UP, at(1.0), p)
    c = 2 / math.sqrt(5)
    np.testing.assert_allclose(t.lights[0].spot[0, 0], 16 / 25)
    np.testing.assert_allclose(t.diffuse[0], np.array(KD) * c * 16 / 25)
    np.testing.assert_allclose(t.ambient[0], 0.5 * np.array(KA) * 16 / 25)
    # x = 1.2: atan(0.6) = 30.96 deg, outside: nothing at all, not even ambient
    t = shade(UP, at(1.2), p)
    assert t.lights[0].spot[0, 0] == 0.0 and np.all(t.unclamped == 0.0)
    # straight below: cos = 1, spot = 1
    np.testing.assert_allclose(shade(UP, at(0.0), p).diffuse[0], KD)
    # exponent 0: a hard-edged cone, 1 everywhere inside
    p0 = params([{**spot, "spot_exponent": 0}])
    np.testing.assert_allclose(shade(UP, at(1.0), p0).lights[0].spot[0, 0], 1.0)
    # cutoff 180: no cone (a point light), whatever the exponent
    p180 = params([{**spot, "spot_cutoff": 180}])
    np.testing.assert_allclose(shade(UP, at(5.0), p180).lights[0].spot[0, 0], 1.0)


def test_attenuation_divides_every_term_of_its_light():
    # a point light 2 above the point: d = 2, [kc, kl, kq] = [0.5, 0.25, 0.125]:
    # 1 / (0.5 + 0.25*2 + 0.125*4) = 1 / 1.5 = 2/3, on ambient, diffuse and specular alike.
    # Head on (light and camera straight above): n.l = 1 and r = v, so S = 1.
    light = {"position": [0, 0, 2], "attenuation": [0.5, 0.25, 0.125],
             "ambient": [1, 1, 1], "diffuse": [1, 1, 1], "specular": [1, 1, 1]}
    t = shade(UP, at(0.0), params([light]))
    np.testing.assert_allclose(t.lights[0].attenuation[0, 0], 2 / 3)
    np.testing.assert_allclose(t.ambient[0], np.array(KA) * 2 / 3)
    np.testing.assert_allclose(t.diffuse[0], np.array(KD) * 2 / 3)
    np.testing.assert_allclose(t.specular[0], np.array(KS) * 2 / 3)
    # a directional light is never attenuated (GL: w = 0 means att = 1)
    sun = {**light, "type": "directional", "direction": [0, 0, -1]}
    np.testing.assert_allclose(shade(UP, at(0.0), params([sun])).diffuse[0], KD)


def test_emission_and_global_ambient_without_any_light():
    # no lights: I = e + Ga * ka exactly, whatever the normal
    p = params([], lighting={"global_ambient": [0.5, 0.25, 1.0]}, emission=[0.1, 0.0, 0.05])
    for n in ([[0, 0, 1.0]], [[0, 1.0, 0]], [[0, 0, -1.0]]):
        t = shade(np.array(n), at(0.3), p)
        np.testing.assert_allclose(t.unclamped[0], [0.1 + 0.5 * 0.2, 0.25 * 0.3, 0.05 + 0.4])
    # switching the ambient term off takes emission with it (the constant terms)
    s = parse_scene({"lights": [], "lighting": {"global_ambient": [1, 1, 1]},
                     "shading": {"terms": ["diffuse", "specular"]},
                     "objects": [{"material": {"emission": [1, 1, 1]}}]})
    assert np.all(shade(UP, at(0.0), LightingParams.from_scene(s, 0)).unclamped == 0)


def test_infinite_viewer_uses_the_view_direction():
    # a directional light straight down, the point at (1, 0, 0), n = +z: r = (0, 0, 1).
    # Infinite viewer (camera on +z, looking at the origin): v = (0, 0, 1), r.v = 1: S = 1.
    # Local viewer at (0, 0, 5): v = (-1, 0, 5)/sqrt 26, r.v = 5/sqrt 26, S = (5/sqrt 26)^10.
    sun = [{"type": "directional", "direction": [0, 0, -1], "ambient": [0, 0, 0]}]
    inf = shade(UP, at(1.0), params(sun, lighting={"local_viewer": False}))
    loc = shade(UP, at(1.0), params(sun))
    np.testing.assert_allclose(inf.specular[0], KS)
    np.testing.assert_allclose(loc.specular[0], np.array(KS) * (5 / math.sqrt(26)) ** 10)
    # Blinn-Phong, as fixed-function GL: h = normalize(l + v) = +z for the infinite viewer
    b = shade(UP, at(1.0), params(sun, model="blinn-phong", lighting={"local_viewer": False}))
    np.testing.assert_allclose(b.specular[0], KS)


def test_several_lights_add_and_disabled_ones_do_not():
    # two directional lights 60 deg either side of the normal: n.l = cos 60 = 1/2 each, so
    # the diffuse term is kd * (1/2 + 1/2) = kd; a third, disabled, light adds nothing.
    s60, c60 = math.sin(math.radians(60)), math.cos(math.radians(60))
    a = {"type": "directional", "direction": [-s60, 0, -c60], "ambient": [0.1] * 3,
         "specular": [0, 0, 0]}
    b = {**a, "direction": [s60, 0, -c60]}
    off = {**a, "direction": [0, 0, -1], "enabled": False, "diffuse": [9, 9, 9]}
    t = shade(UP, at(0.0), params([a, b, off]))
    np.testing.assert_allclose(t.diffuse[0], KD)
    np.testing.assert_allclose(t.ambient[0], 0.2 * np.array(KA))
    assert len(t.lights) == 2
    for lt in t.lights:
        np.testing.assert_allclose(lt.diffuse[0], 0.5 * np.array(KD))


# -- the scene format -------------------------------------------------------------------------


@pytest.mark.parametrize("data, field, words", [
    ({"lights": [{}] * 9}, "[[lights]]", "at most 8 lights"),
    ({"lights": [{}, {"spot_cutoff": 91}]}, "[[lights]][1].spot_cutoff", "0..90, or 180"),
    ({"lights": [{"spot_cutoff": -1}]}, "[[lights]][0].spot_cutoff", "0..90, or 180"),
    ({"lights": [{"attenuation": [1, -0.5, 0]}]}, "[[lights]][0].attenuation", ">= 0"),
    ({"lights": [{"attenuation": [0, 0, 0]}]}, "[[lights]][0].attenuation", "not all 0"),
    ({"lights": [{"type": "spot", "position": [0, 0, 1]}]}, "[[lights]][0].direction",
     "needs a direction"),
    ({"light": {"type": "spot"}}, "[light].direction", "needs a direction"),
    ({"light": {}, "lights": [{}]}, "light", "not both"),
    ({"lights": [{"spot_exponent": 200}]}, "[[lights]][0].spot_exponent", "128"),
    ({"lighting": {"two_sided": "sometimes"}}, "[lighting].two_sided", '"auto"'),
    ({"objects": [{"material": {"emission": [0, -1, 0]}}]},
     "[[objects]][0].material.emission", "0..1e+06"),
])
def test_light_errors_are_one_line_naming_the_field(data, field, words):
    with pytest.raises(SceneError) as info:
        parse_scene(data, "x.toml")
    line = info.value.one_line()
    assert line.startswith(f"x.toml: {field}: "), line
    assert words in line and "\n" not in line


def test_the_one_light_shorthand_is_lights_0():
    a = parse_scene({"light": {"position": [1, 2, 3], "diffuse": [0.5, 0.5, 0.5]}})
    b = parse_scene({"lights": [{"position": [1, 2, 3], "diffuse": [0.5, 0.5, 0.5]}]})
    assert a == b and a.light is a.lights[0]
    # dotted keys of the shorthand edit the one list
    c = apply_override(a, "light.position", [0, 0, 4])
    assert c.lights[0].position == [0.0, 0.0, 4.0]
    d = apply_override(a, "lights.0.spot_cutoff", 45)
    assert d.lights[0].spot_cutoff == 45.0
    assert parse_scene({}).lights == [parse_scene({"light": {}}).light]


# -- the GLSL ---------------------------------------------------------------------------------

MANY = [
    {"type": "point", "position": [1.5, 1.2, 2.0], "attenuation": [0.6, 0.1, 0.05],
     "diffuse": [0.8, 0.7, 0.6], "specular": [0.8, 0.7, 0.6], "ambient": [0, 0, 0]},
    {"type": "spot", "position": [-1.2, 0.8, 1.6], "direction": [1.2, -0.8, -1.6],
     "spot_cutoff": 20.0, "spot_exponent": 6.0, "diffuse": [0.3, 0.5, 0.9],
     "specular": [0.3, 0.5, 0.9], "ambient": [0, 0, 0]},
    {"type": "directional", "direction": [0.2, 0.6, -0.3], "diffuse": [0.4, 0.3, 0.2],
     "specular": [0.4, 0.3, 0.2], "ambient": [0, 0, 0]},
    {"type": "point", "position": [0, -2, 1], "enabled": False, "diffuse": [1, 0, 0]},
]


@pytest.mark.render
@pytest.mark.parametrize("lighting", [{}, {"local_viewer": False}])
def test_glsl_with_several_lights_matches_the_exact_reference(lighting):
    from vislight.rendering.measure import measure

    scene = parse_scene({
        "window": {"size": [240, 180]}, "lights": MANY,
        "lighting": {"global_ambient": [0.1, 0.1, 0.1], **lighting},
        "objects": [{"resolution": 160, "material": {"emission": [0.05, 0.0, 0.1],
                                                     "shininess": 30}}],
    })
    m = measure(scene, terms=False)
    e = m.comparison.error
    assert e.pixels > 10000
    # a fine sphere, per fragment: only the tessellation's chords and float32 remain
    assert e.mean < 0.5 and e.p99 < 2.0, (e.mean, e.p99)
    # and the spot's cone is on the sphere: the spot light alone lights part of it
    assert (m.reference.lights[1].max() > 0.2) and (m.reference.lights[1] == 0).any()
    assert not m.reference.lights[3].any()  # disabled


@pytest.mark.render
def test_glsl_matches_vtks_own_spot_and_attenuated_lights(render):
    # VTK's built-in lighting has the same attenuation and spot model as OpenGL (its
    # lights' ambient colours are ignored, so the material's ka is 0 here)
    from vislight.rendering.builtin import BuiltinView

    scene = parse_scene({
        "window": {"size": [240, 180]}, "lights": MANY[:3],
        "objects": [{"resolution": 96, "material": {"ka": [0, 0, 0], "shininess": 30}}],
    })
    ours, view = render(scene)
    vtk_view = BuiltinView(scene)
    try:
        theirs = vtk_view.image()
    finally:
        vtk_view.close()
    inside = (ours.max(-1) > 0) & (theirs.max(-1) > 0)
    # interior only: two pixels in from the silhouette
    for _ in range(2):
        inside[1:-1, 1:-1] &= (inside[:-2, 1:-1] & inside[2:, 1:-1]
                               & inside[1:-1, :-2] & inside[1:-1, 2:])
    assert inside.sum() > 8000
    diff = np.abs(ours.astype(int) - theirs.astype(int)).max(-1)[inside]
    assert diff.max() <= 2 and diff.mean() < 0.1, (diff.max(), diff.mean())


@pytest.mark.render
def test_adding_removing_and_editing_lights_never_compiles_a_shader(render):
    scene = parse_scene({"window": {"size": [120, 90]}, "objects": [{"resolution": 24}]})
    img0, view = render(scene, interactive=True)  # as the GUI draws
    programs = view.builds.programs
    # built in the first frame: the one written for the scene, and the four for any lights
    assert programs == 5
    images = []
    edits = [("lights", MANY), ("lights.1.spot_cutoff", 8.0), ("lights.0.enabled", False),
             ("lights", [{"type": "point", "position": [0, 2, 2]}] * 8), ("lights", []),
             ("lighting.global_ambient", [0.3, 0.3, 0.3]), ("lighting.local_viewer", False),
             ("lighting.two_sided", True), ("objects.0.material.emission", [0.2, 0, 0]),
             ("shading.interpolation", "vertex"), ("lights", MANY[:2])]
    for key, value in edits:
        view.set_scene(apply_override(view.scene, key, value), key)
        images.append(view.image().astype(int))
        assert view.builds.programs == programs, f"{key} compiled a shader"
    # the edits took effect: the spot's cone moved, one light off, no light: black
    assert np.abs(images[1] - images[0]).max() > 30
    assert np.abs(images[2] - images[1]).max() > 30
    assert images[4].max() == 0
    # global ambient alone: Ga * ka = 0.3 * 0.2 (the default ka's red) = 15.3/255
    assert abs(images[5].max() - 0.3 * 0.2 * 255) <= 1
    assert np.abs(images[8] - images[7]).max() > 30  # emission


@pytest.mark.render
@pytest.mark.parametrize("interpolation", ["fragment", "vertex", "flat"])
def test_two_sided_lights_the_back_of_an_open_surface(render, interpolation):
    # a plane z = 0 facing +z, seen from behind (camera at z = -3) with the light behind
    # too: two-sided, the back face is lit with -n (n.l ~ 1); one-sided (as OpenGL without
    # GL_LIGHT_MODEL_TWO_SIDE) with +n, which faces away from the light: ambient only.
    base = {"window": {"size": [120, 90]},
            "camera": {"position": [0.0, 0.0, -3.0]},
            "lights": [{"position": [0.0, 0.0, -2.0], "ambient": [1, 1, 1]}],
            "shading": {"interpolation": interpolation, "model": "lambert"},
            "objects": [{"shape": "plane", "size": [2, 2], "resolution": 8,
                         "material": {"ka": [0.1, 0.1, 0.1], "kd": [0.8, 0.8, 0.8]}}]}
    two, _ = render({**base, "lighting": {"two_sided": "auto"}})  # a plane is open
    one, _ = render({**base, "lighting": {"two_sided": False}})
    centre = (45, 60)
    assert two[centre].max() > 0.7 * 255 * 0.9
    assert abs(int(one[centre].max()) - round(0.1 * 255)) <= 1


@pytest.mark.render
def test_bench_sweeps_the_number_of_lights():
    from vislight.lab.bench import BenchConfig, run_bench

    cfg = BenchConfig(shapes=(), interpolations=("vertex", "fragment"), failure_shininess=(),
                      light_counts=(1, 8), size=(120, 90), frames=2)
    rows = [r for r in run_bench(cfg).rows if r["sweep"] == "lights"]
    assert [(r["interpolation"], r["lights"]) for r in rows] == [
        ("vertex", 1), ("vertex", 8), ("fragment", 1), ("fragment", 8)]
    for r in rows:
        assert r["median_frame_ms"] > 0 and r["pixels"] > 1000
        if r["interpolation"] == "fragment":  # every light is right per fragment
            assert r["error_mean"] < 1.0, r


def test_failure_regime_warns_of_a_spot_cone_narrower_than_the_triangles():
    from vislight.core.regimes import regime_warnings

    def scene(interpolation, resolution, cutoff=6.0, aim=(0.0, 0.0, -1.0)):
        # a spot 1.5 above a 1.1 x 1.1 plane: its cone is 2 * 1.5 * tan(6 deg) = 0.315 wide
        return parse_scene({
            "lights": [{"type": "spot", "position": [0, 0, 1.5], "direction": list(aim),
                        "spot_cutoff": cutoff}],
            "shading": {"interpolation": interpolation},
            "objects": [{"shape": "plane", "size": [1.1, 1.1], "resolution": resolution}]})

    def spot(ws):
        return [w for w in ws if "spot light" in w]

    # 12 cells: 0.0917 a triangle, the cone spans 3.4 of them: blocky
    (w,) = spot(regime_warnings(scene("vertex", 12)))
    assert "spans 3.4 triangles" in w and "blocky" in w
    # 64 cells: 0.0172 each, 18 across: fine; per fragment: never a problem
    assert not spot(regime_warnings(scene("vertex", 64)))
    assert not spot(regime_warnings(scene("fragment", 12)))
    # 1 degree: 0.052 wide, under one 0.0917 triangle: it can vanish
    (w,) = spot(regime_warnings(scene("vertex", 12, cutoff=1.0)))
    assert "vanish" in w
    # a cone aimed away from the plane lights nothing there: no warning
    assert not spot(regime_warnings(scene("vertex", 12, aim=(1.0, 0.0, 0.0))))
