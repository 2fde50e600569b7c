"""Values that must be ignored, and values that must not be: each checked in a render.

* A directional light is never attenuated (OpenGL 2.1, 2.14.1: a light at infinity has
  no distance), in every shading mode and model.
* A point light that carries a spot's leftover fields (``spot_cutoff``, ``spot_exponent``,
  ``direction``: written by hand; the commands warn about them) lights exactly like
  a point light; in OpenGL a cutoff on a positional light would make it a spot.
* ``[quality] metric = "p99"``: the mesh auto resolution chooses meets the 99th percentile,
  measured here with numpy on a render of our own, and the mean's choice does not.

Each has a positive control, so that a test cannot pass because nothing changed at all,
and the Gouraud cases are checked against Mesa's fixed-function OpenGL as well (an outside
oracle: glLight with GL's own rules for attenuation and cut-off).
"""

from __future__ import annotations

import numpy as np
import pytest
from fixed_function import available
from test_fixed_function import both  # ours and Mesa GL, compared off the silhouette

from vislight.core.metrics import erode
from vislight.scene import parse_scene

pytestmark = pytest.mark.render
MODES = [("phong", "flat"), ("phong", "vertex"), ("phong", "fragment"),
         ("blinn-phong", "fragment"), ("lecture", "fragment")]
NO_GL = available()


def scene_with(light: dict, model: str, interpolation: str, size=(200, 150)):
    return parse_scene({
        "window": {"size": list(size)},
        "camera": {"position": [0.3, 0.4, 2.6]},
        "shading": {"model": model, "interpolation": interpolation},
        "lights": [light],
        "objects": [{"shape": "sphere", "resolution": 24,
                     "material": {"ka": [0.1, 0.1, 0.1], "kd": [0.7, 0.5, 0.3],
                                  "ks": [0.6, 0.6, 0.6], "shininess": 20}}],
    })


def lit_pixels(img) -> int:
    return int((img.max(-1) > 0).sum())


@pytest.mark.parametrize(("model", "interpolation"), MODES, ids=lambda v: v)
def test_a_directional_light_ignores_attenuation(render, model, interpolation):
    base = {"type": "directional", "direction": [-0.4, -0.5, -1.0]}
    plain, _ = render(scene_with(base, model, interpolation))
    strong, _ = render(scene_with({**base, "attenuation": [0.2, 1.5, 3.0]}, model, interpolation))
    assert lit_pixels(plain) > 5000
    assert np.array_equal(plain, strong), np.abs(plain.astype(int) - strong).max()
    # control: the same attenuation on a point light at distance ~2.5 darkens the picture
    point = {"type": "point", "position": [1.0, 1.0, 2.0]}
    near, _ = render(scene_with(point, model, interpolation))
    far, _ = render(scene_with({**point, "attenuation": [0.2, 1.5, 3.0]}, model, interpolation))
    assert far.astype(int).sum() < 0.5 * near.astype(int).sum()


LEFTOVER = {"spot_cutoff": 12.0, "spot_exponent": 60.0, "direction": [1.0, 0.0, 0.0]}


@pytest.mark.parametrize(("model", "interpolation"), MODES, ids=lambda v: v)
def test_a_point_light_with_a_spots_leftover_fields_is_a_point_light(render, model,
                                                                     interpolation):
    point = {"type": "point", "position": [0.8, 0.9, 2.2]}
    plain, _ = render(scene_with(point, model, interpolation))
    leftover, _ = render(scene_with({**point, **LEFTOVER}, model, interpolation))
    assert lit_pixels(plain) > 5000
    assert np.array_equal(plain, leftover), np.abs(plain.astype(int) - leftover).max()
    # control: as a spot, the same fields (a narrow cone aimed away) leave it nearly dark
    spot, _ = render(scene_with({**point, **LEFTOVER, "type": "spot"}, model, interpolation))
    assert spot.astype(int).sum() < 0.5 * plain.astype(int).sum()


@pytest.mark.skipif(NO_GL is not None, reason=f"no fixed-function OpenGL: {NO_GL}")
@pytest.mark.parametrize("light", [
    {"type": "directional", "direction": [-0.4, -0.5, -1.0], "attenuation": [0.2, 1.5, 3.0]},
    {"type": "point", "position": [0.8, 0.9, 2.2], **LEFTOVER},
], ids=["directional-attenuated", "point-with-spot-fields"])
def test_the_same_lights_in_fixed_function_opengl(render, light):
    # OpenGL is given every field (tests/fixed_function.py): its own rules drop the
    # attenuation of a light at infinity; a point light there has the default cut-off 180
    diff, where = both(render, scene_with(light, "blinn-phong", "vertex",
                                                    size=(240, 180)))
    assert where.sum() > 8000
    assert diff[where].max() <= 2, (diff[where].max(), diff[where].mean())


def test_the_p99_metric_is_the_one_auto_resolution_meets(render):
    """Measured here, not read from the chooser: the p99 of |render - reference| over the
    interior pixels of our own full-size render of each choice (numpy's percentile)."""
    from vislight.core.reference import render_reference
    from vislight.lab.autores import BAND, choose_resolution
    from vislight.scene import apply_override

    s = parse_scene({"window": {"size": [200, 150]},
                     "objects": [{"shape": "sphere", "resolution": "auto",
                                  "material": {"shininess": 60.0}}]})
    tol = s.quality.tolerance
    reference = render_reference(s)
    exact = np.clip(np.asarray(reference.image, float), 0, 1) * 255

    def measured(resolution: int) -> tuple[float, float]:
        img, _ = render(apply_override(s, "objects.0.resolution", resolution))
        where = erode(img.max(-1) > 0, BAND) & erode(reference.mask, BAND)
        d = np.abs(img.astype(float) - exact)[where].ravel()
        return float(d.mean()), float(np.percentile(d, 99))

    by_mean = choose_resolution(s, 0)
    by_p99 = choose_resolution(apply_override(s, "quality.metric", "p99"), 0)
    mean_of_mean, p99_of_mean = measured(by_mean.resolution)
    _, p99_of_p99 = measured(by_p99.resolution)
    assert mean_of_mean <= tol
    assert p99_of_p99 <= tol, (by_p99.resolution, p99_of_p99)
    # the mean's choice misses the p99 target: a chooser that ignored the metric would fail
    assert p99_of_mean > tol, (by_mean.resolution, p99_of_mean)
    assert by_p99.resolution > by_mean.resolution
