"""Hand-derived oracles: closed forms, worked out on paper, against numpy AND the GLSL.

Most of the suite compares the GLSL with its numpy twin, which is written from the same
formulas: a mistake made in both passes. These tests compare both with numbers derived by
hand, at points where the geometry is simple enough to write the answer as a closed form.

The set-up (every case): a flat plane ``z = 0`` with normal ``n = (0, 0, 1)``; the point
looked at is the origin ``p = 0``. Angles are measured from ``n`` in the ``xz`` plane,
positive towards ``+x``:

* the light is along ``l = (sin a, 0, cos a)`` (a point light at ``2 l``, or a directional
  light travelling along ``-l``);
* the camera is at ``3 v`` with ``v = (sin b, 0, cos b)``, looking at the origin.

Then, with nothing but trigonometry:

* ``n.l = cos a``;
* Phong: ``r = reflect(-l, n) = -l + 2 (n.l) n = (-sin a, 0, cos a)``, so
  ``r.v = -sin a sin b + cos a cos b = cos(a + b)``;
* Blinn-Phong: ``l + v`` bisects the angle between them, so ``h`` is at angle
  ``(a + b) / 2`` from ``n`` and ``n.h = cos((a + b) / 2)`` (for ``|a - b| < 180``);
* with the viewer on the normal (``b = 0``) and the light tilted by ``theta``: Phong gives
  ``cos(theta)^n`` and Blinn-Phong ``cos(theta / 2)^n``;
* mirror geometry (``b = -a``): ``r = v`` and ``h = n``: both highlights are at their peak;
* corrected models: ``I = Ia ka + Id kd max(cos a, 0) + Is ks S [cos a > 0]``, with
  ``S = max(cos(a + b), 0)^n`` (phong), ``max(cos((a + b) / 2), 0)^n`` (blinn-phong),
  ``0`` (lambert); the framebuffer clamps to [0, 1];
* the lecture: ``I = (0.5 b + 0.5 max(r.c, 0)^8) kd`` with ``b = n.l`` and ``n`` used with
  the length the naive matrix gave it (derived per case below).

The window is 31 x 31 pixels (odd), so the centre pixel's ray is the optical axis and hits
exactly the origin. The view angle is 1 degree and the plane 0.02 wide, in 3 x 3 cells:
the vertices of the middle cell are 0.0016 rad from the centre, and the centre pixel (on
the cell's diagonal, half-way between two opposite corners) is within 0.3/255 of the
value at the origin (the first-order errors of the two corners cancel).

A 3% change of a term of 0.2 or more moves the pixel by >= 1.5/255; the GLSL tolerance is
1/255 (8-bit rounding: 0.5).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from vislight.core.lighting import LightingParams, shade
from vislight.scene import parse_scene

IA, ID, IS = [1.0, 0.5, 0.8], [0.9, 1.0, 0.6], [1.0, 0.8, 0.5]
KA, KD, KS = [0.1, 0.2, 0.15], [0.5, 0.3, 0.4], [0.3, 0.4, 0.5]
ALL = ("ambient", "diffuse", "specular")
EM, GA = [0.05, 0.1, 0.02], [0.6, 0.3, 0.9]


def cosd(deg: float) -> float:
    return math.cos(math.radians(deg))


def plane_scene(a, b=0.0, *, model="phong", terms=ALL, light="point", shininess=10.0,
                interpolation="fragment", transform=None, normal_matrix="inverse-transpose",
                size=0.02, resolution=3, light_pos=None, light_colours=(IA, ID, IS),
                kd=KD, window=31, camera_distance=3.0, view_angle=1.0, emission=None,
                global_ambient=None, spot=None):
    """The scene of the module docstring (light at angle ``a``, camera at angle ``b``)."""
    la, lb = math.radians(a), math.radians(b)
    lvec = [math.sin(la), 0.0, math.cos(la)]
    cam = [camera_distance * math.sin(lb), 0.0, camera_distance * math.cos(lb)]
    ia, id_, is_ = light_colours
    light_d = {"type": light, "ambient": ia, "diffuse": id_, "specular": is_}
    if light == "spot":
        # at 2 l, its axis turned 20 deg from the way to the origin: -l.axis = cos 20
        tilt, cutoff, exponent = spot
        t = la + math.radians(tilt)
        light_d |= {"position": [2 * x for x in lvec], "spot_cutoff": cutoff,
                    "spot_exponent": exponent, "direction": [-math.sin(t), 0.0, -math.cos(t)]}
    elif light == "point":
        # the direction field is set to nonsense: a point light must ignore it
        light_d |= {"position": light_pos or [2 * x for x in lvec], "direction": [0, 1, 0]}
    else:
        # and a directional light must ignore its position
        light_d |= {"direction": [-x for x in lvec], "position": [0.0, -5.0, 0.1]}
    obj = {"shape": "plane", "size": [size, size], "resolution": resolution,
           "material": {"ka": KA, "kd": kd, "ks": KS, "shininess": shininess,
                        **({"emission": emission} if emission else {})}}
    if transform:
        obj["transform"] = transform
    return parse_scene({
        "window": {"size": [window, window]},
        "camera": {"position": cam, "focal_point": [0, 0, 0], "view_up": [0, 1, 0],
                   "view_angle": view_angle},
        "light": light_d,
        "shading": {"model": model, "terms": list(terms), "interpolation": interpolation,
                    "normal_matrix": normal_matrix},
        "objects": [obj],
        **({"lighting": {"global_ambient": global_ambient}} if global_ambient else {}),
    })


def corrected(cos_nl, spec, terms=ALL, ia=IA, id_=ID, is_=IS):
    """``Ia ka + Id kd max(n.l, 0) + Is ks S [n.l > 0]`` per channel, unclamped.

    ``spec`` is ``S`` before the gate (the caller's closed form)."""
    on = [t in terms for t in ALL]
    gate = 1.0 if cos_nl > 0 else 0.0
    return np.array([
        on[0] * ia[c] * KA[c] + on[1] * id_[c] * KD[c] * max(cos_nl, 0.0)
        + on[2] * is_[c] * KS[c] * spec * gate
        for c in range(3)
    ])


# (id, scene kwargs, hand value per channel (unclamped), world normal for numpy)
N = (0.0, 0.0, 1.0)
CASES = [
    # light and viewer on the normal: every cosine is 1
    ("phong-on-axis", dict(a=0), corrected(1.0, 1.0), N),
    ("blinn-on-axis", dict(a=0, model="blinn-phong"), corrected(1.0, 1.0), N),
    # viewer on the normal, light tilted by 30 deg: cos(30)^n against cos(15)^n
    ("phong-tilted-30", dict(a=30), corrected(cosd(30), cosd(30) ** 10), N),
    ("blinn-tilted-30", dict(a=30, model="blinn-phong"), corrected(cosd(30), cosd(15) ** 10), N),
    ("lambert-tilted-30", dict(a=30, model="lambert"), corrected(cosd(30), 0.0), N),
    # a larger exponent: cos(40)^50 = 1.6e-6 (phong) against cos(20)^50 = 0.045 (blinn)
    ("phong-n50", dict(a=40, shininess=50.0), corrected(cosd(40), cosd(40) ** 50), N),
    ("blinn-n50", dict(a=40, shininess=50.0, model="blinn-phong"),
     corrected(cosd(40), cosd(20) ** 50), N),
    # mirror geometry, b = -a: r = v and h = n, the peak of both highlights
    ("phong-mirror-50", dict(a=50, b=-50), corrected(cosd(50), 1.0), N),
    ("blinn-mirror-50", dict(a=50, b=-50, model="blinn-phong"), corrected(cosd(50), 1.0), N),
    ("lambert-mirror-50", dict(a=50, b=-50, model="lambert"), corrected(cosd(50), 0.0), N),
    # a directional light gives the same numbers (l is the same at the origin)
    ("phong-directional", dict(a=30, light="directional"), corrected(cosd(30), cosd(30) ** 10), N),
    ("blinn-directional", dict(a=30, b=-10, light="directional", model="blinn-phong"),
     corrected(cosd(30), cosd(10) ** 10), N),
    # grazing light, 87 deg: diffuse cos(87) = 0.052 kd; the mirror viewer still sees the
    # full Phong highlight (r = v), as the model says (no Fresnel, no n.l factor)
    ("phong-grazing-mirror", dict(a=87, b=-87), corrected(cosd(87), 1.0), N),
    ("blinn-grazing-viewer-on-normal", dict(a=87, shininess=4.0, model="blinn-phong"),
     corrected(cosd(87), cosd(43.5) ** 4), N),
    # backlit, light 100 deg from n (below the plane), viewer at -80 deg: r.v = cos(20)
    # = 0.94 and n.h = cos(10) = 0.98, yet n.l < 0: no diffuse and NO specular
    ("phong-backlit", dict(a=100, b=-80), corrected(cosd(100), cosd(20) ** 10), N),
    ("blinn-backlit", dict(a=100, b=-80, model="blinn-phong"), corrected(cosd(100), 0.0), N),
    ("blinn-backlit-viewer-on-normal", dict(a=100, shininess=2.0, model="blinn-phong"),
     corrected(cosd(100), 0.0), N),
    # one term at a time (the others off)
    ("ambient-only", dict(a=30, terms=("ambient",)), corrected(cosd(30), 0.0, ("ambient",)), N),
    ("diffuse-only", dict(a=30, terms=("diffuse",)), corrected(cosd(30), 0.0, ("diffuse",)), N),
    ("specular-only", dict(a=20, b=-5, terms=("specular",)),
     corrected(cosd(20), cosd(15) ** 10, ("specular",)), N),
    ("blinn-specular-only", dict(a=20, b=-5, terms=("specular",), model="blinn-phong"),
     corrected(cosd(20), cosd(7.5) ** 10, ("specular",)), N),
    # emission e and the global ambient Ga (GL_LIGHT_MODEL_AMBIENT) join the ambient term:
    # I = e + Ga ka + Ia ka + ... (both off with it, neither scaled by a light)
    ("emission-and-global-ambient", dict(a=30, emission=EM, global_ambient=GA),
     corrected(cosd(30), cosd(30) ** 10) + np.array(EM) + np.array(GA) * np.array(KA), N),
    ("emission-and-global-ambient-off", dict(a=30, emission=EM, global_ambient=GA,
                                             terms=("diffuse", "specular")),
     corrected(cosd(30), cosd(30) ** 10, ("diffuse", "specular")), N),
    # a spot light at 2 l, its axis 20 deg off the way to the origin: inside a 30 deg cone
    # every term of the light (its ambient too) is scaled by cos(20)^4 = 0.780; outside a
    # 15 deg cone the light adds nothing, and nothing else is on
    ("spot-inside-the-cone", dict(a=30, light="spot", spot=(20.0, 30.0, 4.0)),
     corrected(cosd(30), cosd(30) ** 10) * cosd(20) ** 4, N),
    ("spot-outside-the-cone", dict(a=30, light="spot", spot=(20.0, 15.0, 4.0)), np.zeros(3), N),
    # l = v with a tilted normal: the plane turned 25 deg about y, light and camera on z
    # (light at 2 z, camera at 3 z). n = (sin 25, 0, cos 25), n.l = cos 25,
    # r.v = 2 (n.l)^2 - 1 = cos 50 (Phong) and h = v, so n.h = cos 25 (Blinn-Phong)
    ("phong-l-eq-v-tilted", dict(a=0, transform={"rotate": [0, 25, 0]}),
     corrected(cosd(25), cosd(50) ** 10), (math.sin(math.radians(25)), 0.0, cosd(25))),
    ("blinn-l-eq-v-tilted", dict(a=0, model="blinn-phong", transform={"rotate": [0, 25, 0]}),
     corrected(cosd(25), cosd(25) ** 10), (math.sin(math.radians(25)), 0.0, cosd(25))),
    # the normal matrix: M = [[1, 0, 0.5], [0, 1, 0], [0, 0, 1]] shears x by z, which
    # leaves the plane z = 0 where it was: its true normal is still z, and inv(M)^T z = z.
    # The naive mat3(M) z = (0.5, 0, 1): tilted by atan(0.5); with l = v = z,
    # n.l = 1/sqrt(1.25) and r.v = 2 (n.l)^2 - 1 = 0.6
    ("shear-inverse-transpose",
     dict(a=0, transform={"matrix": [[1, 0, 0.5, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}),
     corrected(1.0, 1.0), N),
    ("shear-naive-model-matrix",
     dict(a=0, normal_matrix="model",
          transform={"matrix": [[1, 0, 0.5, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}),
     corrected(1 / math.sqrt(1.25), 0.6 ** 10), (0.5, 0.0, 1.0)),
    # the lecture, unit normal, light 40 deg, viewer on n: b = cos 40, r.c = cos 40,
    # I = (0.5 cos 40 + 0.5 cos(40)^8) kd; no ambient term at all
    ("lecture-unit-normal", dict(a=40, model="lecture"),
     (0.5 * cosd(40) + 0.5 * cosd(40) ** 8) * np.array(KD), N),
    # the lecture with the naive matrix of scale (1, 1, 1.5) (the plane does not move):
    # n = (0, 0, 1.5), not re-normalised; light at 75 deg, viewer on n:
    # b = 1.5 cos 75; r = -l + 2 (n.l) n = (-sin 75, 0, -cos 75 + 4.5 cos 75) so
    # r.c = 3.5 cos 75 = 0.906; I = (0.75 cos 75 + 0.5 (3.5 cos 75)^8) kd
    ("lecture-unnormalised-normal",
     dict(a=75, model="lecture", normal_matrix="model", transform={"scale": [1, 1, 1.5]}),
     (0.75 * cosd(75) + 0.5 * (3.5 * cosd(75)) ** 8) * np.array(KD), (0.0, 0.0, 1.5)),
    # the lecture, backlit: b = cos 120 = -0.5 is not clamped: I = -0.25 kd + 0, which
    # the framebuffer shows as black, while the Gouraud clamp test below shows the sign
    ("lecture-backlit", dict(a=120, model="lecture"), 0.5 * cosd(120) * np.array(KD), N),
]


@pytest.mark.parametrize("case_id, kwargs, expected, normal", CASES, ids=[c[0] for c in CASES])
def test_numpy_shade_matches_the_hand_value(case_id, kwargs, expected, normal):
    scene = plane_scene(**kwargs)
    got = shade(np.array([normal]), np.zeros((1, 3)), LightingParams.from_scene(scene, 0))
    np.testing.assert_allclose(got.unclamped[0], expected, atol=1e-9, err_msg=case_id)


def centre(img: np.ndarray) -> np.ndarray:
    h, w, _ = img.shape
    return img[h // 2, w // 2].astype(float)


@pytest.mark.render
@pytest.mark.parametrize("interpolation", ["fragment", "flat", "vertex"])
@pytest.mark.parametrize("case_id, kwargs, expected, normal", CASES, ids=[c[0] for c in CASES])
def test_glsl_matches_the_hand_value(render, case_id, kwargs, expected, normal, interpolation):
    img, _ = render(plane_scene(**kwargs, interpolation=interpolation))
    want = np.clip(expected, 0.0, 1.0) * 255.0
    got = centre(img)
    assert np.abs(got - want).max() <= 1.0, (case_id, interpolation, got, want)


@pytest.mark.render
@pytest.mark.parametrize("interpolation", ["fragment", "flat", "vertex"])
def test_back_of_an_open_surface_is_lit_like_its_front(render, interpolation):
    """Two-sided lighting: the plane seen from below (camera at -3 z), the light at 150 deg.

    The side facing the eye has normal -z; measured from it the light is 30 deg off and the
    viewer on it: the front-side numbers of ``phong-tilted-30``."""
    img, _ = render(plane_scene(a=150, b=180, interpolation=interpolation))
    want = np.clip(corrected(cosd(30), cosd(30) ** 10), 0, 1) * 255
    assert np.abs(centre(img) - want).max() <= 1.0, (centre(img), want)


@pytest.mark.render
@pytest.mark.parametrize("model", ["phong", "lambert"])
def test_gouraud_clamps_vertex_colours_before_interpolating(render, model):
    """Fixed-function Gouraud clamps each vertex colour, then interpolates.

    A 6 x 6 plane of 3 x 3 cells: the middle cell has corners (+-1, +-1) and is split along
    its diagonal (-1,-1)-(1,1), which passes through the centre of the image;
    diffuse only, Id = 2, kd = 0.8 (grey), a point light 1 above the corner (-1, -1).
    Corner A = (-1, -1): n.l = 1, I = 1.6, clamped to 1. Corner C = (1, 1): the light is
    sqrt(8 + 1) = 3 away, n.l = 1/3, I = 0.5333. The centre of the image is the middle of
    the diagonal (camera straight above, all vertices at one depth: linear interpolation):
    (1 + 0.5333) / 2 = 0.7667 = 195.5/255, where interpolating unclamped values would give
    (1.6 + 0.5333) / 2 > 1, i.e. 255.
    """
    grey = [2.0, 2.0, 2.0]
    scene = plane_scene(a=0, model=model, terms=("diffuse",), interpolation="vertex", size=6.0,
                        light_pos=[-1.0, -1.0, 1.0], light_colours=(grey, grey, grey),
                        kd=[0.8, 0.8, 0.8], view_angle=60.0, window=31)
    img, _ = render(scene)
    want = (1.0 + 0.8 * 2.0 / 3.0) / 2.0 * 255.0
    assert np.abs(centre(img) - want).max() <= 1.0, (centre(img), want)


@pytest.mark.render
def test_lecture_gouraud_interpolates_raw_brightness(render):
    """The lecture's vertex shader interpolates its raw brightness: no clamp at the vertex.

    The plane of the previous test, lecture model, diffuse only, kd = 2.4 (grey), a
    point light 1 above the corner A = (-1, -1): A has b = n.l = 1, I = 0.5 * 2.4 = 1.2
    (over 1, kept); C = (1, 1) has b = 1/3, I = 0.4. The centre: (1.2 + 0.4) / 2 = 0.8 =
    204/255; clamping A first would give (1 + 0.4) / 2 = 0.7 = 178.5/255.
    """
    scene = plane_scene(a=0, model="lecture", terms=("diffuse",), interpolation="vertex",
                        size=6.0, light_pos=[-1.0, -1.0, 1.0], kd=[2.4, 2.4, 2.4],
                        view_angle=60.0, window=31)
    img, _ = render(scene)
    want = (1.2 + 0.4) / 2 * 255
    assert np.abs(centre(img) - want).max() <= 1.0, (centre(img), want)
