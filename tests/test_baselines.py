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
from vislight.rendering.readback import read_coverage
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


_LIGHT = "lights.0" if "lights" in type(_default()).model_fields else "light"
TERMS = [("ka", "objects.0.material.ka"), ("kd", "objects.0.material.kd"),
         ("ks", "objects.0.material.ks"), ("Ia", f"{_LIGHT}.ambient"),
         ("Id", f"{_LIGHT}.diffuse"), ("Is", f"{_LIGHT}.specular")]


@pytest.mark.parametrize("name, key", TERMS, ids=[t[0] for t in TERMS])
def test_a_3_percent_change_of_any_term_fails(render, name, key):
    base = _default()
    ref, view = render(base)
    obj = base.objects[0]
    light = base.lights[0] if _LIGHT != "light" else base.light
    value = {"ka": obj.material.ka, "kd": obj.material.kd, "ks": obj.material.ks,
             "Ia": light.ambient, "Id": light.diffuse, "Is": light.specular}[name]
    img, _ = render(apply_override(base, key, [1.03 * v for v in value]))
    ok, summary = compare_images(img, ref, read_coverage(view.plotter.ren_win))
    assert not ok, f"a 3% change of {name} passed the baseline comparison: {summary}"


def test_a_failed_comparison_names_the_versions_the_baselines_expect(image_baseline):
    import json

    from conftest import BASELINES, STACK_FILE

    stack = json.loads(STACK_FILE.read_text())
    assert {"vtk", "pyvista", "numpy", "opengl_renderer", "opengl_version"} <= set(stack)
    ref = np.asarray(__import__("PIL.Image").Image.open(BASELINES / "scene_default.png").convert("RGB"))
    with pytest.raises(pytest.fail.Exception) as failed:
        image_baseline("scene_default", 255 - ref)
    message = str(failed.value)
    assert f"baselines made with vtk {stack['vtk']}" in message
    assert stack["opengl_version"] in message and "this run: vtk" in message
