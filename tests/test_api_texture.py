"""A textured actor lit by vislight: the texture multiplies our lit colour (docs/python-api.md).

The oracle is the same plane without the texture: where the texture is white the picture
is the untextured one, where it is pure red only the red channel is left, where it is
black the pixel is black (ambient, diffuse and specular alike), and the lit colour itself
(a directional light on a plane: one colour everywhere) is the untextured render's.
"""

from __future__ import annotations

import numpy as np
import pytest
from test_api_keywords import _plotter, _shot

import vislight as vl

pytestmark = pytest.mark.render

KW = {"kd": [0.5, 0.4, 0.3], "ka": [0.1, 0.1, 0.1], "ks": [0.25, 0.25, 0.25], "shininess": 10,
      "light": {"type": "directional", "direction": [0.3, 0.2, -1.0]}}


def _plane():
    import pyvista as pv

    plane = pv.Plane(i_size=1.0, j_size=1.0, i_resolution=4, j_resolution=4)
    return plane.texture_map_to_plane(inplace=False)


def _texture():
    """Three vertical bands, left to right: white, pure red, black (nearest filtering)."""
    import pyvista as pv

    img = np.zeros((6, 6, 3), np.uint8)
    img[:, 0:2] = (255, 255, 255)
    img[:, 2:4] = (255, 0, 0)
    tex = pv.Texture(img)
    tex.SetInterpolate(False)
    return tex


def _render(textured: bool) -> np.ndarray:
    pl = _plotter()
    pl.set_background("black")
    actor = pl.add_mesh(_plane(), texture=_texture() if textured else None)
    vl.apply_lighting(actor, pl, **KW)
    pl.view_xy()
    pl.camera.zoom(1.6)  # the plane fills the middle of the window
    img = _shot(pl)
    pl.close()
    return img


def test_the_texture_multiplies_our_lit_colour():
    plain, textured = _render(False), _render(True)
    h, w = plain.shape[:2]
    cols = np.flatnonzero(plain[h // 2].sum(-1) > 0)  # the plane's width as drawn
    left, right = cols[0], cols[-1]
    assert right - left > 0.5 * w
    third = (right - left) / 3
    for k, texel in enumerate(([1, 1, 1], [1, 0, 0], [0, 0, 0])):
        x = int(left + (k + 0.5) * third)
        lit = plain[h // 2 - 3: h // 2 + 4, x - 3: x + 4]  # the untextured lit colour
        assert lit.min() > 20 and lit.max() < 250  # lit, not clipped: a product can show
        want = lit * np.asarray(texel)
        got = textured[h // 2 - 3: h // 2 + 4, x - 3: x + 4]
        assert np.abs(got - want).max() <= 2, (k, got[3, 3], lit[3, 3])
    # the highlight is in the product too: the white band varies as the plain render does
    a, b = int(left + 0.1 * third), int(left + 0.9 * third)
    assert abs(int(plain[h // 2, a].sum()) - int(plain[h // 2, b].sum())) > 6
