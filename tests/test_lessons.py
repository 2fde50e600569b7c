"""The lessons: every file loads, every task is reachable, the quantities against hand values."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vislight.core.errors import SceneError
from vislight.lessons import (
    LANGUAGES,
    QUANTITIES,
    fill,
    formula_values,
    lesson_by_number,
    light_at_view_point,
    load_lesson,
    load_lessons,
    parse_check,
)
from vislight.scene import SceneDocument, parse_scene

LESSONS = load_lessons()
TASKS = [(les, t) for les in LESSONS for t in les.tasks]

#: the digest's points, in its order (shared/seed/DIGEST.md)
DIGEST_ORDER = ["approximations", "phong-model", "surfaces", "lambert", "lecture-shaders",
                "gouraud-phong", "specular", "ambient", "materials", "whole-model", "normals",
                "transforming-normals"]


def test_one_lesson_per_digest_point_in_its_order():
    assert [les.id for les in LESSONS] == DIGEST_ORDER
    assert [les.number for les in LESSONS] == list(range(1, 13))


@pytest.mark.parametrize("lesson", LESSONS, ids=lambda les: les.id)
def test_every_lesson_loads_with_both_languages_and_2_or_3_tasks(lesson):
    scene = lesson.scene()
    assert scene.objects, "a lesson's scene has objects"
    for lang in LANGUAGES:
        assert lesson.title[lang] and lesson.text[lang]
        assert all(t.text[lang] for t in lesson.tasks)
    assert lesson.title["en"] != lesson.title["hr"]
    assert 2 <= len(lesson.tasks) <= 3
    assert all(t.solution for t in lesson.tasks), "every task carries the edits that do it"
    # the live formula fills in: every placeholder has a value at the lesson's point
    pl = light_at_view_point(scene, lesson.object)
    assert pl is not None, "the camera's ray meets the lesson's object"
    for lang in LANGUAGES:
        text = fill(lesson.live[lang], formula_values(scene, pl))
        assert "{" not in text and "?" not in text


@pytest.mark.parametrize("lesson,task", TASKS, ids=[t.id for _, t in TASKS])
def test_every_task_is_unmet_at_first_and_met_after_its_edits(lesson, task):
    doc = SceneDocument(lesson.scene())
    assert not task.met(doc.scene), "a task must not be done before the learner does it"
    for key, value in task.solution:
        doc.set(key, value)  # through the document, validated as any edit
    assert task.met(doc.scene)
    doc.undo()
    while doc.undo():
        pass
    assert not task.met(doc.scene), "undoing the edits unticks it"


def test_lesson_by_number_names_the_range():
    assert lesson_by_number(4).id == "lambert"
    with pytest.raises(SceneError, match=r"no lesson 13; there are lessons 1\.\.12"):
        lesson_by_number(13)


# -- quantities against hand-derived values ---------------------------------------------------

def _scene(**kw):
    base = {"camera": {"position": [0.0, 0.0, 3.0]}, "objects": [{"shape": "sphere", "radius": 0.5}]}
    base.update(kw)
    return parse_scene(base)


@pytest.mark.parametrize("n,expected", [(1.0, 60.0), (2.0, 45.0),
                                        (4.0, math.degrees(math.acos(0.5 ** 0.25)))])
def test_highlight_half_width_is_where_cos_n_is_one_half(n, expected):
    # cos(a)^1 = 1/2 at 60 deg; cos(a)^2 = 1/2 at 45 deg
    s = _scene(objects=[{"material": {"shininess": n}}])
    assert QUANTITIES["highlight_half_width_deg"](s, 0) == pytest.approx(expected, abs=1e-9)


def test_chord_error_of_a_hexagon():
    # six segments: chords of 60 deg, the middle of each at cos(30 deg) of the radius
    s = _scene(objects=[{"resolution": 6}])
    assert QUANTITIES["chord_error_pct"](s, 0) == pytest.approx(100 * (1 - math.sqrt(3) / 2))


def test_n_dot_l_at_the_middle_of_the_sphere():
    # the middle is (0, 0, 0.5) with n = +z; a light on the axis gives 1, one level with it 0
    assert QUANTITIES["n_dot_l"](_scene(light={"position": [0, 0, 10]}), 0) == pytest.approx(1.0)
    assert QUANTITIES["n_dot_l"](_scene(light={"position": [3, 0, 0.5]}), 0) == pytest.approx(0.0, abs=1e-12)
    assert QUANTITIES["n_dot_l"](_scene(light={"position": [0, 0, -10]}), 0) < -0.99


def test_lecture_brightness_is_not_renormalised():
    # uniform scale 2 with the naive normal matrix: |n| = 2, so the brightness on the axis is 2
    s = _scene(light={"position": [0, 0, 10]}, shading={"model": "lecture", "normal_matrix": "model"},
               objects=[{"transform": {"scale": [2, 2, 2]}}])
    assert QUANTITIES["brightness"](s, 0) == pytest.approx(2.0)
    pl = light_at_view_point(s, 0)
    assert np.allclose(pl.point, [0, 0, 1.0])  # the ray meets the scaled sphere at radius 1


def test_gouraud_ratio_against_cosine_powers():
    # light and camera far out on a direction half a segment (15 deg) from the nearest vertex
    # column of a 12-segment sphere: the brightest vertex normal is 15 deg off the mirror
    # normal, so r.v = cos(30 deg) there and Gouraud keeps cos(30 deg)^n of the peak
    t = math.radians(15.0)
    far = [1e5 * math.cos(t), 1e5 * math.sin(t), 0.0]
    for n in (10.0, 40.0):
        s = parse_scene({"camera": {"position": far, "view_up": [0, 0, 1]},
                         "light": {"type": "directional", "direction": [-far[0], -far[1], 0.0]},
                         "objects": [{"resolution": 12, "material": {"shininess": n}}],
                         "shading": {"interpolation": "vertex"}})
        got = QUANTITIES["gouraud_highlight_ratio"](s, 0)
        assert got == pytest.approx(math.cos(math.radians(30.0)) ** n, rel=2e-3)
    # on the vertex column itself (theta = 0, the equator is a vertex row) nothing is lost
    s = parse_scene({"camera": {"position": [1e5, 0, 0], "view_up": [0, 0, 1]},
                     "light": {"type": "directional", "direction": [-1, 0, 0]},
                     "objects": [{"resolution": 12, "material": {"shininess": 40}}]})
    assert QUANTITIES["gouraud_highlight_ratio"](s, 0) == pytest.approx(1.0, abs=1e-6)


def test_naive_normal_error_of_a_stretched_sphere():
    # scale (1, 1, 3) on a 16-segment sphere: the matrix_error module's own documented 53.1 deg;
    # the bound arctan((k - 1/k)/2) for k = 3 is 53.13 deg and a vertex sits near the worst normal
    s = _scene(objects=[{"resolution": 16, "transform": {"scale": [1, 1, 3]}}])
    assert QUANTITIES["naive_normal_error_deg"](s, 0) == pytest.approx(
        math.degrees(math.atan((3 - 1 / 3) / 2)), abs=0.1)
    assert QUANTITIES["inverse_transpose_error_deg"](s, 0) < 1e-9


# -- the check vocabulary ---------------------------------------------------------------------

def test_checks_refuse_what_they_do_not_know():
    f = "x.toml"
    with pytest.raises(SceneError, match=r"x.toml: c.op: unknown operator 'lt'"):
        parse_check({"key": "light.type", "op": "lt", "value": 1}, f, "c")
    with pytest.raises(SceneError, match=r"c.quantity: unknown quantity 'heat'"):
        parse_check({"quantity": "heat", "op": "<", "value": 1}, f, "c")
    with pytest.raises(SceneError, match=r"c: expected exactly one of"):
        parse_check({"op": "<", "value": 1}, f, "c")
    with pytest.raises(SceneError, match=r"c.code: unknown key"):
        parse_check({"key": "a", "value": 1, "code": "import os"}, f, "c")
    with pytest.raises(SceneError, match=r'"<" needs a number'):
        parse_check({"key": "a", "op": "<", "value": "1"}, f, "c")


def test_check_operators():
    s = _scene(objects=[{"material": {"shininess": 50}}])
    ok = [
        {"key": "objects.0.material.shininess", "op": ">", "value": 45},
        {"key": "objects.0.material.shininess", "op": "between", "value": [50, 60]},
        {"key": "shading.terms", "op": "contains", "value": "specular"},
        {"key": "shading.model", "op": "in", "value": ["phong", "lambert"]},
        {"key": "objects.0.material.ks", "op": "==", "value": [0.6, 0.6, 0.6]},
        {"all": [{"key": "light.type", "value": "point"}, {"quantity": "n_dot_l", "op": ">", "value": 0}]},
        {"any": [{"key": "light.type", "value": "directional"}, {"key": "light.type", "value": "point"}]},
    ]
    bad = [
        {"key": "objects.0.material.shininess", "op": "<", "value": 45},
        {"key": "shading.terms", "op": "excludes", "value": "specular"},
        {"key": "objects.3.material.shininess", "op": ">", "value": 0},  # no such object: not met
        {"quantity": "n_dot_l", "object": 5, "op": ">", "value": -2},
        {"key": "objects.0.material.preset", "op": "!=", "value": ""},  # unset: never compares
    ]
    assert all(parse_check(c, "t", "c").met(s) for c in ok)
    assert not any(parse_check(c, "t", "c").met(s) for c in bad)


def test_a_bad_lesson_file_is_one_line_naming_the_field(tmp_path):
    good = LESSONS[1].path.read_text(encoding="utf-8")
    p = tmp_path / "01-bad.toml"
    p.write_text(good.replace('op = "excludes"', 'op = "without"'), encoding="utf-8")
    with pytest.raises(SceneError, match=r"01-bad.toml: \[lesson\].tasks\[0\].check.op: unknown operator"):
        load_lesson(p)
    p.write_text(good.replace("shininess = 20.0", "shininess = -1.0"), encoding="utf-8")
    with pytest.raises(SceneError, match=r"\[\[objects\]\]\[0\].material.shininess"):
        load_lesson(p)  # the scene part goes through the scene loader
    p.write_text(good.replace('text.hr = "Prikaži samo difuznu refleksiju."\n', ""), encoding="utf-8")
    with pytest.raises(SceneError, match=r'\[lesson\].tasks\[1\].text.hr: missing the "hr" text'):
        load_lesson(p)
    p2 = tmp_path / "lesson.toml"
    p2.write_text(good, encoding="utf-8")
    with pytest.raises(SceneError, match="NN-name.toml"):
        load_lesson(p2)


def _with(scene, **edits):
    from vislight.scene.load import apply_override

    for key, value in edits.items():
        scene = apply_override(scene, key.replace("__", "."), value, file="test")
    return scene


def test_lesson_3_rough_task_needs_a_highlight_to_see():
    """Issue 25: with k_s = 0 (the first task) "rough" ticked with no highlight drawn."""
    from vislight.lessons import lesson_by_number

    les = lesson_by_number(3)
    rough = les.tasks[2]
    scene = _with(les.scene(), objects__0__material__shininess=3.0)
    assert rough.met(scene, {})
    assert not rough.met(_with(scene, objects__0__material__ks=[0.0, 0.0, 0.0]), {})
    assert not rough.met(_with(scene, shading__terms=["ambient", "diffuse"]), {})


def test_lesson_1_live_formula_follows_the_resolution():
    """Issue 25: lesson 1's live p and n (the exact sphere's) never changed with the mesh."""
    from vislight.lessons import fill, formula_values, lesson_by_number, light_at_view_point

    les = lesson_by_number(1)
    texts = []
    for res in (24, 8):
        scene = _with(les.scene(), objects__0__resolution=res)
        values = formula_values(scene, light_at_view_point(scene, 0))
        texts.append(fill(les.live["en"], values))
    assert "the exact sphere" in texts[0]
    assert "24 segments" in texts[0] and "8 segments" in texts[1] and texts[0] != texts[1]


@pytest.mark.render
def test_lesson_11_zero_apex_shows_only_when_lit_per_vertex():
    """Issue 25: apex = zero "cannot be lit", but per fragment it looked as split."""
    from vislight.lessons import lesson_by_number
    from vislight.rendering.scene_view import SceneView

    les = lesson_by_number(11)
    task = les.tasks[1]

    def tip(**edits):  # the mean brightness of the top eighth of the cone, 300x300
        scene = _with(les.scene(), window__size=[300, 300], **edits)
        view = SceneView(scene)
        try:
            img = view.image().astype(float).sum(axis=2)
        finally:
            view.close()
        rows = np.flatnonzero(img.max(axis=1) > 30)
        top = img[rows[0]:rows[0] + (rows[-1] - rows[0]) // 8]
        return top[top > 30].mean(), scene

    split_f, _ = tip(objects__0__apex="split")
    zero_f, scene = tip(objects__0__apex="zero")
    assert not task.met(scene, {})  # per fragment: looks as split, not asked for
    assert abs(zero_f - split_f) < 0.05 * split_f
    split_v, _ = tip(objects__0__apex="split", shading__interpolation="vertex")
    zero_v, scene = tip(objects__0__apex="zero", shading__interpolation="vertex")
    assert task.met(scene, {})
    assert zero_v < 0.92 * split_v, (zero_v, split_v)  # the tip darkens
