"""Property tests (hypothesis): the lighting equations and the scene file format.

Equations (``vislight/lighting.py``): every term stays within its bounds, the written
colour is the sum clamped to [0, 1], Lambert's term falls as the angle to the light grows,
and the specular term is largest when the camera sits on the mirror direction.
Scene files: any valid scene survives ``save_scene`` / ``load_scene`` unchanged.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, reject, settings
from hypothesis import strategies as st

from vislight.core.errors import SceneError
from vislight.core.lighting import LightingParams, LightParams, reflect, shade
from vislight.scene import Scene, load_scene, parse_scene, save_scene, scene_to_dict
from vislight.scene.materials import preset_names
from vislight.scene.schema import (
    APEX_MODES,
    INTERPOLATIONS,
    MODELS,
    NORMAL_MATRICES,
    NORMAL_SOURCES,
    SHAPES,
    TERMS,
)

EPS = 1e-12

unit_interval = st.floats(0.0, 1.0)
color = st.lists(unit_interval, min_size=3, max_size=3)


@st.composite
def unit_vectors(draw):
    v = np.array(draw(st.lists(st.floats(-1.0, 1.0), min_size=3, max_size=3)))
    n = np.linalg.norm(v)
    if n < 1e-3:
        reject()
    return v / n


def params(model="phong", terms=TERMS, light_dir=(0.0, 0.0, -1.0), light_type="directional",
           light_pos=(0.0, 0.0, 5.0), camera=(0.0, 0.0, 5.0), ia=(1, 1, 1), id_=(1, 1, 1),
           is_=(1, 1, 1), ka=(0.2, 0.2, 0.2), kd=(0.7, 0.7, 0.7), ks=(0.5, 0.5, 0.5),
           shininess=20.0) -> LightingParams:
    a = np.asarray
    d = a(light_dir, float)
    light = LightParams(type=light_type, position=a(light_pos, float),
                        direction=d / np.linalg.norm(d), ambient=a(ia, float),
                        diffuse=a(id_, float), specular=a(is_, float))
    return LightingParams(
        model=model, terms=tuple(terms), lights=(light,), ka=a(ka, float),
        kd=a(kd, float), ks=a(ks, float), shininess=float(shininess),
        camera_position=a(camera, float),
    )


@settings(max_examples=300, deadline=None)
@given(
    model=st.sampled_from(MODELS),
    terms=st.lists(st.sampled_from(TERMS), unique=True),
    n=unit_vectors(),
    point=st.lists(st.floats(-2, 2), min_size=3, max_size=3),
    light=st.lists(st.floats(-5, 5), min_size=3, max_size=3),
    camera=st.lists(st.floats(-5, 5), min_size=3, max_size=3),
    light_type=st.sampled_from(["point", "directional"]),
    ia=color, id_=color, is_=color, ka=color, kd=color, ks=color,
    shininess=st.floats(0.01, 10000.0),
)
def test_every_term_within_its_bounds(model, terms, n, point, light, camera, light_type,
                                      ia, id_, is_, ka, kd, ks, shininess):
    p0, lp, cp = (np.asarray(v, float) for v in (point, light, camera))
    if min(np.linalg.norm(lp - p0), np.linalg.norm(cp - p0), np.linalg.norm(lp)) < 1e-3:
        reject()
    p = params(model, terms, lp, light_type, lp, cp, ia, id_, is_, ka, kd, ks, shininess)
    t = shade(n[None], p0[None], p)
    a, d, s = t.ambient[0], t.diffuse[0], t.specular[0]
    assert np.all(np.isfinite(t.unclamped))
    if model == "lecture":  # the lecture's 0.5*b*kd + 0.5*spec^8*kd, b unclamped
        assert np.all(a == 0)
        assert np.all(np.abs(d) <= 0.5 * np.asarray(kd) + EPS)
        assert np.all((s >= 0) & (s <= 0.5 * np.asarray(kd) + EPS))
    else:
        assert np.allclose(a, np.asarray(ia) * ka if "ambient" in terms else 0.0)
        assert np.all((d >= 0) & (d <= np.asarray(id_) * kd + EPS))
        assert np.all((s >= 0) & (s <= np.asarray(is_) * ks + EPS))
        if model == "lambert" or "specular" not in terms:
            assert np.all(s == 0)
        if "diffuse" not in terms:
            assert np.all(d == 0)
    total = t.total[0]
    assert np.all((total >= 0) & (total <= 1))
    assert np.array_equal(total, np.clip(a + d + s, 0.0, 1.0))


@settings(max_examples=200, deadline=None)
@given(
    light=unit_vectors(),
    axis=unit_vectors(),
    angles=st.lists(st.floats(0.0, np.pi), min_size=2, max_size=2),
    kd=color,
)
def test_lambert_falls_with_the_angle(light, axis, angles, kd):
    """Rotating the normal away from the light by a larger angle never brightens it."""
    perp = np.cross(light, axis)
    if np.linalg.norm(perp) < 1e-3:
        reject()
    perp /= np.linalg.norm(perp)
    lo, hi = sorted(angles)
    normals = np.array([np.cos(a) * light + np.sin(a) * perp for a in (lo, hi)])
    p = params("lambert", ("diffuse",), light_dir=-light, kd=kd)
    d = shade(normals, np.zeros((2, 3)), p).diffuse
    assert np.all(d[0] >= d[1] - EPS)
    # and it is Lambert's cosine law, exactly
    assert np.allclose(d[:, 0], kd[0] * np.maximum(np.cos([lo, hi]), 0.0))


@settings(max_examples=200, deadline=None)
@given(
    model=st.sampled_from(["phong", "blinn-phong"]),
    n=unit_vectors(),
    light=unit_vectors(),
    view=unit_vectors(),
    shininess=st.floats(1.0, 500.0),
)
def test_specular_is_largest_at_the_mirror_direction(model, n, light, view, shininess):
    """With the light in front, no camera direction sees more highlight than the mirror one."""
    if float(n @ light) < 1e-2:
        reject()
    mirror = reflect(-light[None], n[None])[0]
    far = 1e6  # a camera far along a direction sees that direction from the origin
    at = {}
    for name, v in (("mirror", mirror), ("other", view)):
        p = params(model, ("specular",), light_dir=-light, camera=far * v, shininess=shininess)
        at[name] = shade(n[None], np.zeros((1, 3)), p).specular[0, 0]
    assert at["mirror"] == pytest.approx(0.5, rel=1e-6)  # is * ks * 1^n
    assert at["other"] <= at["mirror"] + 1e-9


# -- scene files ---------------------------------------------------------------------------

finite = st.floats(-100.0, 100.0, allow_nan=False)
vec3 = st.lists(finite, min_size=3, max_size=3)
positive = st.floats(0.01, 100.0)
nonneg_color = st.lists(st.floats(0.0, 10.0), min_size=3, max_size=3)
term_lists = st.lists(st.sampled_from(TERMS), unique=True)


@st.composite
def materials(draw):
    out = {}
    if draw(st.booleans()):
        out["preset"] = draw(st.sampled_from(preset_names()))
    for key in ("ka", "kd", "ks"):
        if draw(st.booleans()):
            out[key] = draw(nonneg_color)
    if draw(st.booleans()):
        out["shininess"] = draw(st.floats(0.001, 10000.0))
    return out


@st.composite
def transforms(draw):
    out = {}
    if draw(st.booleans()):
        m = draw(st.lists(st.lists(st.floats(-10, 10), min_size=4, max_size=4),
                          min_size=3, max_size=3))
        out["matrix"] = [*m, [0.0, 0.0, 0.0, 1.0]]
    else:
        scale = st.floats(0.01, 10.0) | st.floats(-10.0, -0.01)
        out["scale"] = draw(st.lists(scale, min_size=3, max_size=3))
        out["shear"] = draw(st.lists(st.floats(-2, 2), min_size=3, max_size=3))
        out["rotate"] = draw(st.lists(st.floats(-360, 360), min_size=3, max_size=3))
        out["translate"] = draw(vec3)
    return out


@st.composite
def objects(draw):
    shape = draw(st.sampled_from(SHAPES))
    obj = {"shape": shape, "center": draw(vec3)}
    radius = draw(st.floats(0.01, 10.0))
    obj["radius"] = radius
    obj["height"] = draw(st.floats(0.0, 10.0))
    obj["tube_radius"] = draw(st.floats(0.0, radius))
    obj["size"] = draw(st.lists(st.floats(0.01, 10.0), min_size=2, max_size=2))
    obj["resolution"] = draw(st.integers(3, 2048) | st.just("auto"))
    sources = NORMAL_SOURCES if shape == "mesh" else ("analytic", "computed")
    obj["normals"] = draw(st.sampled_from(sources))
    if shape == "mesh":
        obj["path"] = draw(st.text(min_size=1, max_size=30))
    obj["apex"] = draw(st.sampled_from(APEX_MODES))
    obj["feature_angle"] = draw(st.floats(0.0, 180.0))
    obj["visible"] = draw(st.booleans())
    obj["material"] = draw(materials())
    obj["transform"] = draw(transforms())
    override = {}
    for key, values in (("model", MODELS), ("interpolation", INTERPOLATIONS),
                        ("normal_matrix", NORMAL_MATRICES)):
        if draw(st.booleans()):
            override[key] = draw(st.sampled_from(values))
    if draw(st.booleans()):
        override["terms"] = draw(term_lists)
    obj["shading"] = override
    return obj


@st.composite
def scene_dicts(draw):
    return {
        "window": {
            "size": draw(st.lists(st.integers(16, 8192), min_size=2, max_size=2)),
            "background": draw(st.lists(unit_interval, min_size=3, max_size=3)),
            "multisamples": draw(st.integers(0, 16)),
        },
        "camera": {
            "position": draw(vec3), "focal_point": draw(vec3), "view_up": draw(vec3),
            "view_angle": draw(st.floats(0.51, 178.9)),
        },
        "light": {
            "type": draw(st.sampled_from(["point", "directional"])),
            "position": draw(vec3), "direction": draw(vec3),
            "ambient": draw(nonneg_color), "diffuse": draw(nonneg_color),
            "specular": draw(nonneg_color),
        },
        "shading": {
            "model": draw(st.sampled_from(MODELS)),
            "interpolation": draw(st.sampled_from(INTERPOLATIONS)),
            "terms": draw(term_lists),
            "normal_matrix": draw(st.sampled_from(NORMAL_MATRICES)),
        },
        "quality": {"tolerance": draw(st.floats(0.001, 255.0)),
                    "metric": draw(st.sampled_from(["mean", "p99"]))},
        "arrows": {
            "show": draw(st.booleans()),
            "which": draw(st.sampled_from(["model", "inverse-transpose", "both"])),
            "at": draw(st.sampled_from(["vertices", "faces"])),
            "density": draw(st.floats(0.1, 100.0) | st.just("all")),
            "length": draw(st.floats(0.001, 10.0)),
            "color_by_error": draw(st.booleans()),
        },
        "objects": draw(st.lists(objects(), min_size=0, max_size=3)),
    }


@settings(max_examples=60, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(data=scene_dicts())
def test_any_valid_scene_round_trips(data, tmp_path):
    try:
        scene = parse_scene(data)
    except SceneError:
        reject()  # e.g. a random view_up parallel to the view direction
    path = tmp_path / "scene.toml"
    save_scene(scene, path)
    again = load_scene(path)
    assert again == scene
    assert scene_to_dict(again) == scene_to_dict(scene)
    save_scene(again, path)  # and a second save writes the same text
    first = path.read_text()
    save_scene(load_scene(path), path)
    assert path.read_text() == first


def test_the_strategy_reaches_valid_scenes():
    """Most drawn scenes are valid, so the round-trip test tests something."""
    valid = 0

    @settings(max_examples=60, deadline=None, database=None)
    @given(data=scene_dicts())
    def count(data):
        nonlocal valid
        try:
            Scene.model_validate(parse_scene(data).model_dump())
            valid += 1
        except SceneError:
            pass

    count()
    assert valid >= 30
