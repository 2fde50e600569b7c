"""The image baselines can fail: a missing one, and a 3% change of any lighting term.

Noise measured here: the same render twice, and EGL against a GLX window under Xvfb (both
Mesa llvmpipe), over the 7 shipped scenes at 300 px: max 0/255, identical coverage. The
tolerance (``tests/image_compare.py``): over the covered pixels, at most 0.1% may differ by
more than 1/255 and the mean must stay under 0.3/255.
"""

from __future__ import annotations

import numpy as np
import pytest
from image_compare import compare_images

from vislight.core.resources import SCENES_DIR
from vislight.render.readback import read_coverage
from vislight.scene import apply_override, load_scene

pytestmark = pytest.mark.render


def _default():
    return apply_override(load_scene(SCENES_DIR / "default.toml"), "window.size", [240, 180])


def test_missing_baseline_fails(image_baseline):
    img = np.zeros((4, 4, 3), np.uint8)
    with pytest.raises(pytest.fail.Exception, match="missing baseline"):
        image_baseline("no_such_baseline_ever", img)


def test_the_same_render_twice_passes(render):
    a, view = render(_default())
    b, _ = render(_default())
    ok, summary = compare_images(a, b, read_coverage(view.plotter.ren_win))
    assert ok, summary
    assert np.array_equal(a, b)  # measured: renders here are bit-identical


TERMS = [("ka", "objects.0.material.ka"), ("kd", "objects.0.material.kd"),
         ("ks", "objects.0.material.ks"), ("Ia", "light.ambient"), ("Id", "light.diffuse"),
         ("Is", "light.specular")]


@pytest.mark.parametrize("name, key", TERMS, ids=[t[0] for t in TERMS])
def test_a_3_percent_change_of_any_term_fails(render, name, key):
    base = _default()
    ref, view = render(base)
    obj = base.objects[0]
    value = {"ka": obj.material.ka, "kd": obj.material.kd, "ks": obj.material.ks,
             "Ia": base.light.ambient, "Id": base.light.diffuse,
             "Is": base.light.specular}[name]
    img, _ = render(apply_override(base, key, [1.03 * v for v in value]))
    ok, summary = compare_images(img, ref, read_coverage(view.plotter.ren_win))
    assert not ok, f"a 3% change of {name} passed the baseline comparison: {summary}"
