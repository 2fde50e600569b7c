"""The probe and the lessons shade a point as the GLSL does: one function, checked at pixels.

``vislight.core.shading_point`` is the one place that decides the normal our shader lights
with (the normal matrix, the lecture's length, the side). Here the probe's
:func:`probe_point` and the lessons' :func:`light_at` are compared with the pixel the shader
drew at the same point, for every model, interpolation and light kind, on a closed sphere
and on a plane seen from behind one-sided and two-sided, where the lessons once said
``n.l = +1`` and a diffuse colour while the render (and the exact reference) was black.

The oracle is the rendered pixel (our GLSL on llvmpipe): the probe's sum, clamped and
quantised, must be within 2/255 of it at pixel centres that lie well inside one triangle's
image (the pick uses the same perspective-correct barycentric weights the rasteriser does).
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from vislight.rendering.pick import pick_surface
from vislight.rendering.scene_view import SceneView
from vislight.scene import parse_scene

pytestmark = pytest.mark.render

MODELS = ("lambert", "phong", "blinn-phong", "lecture")
MODES = ("flat", "vertex", "fragment")
LIGHTS = {
    "point": {"type": "point", "position": [1.5, 1.2, 2.5]},
    "directional": {"type": "directional", "direction": [-0.4, -0.3, -1.0]},
    "spot": {"type": "spot", "position": [0.8, 0.6, 2.5], "direction": [-0.3, -0.25, -1.0],
             "spot_cutoff": 35.0, "spot_exponent": 2.0},
}
#: surfaces: (objects, camera position, two_sided)
SURFACES = {
    "sphere": ([{"shape": "sphere", "radius": 0.8, "resolution": 16}], [0.3, 0.4, 3.0], "auto"),
    "plane-behind-one-sided": ([{"shape": "plane", "size": [2.0, 2.0], "resolution": 6}],
                               [0.2, 0.3, -3.0], False),
    "plane-behind-two-sided": ([{"shape": "plane", "size": [2.0, 2.0], "resolution": 6}],
                               [0.2, 0.3, -3.0], True),
}
#: pixels probed (fractions of the window), away from the outline
SPOTS = ((0.5, 0.5), (0.42, 0.58), (0.6, 0.45), (0.47, 0.4), (0.55, 0.62), (0.38, 0.47))


def _scene(surface: str, model: str, mode: str, light: str, camera_side: bool = False):
    objects, eye, both = SURFACES[surface]
    li = dict(LIGHTS[light])
    if camera_side:  # the light moved to the camera's side of the plane (z < 0)
        li = {k: ([v[0], v[1], -v[2]] if k in ("position", "direction") else v)
              for k, v in li.items()}
    return parse_scene({
        "window": {"size": [240, 180], "background": [0.0, 0.0, 0.0]},
        "camera": {"position": eye, "focal_point": [0, 0, 0], "view_up": [0, 1, 0]},
        "objects": [{**o, "material": {"ka": [0.1, 0.1, 0.1], "kd": [0.8, 0.3, 0.2],
                                       "ks": [0.6, 0.6, 0.6], "shininess": 12.0}}
                    for o in objects],
        "lights": [li],
        "lighting": {"two_sided": both, "global_ambient": [0.0, 0.0, 0.0]},
        "shading": {"model": model, "interpolation": mode},
    })


@pytest.fixture(scope="module")
def view():
    v = SceneView(_scene("sphere", "phong", "fragment", "point"))
    yield v
    v.close()


def _inside_one_triangle(view, x: int, y: int):
    """The pick at a pixel centre, if the pixels around it show the same triangle."""
    pick = pick_surface(view, x + 0.5, y + 0.5)
    if pick is None:
        return None
    for dx, dy in itertools.product((-0.75, 0.75), (-0.75, 0.75)):
        other = pick_surface(view, x + 0.5 + dx, y + 0.5 + dy)
        if other is None or other.cell != pick.cell:
            return None
    return pick


@pytest.mark.parametrize("camera_side", [False, True], ids=["light-front", "light-camera-side"])
@pytest.mark.parametrize("surface", list(SURFACES))
@pytest.mark.parametrize("light", list(LIGHTS))
@pytest.mark.parametrize("model", MODELS)
def test_the_probe_reads_the_pixel_the_shader_drew(view, surface, light, model, camera_side):
    from vislight_ui.probe import probe_point

    checked = 0
    for mode in MODES:
        scene = _scene(surface, model, mode, light, camera_side)
        view.set_scene(scene, "")
        img = view.image()
        h, w = img.shape[:2]
        for fx, fy in SPOTS:
            x, y = int(fx * w), int(fy * h)
            pick = _inside_one_triangle(view, x, y)
            if pick is None:
                continue
            res = probe_point(scene, view, pick.index, pick.cell, pick.weights, pick.point)
            want = np.round(res.total * 255.0)
            got = img[h - 1 - y, x].astype(float)
            assert np.abs(got - want).max() <= 2.0, (mode, (x, y), got, want)
            checked += 1
    assert checked >= 9  # half the probed pixels lie well inside one triangle


@pytest.mark.parametrize("light", list(LIGHTS))
@pytest.mark.parametrize("model", MODELS)
def test_a_plane_seen_from_behind_one_sided_is_lit_in_the_lesson_as_on_screen(view, light,
                                                                            model):
    """The lessons' point (the camera's ray to the centre) against the pixel there."""
    from vislight.lessons import light_at_view_point

    scene = _scene("plane-behind-one-sided", model, "fragment", light, camera_side=True)
    view.set_scene(scene, "")
    img = view.image()
    found = light_at_view_point(scene, 0)
    assert found is not None
    # the pixel the camera's ray to the centre passes through: the window's middle
    h, w = img.shape[:2]
    got = img[h // 2, w // 2].astype(float)
    want = np.round(np.clip(found.color, 0.0, 1.0) * 255.0)
    assert np.abs(got - want).max() <= 2.0, (got, want)
    # one-sided and seen from behind: the front normal, facing away from the camera and
    # from a light on the camera's side: no diffuse light on the side shown
    assert found.normal[2] > 0.99
    # (the lecture's shader has no max(0, n.l): its diffuse term goes negative there)
    assert float(found.diffuse.max()) <= 0.0
