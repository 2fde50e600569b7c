"""The lighting equations in numpy (the same formulas as the GLSL)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from vislight.core.lighting import LightingParams, reflect, shade
from vislight.scene import parse_scene


def params(model="phong", terms=("ambient", "diffuse", "specular"), **material):
    mat = {"ka": [0.1, 0.2, 0.3], "kd": [0.5, 0.4, 0.3], "ks": [0.9, 0.8, 0.7], "shininess": 10.0}
    mat.update(material)
    s = parse_scene({
        "camera": {"position": [0, 0, 5]},
        "light": {"position": [0, 0, 5], "ambient": [0.5, 0.5, 0.5], "diffuse": [1, 0.5, 1],
                  "specular": [1, 1, 0.5]},
        "shading": {"model": model, "terms": list(terms)},
        "objects": [{"material": mat}],
    })
    return LightingParams.from_scene(s, 0)


def test_head_on_light_gives_every_term_in_full():
    p = params()
    t = shade(np.array([[0.0, 0, 1]]), np.zeros((1, 3)), p)
    np.testing.assert_allclose(t.ambient[0], p.lights[0].ambient * p.ka)
    np.testing.assert_allclose(t.diffuse[0], p.lights[0].diffuse * p.kd)
    np.testing.assert_allclose(t.specular[0], p.lights[0].specular * p.ks)  # r == v: cos = 1
    np.testing.assert_allclose(t.total, np.clip(t.ambient + t.diffuse + t.specular, 0, 1))


def test_lambert_cosine_law_and_clamp():
    p = params(model="lambert")
    angles = np.radians([0, 30, 60, 89, 120])
    n = np.stack([np.sin(angles), np.zeros_like(angles), np.cos(angles)], 1)
    # a directional-like setup: light far away along +z
    far = replace(p.lights[0], position=np.array([0, 0, 1e9]))
    p = replace(p, lights=(far,))
    t = shade(n, np.zeros_like(n), p)
    expected = np.maximum(np.cos(angles), 0)[:, None] * p.lights[0].diffuse * p.kd
    np.testing.assert_allclose(t.diffuse, expected, atol=1e-9)
    assert np.all(t.specular == 0)
    assert np.all(t.diffuse[-1] == 0)  # facing away: no diffuse, never negative


def test_phong_and_blinn_differ_off_mirror_and_agree_on_it():
    n = np.array([[0.0, 0, 1]])
    ph, bl = params("phong"), params("blinn-phong")
    p0 = np.zeros((1, 3))
    np.testing.assert_allclose(shade(n, p0, ph).specular, shade(n, p0, bl).specular)
    tilted = np.array([[np.sin(0.2), 0, np.cos(0.2)]])
    s_ph = shade(tilted, p0, ph).specular[0, 0]
    s_bl = shade(tilted, p0, bl).specular[0, 0]
    assert s_bl > s_ph  # the half vector turns half as fast: a wider highlight
    r = reflect(-np.array([0, 0, 1.0]), tilted[0])
    assert s_ph == pytest.approx(ph.lights[0].specular[0] * ph.ks[0] * max(r[2], 0) ** ph.shininess)


def test_terms_switch_off_one_by_one():
    n, p0 = np.array([[0.0, 0.6, 0.8]]), np.zeros((1, 3))
    full = shade(n, p0, params())
    for off in ("ambient", "diffuse", "specular"):
        terms = [t for t in ("ambient", "diffuse", "specular") if t != off]
        t = shade(n, p0, params(terms=terms))
        assert np.all(getattr(t, off) == 0)
        for on in terms:
            np.testing.assert_allclose(getattr(t, on), getattr(full, on))


def test_lecture_model_is_the_lecture_shader():
    p = params("lecture")
    # a normal of length 0.5 pointing away from the light: unclamped, not re-normalised
    n = np.array([[0.0, 0.0, -0.5]])
    t = shade(n, np.zeros((1, 3)), p)
    np.testing.assert_allclose(t.diffuse[0], 0.5 * (-0.5) * p.kd)
    assert np.all(t.diffuse < 0) and np.all(t.ambient == 0)
    n = np.array([[0.0, 0.0, 1.0]])
    t = shade(n, np.zeros((1, 3)), p)
    np.testing.assert_allclose(t.unclamped[0], (0.5 * 1 + 0.5 * 1 ** 8) * p.kd)


def test_no_specular_on_the_dark_side():
    p = params(shininess=1.0)
    n = np.array([[0.0, 0, -1]])
    assert np.all(shade(n, np.zeros((1, 3)), p).specular == 0)


def test_zero_normal_is_defined():
    t = shade(np.zeros((1, 3)), np.zeros((1, 3)), params())
    assert np.all(np.isfinite(t.total))
    np.testing.assert_allclose(t.diffuse, 0)
