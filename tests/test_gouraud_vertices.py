"""Gouraud per vertex: vislight's vertex colours against hand values and Mesa's
fixed-function OpenGL lighting (Gouraud by definition), on the same mesh.

The mesh (a 24-segment sphere, turned) is drawn as points, one pixel each, so every pixel
that a vertex falls in holds that vertex's lit colour, with no interpolation: in vislight
(our Gouraud vertex stage, ``interpolation = "vertex"``), and in fixed-function OpenGL
(``tests/fixed_function_gl.py``: GL_POINTS with glLight/glMaterial, local viewer, no
global ambient; a compatibility context from EGL through PyOpenGL, in a subprocess).

The hand value of a vertex at ``p`` with unit normal ``n`` (world space), light at ``L``,
eye at ``E``: ``l = (L - p)/|L - p|``, ``v = (E - p)/|E - p|``, ``h = (l + v)/|l + v|``;
``I = clamp(Ia ka + Id kd max(n.l, 0) + Is ks [n.l > 0] max(n.h, 0)^s, 0, 1)`` per channel
(OpenGL 2.1 spec, section 2.14.1, with one light and no attenuation).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from vislight.core.geometry import sphere
from vislight.core.transforms import compose

pytestmark = pytest.mark.render

SIZE = 121
EYE = np.array([0.0, 0.0, 2.5])
VIEW_ANGLE = 30.0
LIGHT = np.array([1.2, 0.9, 1.6])
IA, ID, IS = [0.3, 0.3, 0.4], [0.9, 0.8, 0.7], [1.0, 1.0, 0.8]
KA, KD, KS = [0.3, 0.2, 0.1], [0.7, 0.5, 0.3], [0.6, 0.6, 0.5]
SHININESS = 12.0
ROTATE = [20.0, 35.0, 10.0]


def _scene():
    from vislight.scene import parse_scene

    return parse_scene({
        "window": {"size": [SIZE, SIZE]},
        "camera": {"position": EYE.tolist(), "focal_point": [0, 0, 0], "view_up": [0, 1, 0],
                   "view_angle": VIEW_ANGLE},
        "light": {"position": LIGHT.tolist(), "ambient": IA, "diffuse": ID, "specular": IS},
        "shading": {"model": "blinn-phong", "interpolation": "vertex"},
        "objects": [{"shape": "sphere", "radius": 0.5, "resolution": 24,
                     "transform": {"rotate": ROTATE},
                     "material": {"ka": KA, "kd": KD, "ks": KS, "shininess": SHININESS}}],
    })


def _world_vertices():
    mesh = sphere(0.5, 24)
    m = compose(rotate=ROTATE)[:3, :3]  # a rotation: normals turn with the points
    pts, nrm = mesh.points @ m.T, mesh.normals @ m.T
    pts, idx = np.unique(np.round(pts, 12), axis=0, return_index=True)  # the seam's twins
    return pts, nrm[idx] / np.linalg.norm(nrm[idx], axis=1, keepdims=True)


def _hand_colours(p, n):
    def unit(a):
        return a / np.linalg.norm(a, axis=-1, keepdims=True)

    lv, vv = unit(LIGHT - p), unit(EYE - p)
    hv = unit(lv + vv)
    ndl = np.sum(n * lv, -1, keepdims=True)
    ndh = np.sum(n * hv, -1, keepdims=True)
    spec = np.where(ndl > 0, np.maximum(ndh, 0.0) ** SHININESS, 0.0)
    c = (np.array(IA) * KA + np.array(ID) * KD * np.maximum(ndl, 0.0)
         + np.array(IS) * KS * spec)
    return np.clip(c, 0.0, 1.0) * 255.0


def _pixels(p):
    """The pixel (row, col) each world point falls in: camera on +z looking at the origin."""
    t = np.tan(np.radians(VIEW_ANGLE) / 2.0)
    depth = EYE[2] - p[:, 2]
    x, y = p[:, 0] / (depth * t), p[:, 1] / (depth * t)
    col, row = (x + 1) * SIZE / 2, (1 - y) * SIZE / 2
    return np.floor(row).astype(int), np.floor(col).astype(int), col % 1, row % 1


def _selected(p, n):
    """Vertices facing the eye, alone in their pixel and not near a pixel border."""
    rows, cols, fx, fy = _pixels(p)
    facing = np.sum(n * (EYE - p), 1) / np.linalg.norm(EYE - p, axis=1) > 0.3
    key = rows * SIZE + cols
    _, counts = np.unique(key, return_counts=True)
    alone = np.isin(key, np.unique(key)[counts == 1])
    inner = (np.abs(fx - 0.5) < 0.45) & (np.abs(fy - 0.5) < 0.45)
    return facing & alone & inner, rows, cols


@pytest.fixture(scope="module")
def vislight_points():
    from vislight.rendering.scene_view import SceneView

    view = SceneView(_scene())
    prop = view.objects[0].actor.GetProperty()
    prop.SetRepresentationToPoints()
    prop.SetPointSize(1.0)
    img = view.image()
    view.close()
    return img


def test_vertex_colours_match_the_hand_values(vislight_points):
    p, n = _world_vertices()
    sel, rows, cols = _selected(p, n)
    assert sel.sum() >= 25, sel.sum()
    got = vislight_points[rows[sel], cols[sel]].astype(float)
    want = _hand_colours(p[sel], n[sel])
    err = np.abs(got - want)
    assert err.max() <= 1.0, (err.max(), got[err.max(1).argmax()], want[err.max(1).argmax()])
    assert (want >= 254.5).any() or (want.max() > 200)  # a bright vertex is among them


def test_vertex_colours_match_mesa_fixed_function(vislight_points, tmp_path):
    pytest.importorskip("OpenGL", reason="PyOpenGL (the test extra) is not installed")
    p, n = _world_vertices()
    view = np.eye(4)
    view[2, 3] = -EYE[2]
    np.savez(tmp_path / "in.npz", points=p, normals=n, size=[SIZE, SIZE], view_angle=VIEW_ANGLE,
             view=view, light_position=LIGHT, ia=IA, id=ID, is_=IS, ka=KA, kd=KD, ks=KS,
             shininess=SHININESS, **{"is": IS})
    res = subprocess.run([sys.executable, str(Path(__file__).with_name("fixed_function_gl.py")),
                          str(tmp_path / "in.npz"), str(tmp_path / "out.npy")],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr[-3000:]
    mesa = np.load(tmp_path / "out.npy")
    sel, rows, cols = _selected(p, n)
    ours = vislight_points[rows[sel], cols[sel]].astype(int)
    theirs = mesa[rows[sel], cols[sel]].astype(int)
    assert theirs.max() > 100, "fixed-function drew nothing"
    err = np.abs(ours - theirs)
    print(f"\nGouraud vertices vs Mesa fixed-function: {sel.sum()} vertices, "
          f"mean {err.mean():.3f}/255, max {err.max()}/255")
    assert err.max() <= 1, (err.max(), ours[err.max(1).argmax()], theirs[err.max(1).argmax()])
