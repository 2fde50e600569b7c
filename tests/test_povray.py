"""vislight's renders against POV-Ray 3.7, an outside ray tracer nobody here wrote.

POV-Ray evaluates ambient, Lambert diffuse, Phong (``phong``/``phong_size``) and
Blinn-Phong (``specular``/``roughness`` = 1/n) on the exact analytic shapes under any
matrix (``tests/povray_scene.py`` says how a vislight scene maps to it). Each case renders
the same scene through vislight (our GLSL, per fragment, 128 segments) and POV-Ray at
160 x 120 and compares the interior pixels: covered in both, 2 pixels away from any
silhouette, and away from the edges inside a shape (a cylinder's rim, a cone's apex and
base rim), where POV-Ray's lambert image of the scene jumps by more than 24/255 between
neighbours (highlights included).

Measured here (``pytest tests/test_povray.py -s`` prints each case; 24 cases, 3,700-7,400
interior pixels each): mean 0.24-0.27/255 (0.41/255 on the backlit sphere, which is
mostly ambient at one 8-bit level), max 0.55-1.26/255 (the larger ones in highlights);
that is
vislight's 8-bit rounding (0.25/255 mean for uniform values) plus the tessellation. The
test allows mean 0.6/255 and max 2/255: a 3% change of the smallest term here (ambient,
0.15) moves every covered pixel by 1.15/255, doubling the mean; a 3% change of a
diffuse term of 0.5 moves the lit pixels by 3.8/255.
"""

from __future__ import annotations

import numpy as np
import pytest
from povray_scene import povray, render_pov

from vislight.rendering.readback import read_coverage
from vislight.scene import parse_scene

pytestmark = pytest.mark.render

MEAN_TOL, MAX_TOL = 0.6, 2.0

SHEAR = np.array([[1.0, 0.4, 0.0], [0.0, 1.0, 0.3], [0.0, 0.0, 1.0]])


def _rot(axis: int, deg: float) -> np.ndarray:
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    r = np.eye(3)
    r[i, i] = r[j, j] = c
    r[i, j], r[j, i] = -s, s
    return r


def _ellipsoid_matrix() -> list[list[float]]:
    m = np.eye(4)
    m[:3, :3] = _rot(0, 30) @ _rot(2, 20) @ SHEAR @ np.diag([1.4, 0.8, 0.6])
    return m.tolist()


MATERIAL = {"ka": [0.15, 0.1, 0.1], "kd": [0.7, 0.35, 0.25], "ks": [0.5, 0.5, 0.5],
            "shininess": 25.0}
CASES = {
    "sphere": {"objects": [{"shape": "sphere", "center": [0.2, 0.0, 0.0]}]},
    "ellipsoid": {"objects": [{"shape": "sphere", "transform": {"matrix": _ellipsoid_matrix()}}]},
    "cylinder": {"objects": [{"shape": "cylinder", "radius": 0.4, "height": 0.9,
                              "transform": {"rotate": [-60, 0, 20]}}]},
    "cone": {"objects": [{"shape": "cone", "radius": 0.45, "height": 1.0,
                          "transform": {"rotate": [-70, 10, 0]}}]},
    "torus": {"objects": [{"shape": "torus", "radius": 0.45, "tube_radius": 0.18,
                           "transform": {"rotate": [-50, 0, 0]}}]},
    # the light behind the sphere: only a rim is lit; highlights must stay off the dark side
    "backlit-sphere": {"light": {"position": [-2.0, 0.8, -1.2]},
                       "objects": [{"shape": "sphere"}]},
    "coloured-light": {"light": {"position": [-1.0, 1.5, 2.0], "ambient": [0.3, 0.5, 1.0],
                                 "diffuse": [1.0, 0.8, 0.3], "specular": [1.0, 0.8, 0.3]},
                       "objects": [{"shape": "sphere"}]},
    "directional": {"light": {"type": "directional", "direction": [-0.6, -0.3, -1.0]},
                    "objects": [{"shape": "sphere", "transform": {"scale": [1.3, 1.0, 0.8]}}]},
}


def _scene(case: str, model: str):
    data = {"window": {"size": [160, 120]}, "shading": {"model": model},
            "light": {"position": [1.5, 1.2, 2.0]}}
    data |= {k: v for k, v in CASES[case].items() if k != "objects"}
    data["objects"] = [{"resolution": 128, "material": MATERIAL, **o}
                       for o in CASES[case]["objects"]]
    return parse_scene(data)


def _erode(mask: np.ndarray, steps: int) -> np.ndarray:
    out = mask.copy()
    for _ in range(steps):
        m = out.copy()
        out[1:-1, 1:-1] = (m[1:-1, 1:-1] & m[:-2, 1:-1] & m[2:, 1:-1] & m[1:-1, :-2]
                           & m[1:-1, 2:])
        out[[0, -1], :] = False
        out[:, [0, -1]] = False
    return out


def interior(edges_img: np.ndarray, covered: np.ndarray) -> np.ndarray:
    """Covered pixels 2 away from silhouettes and 1 from the shapes' inner edges.

    ``edges_img`` is POV-Ray's lambert render of the scene (smooth but at the edges; a
    highlight would count as an edge)."""
    jump = np.zeros(covered.shape, bool)
    pov_img = edges_img
    d = np.abs(np.diff(pov_img, axis=0)).max(-1) > 24 / 255
    jump[1:] |= d
    jump[:-1] |= d
    d = np.abs(np.diff(pov_img, axis=1)).max(-1) > 24 / 255
    jump[:, 1:] |= d
    jump[:, :-1] |= d
    return _erode(covered, 2) & _erode(~jump, 1)


@pytest.fixture(scope="module")
def _pov():
    if povray() is None:
        pytest.fail("POV-Ray is not installed: run scripts/setup.sh as root "
                    "(apt-get install -y povray)")


@pytest.mark.parametrize("model", ["phong", "blinn-phong", "lambert"])
@pytest.mark.parametrize("case", sorted(CASES))
def test_render_matches_povray(_pov, render, tmp_path, case, model):
    scene = _scene(case, model)
    pov_img, pov_cov = render_pov(scene, tmp_path)
    edges = pov_img if model == "lambert" else render_pov(_scene(case, "lambert"), tmp_path)[0]
    img, view = render(scene)
    ours = img.astype(float) / 255.0
    cov = read_coverage(view.plotter.ren_win)
    # the silhouettes agree: coverage differs only along the edge
    assert np.mean(cov != pov_cov) < 0.02, np.mean(cov != pov_cov)
    inner = interior(edges, cov & pov_cov)
    assert inner.sum() > 1500, f"only {inner.sum()} interior pixels"
    diff = np.abs(ours - pov_img)[inner] * 255.0
    print(f"{case:15s} {model:12s} pixels {inner.sum():5d} mean {diff.mean():.3f}/255 "
          f"max {diff.max():.2f}/255")
    assert diff.mean() <= MEAN_TOL and diff.max() <= MAX_TOL, (diff.mean(), diff.max())
