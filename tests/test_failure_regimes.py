"""Where shading methods fail: each test states the failure, shows it happens, and that the
corrected method does not fail there. Errors are against the exact reference, in 1/255.
"""

from __future__ import annotations

import numpy as np
import pytest

from vislight.core import metrics
from vislight.core.reference import render_reference
from vislight.core.regimes import regime_warnings
from vislight.rendering.measure import measure, read_coverage
from vislight.scene import apply_override, parse_scene


def _cell_centre_direction(resolution: int) -> np.ndarray:
    """The direction from the sphere's centre to the middle of a UV-sphere cell near the
    equator: as far from every vertex as the tessellation allows."""
    theta = np.pi / resolution  # half a segment around
    step = np.pi / (resolution // 2)
    phi = step * (resolution // 4) + step / 2  # the middle of the ring below the equator
    return np.array([np.sin(phi) * np.cos(theta), np.sin(phi) * np.sin(theta), np.cos(phi)])


def _highlight_scene(interpolation: str, resolution: int = 12, shininess: float = 200.0):
    d = _cell_centre_direction(resolution)
    eye = (3.0 * d).tolist()
    up = np.cross(d, [0.0, 0.0, 1.0])
    up = np.cross(up, d)
    return parse_scene({
        "window": {"size": [200, 200]},
        "camera": {"position": eye, "focal_point": [0, 0, 0], "view_up": up.tolist()},
        # the light at the eye: the highlight sits where the normal points at the eye,
        # the middle of a cell
        "light": {"position": eye},
        "shading": {"interpolation": interpolation},
        "objects": [{"shape": "sphere", "radius": 0.5, "resolution": resolution,
                     "material": {"shininess": shininess}}],
    })


@pytest.mark.render
def test_gouraud_misses_a_highlight_inside_a_triangle():
    """Expected failure: with 12 segments (30 deg) and shininess 200 (a highlight ~7 deg
    wide), per-vertex lighting finds no highlight at any vertex and the highlight in the
    middle of the cell is lost (peak < 20 % of the reference's). Phong shading (per
    fragment) on the same mesh keeps it (> 90 %, within 2 pixels)."""
    gouraud = measure(_highlight_scene("vertex")).comparison
    phong = measure(_highlight_scene("fragment")).comparison
    (g,) = gouraud.highlights
    (p,) = phong.highlights
    assert g.reference_value > 120  # there is a bright highlight to miss
    assert g.ratio < 0.2
    assert p.ratio > 0.9 and p.distance_px <= 2.0
    assert gouraud.terms["specular"].max > 100 > phong.terms["specular"].max
    warns = regime_warnings(_highlight_scene("vertex"))
    assert any("highlight" in w and "narrower than a triangle" in w for w in warns)
    assert not any("narrower" in w for w in regime_warnings(_highlight_scene("fragment")))


@pytest.mark.render
def test_flat_never_converges_for_a_specular_highlight():
    """Expected failure: flat shading's max error on a shininess-100 sphere only halves as
    the segments double (one normal per face: first order) and stays visible (> 10/255) at
    256 segments; Phong shading is below 3/255 at 64 segments, a fifth of flat's at 256."""
    s = parse_scene({"window": {"size": [200, 150]},
                     "objects": [{"shape": "sphere", "resolution": 32,
                                  "material": {"shininess": 100.0}}]})
    flat, frag = {}, {}
    for res in (64, 128, 256):
        r = apply_override(s, "objects.0.resolution", res)
        flat[res] = measure(apply_override(r, "shading.interpolation", "flat"),
                            terms=False).comparison.error
        frag[res] = measure(r, terms=False).comparison.error
    assert flat[256].max > 10.0
    assert frag[64].max < 3.0
    # first order: doubling the segments at most halves flat's mean error (with a margin)
    assert flat[256].mean > 0.4 * flat[128].mean > 0.4 * 0.4 * flat[64].mean
    assert flat[256].max > 5 * frag[64].max
    assert any("flat shading never converges" in w
               for w in regime_warnings(apply_override(s, "shading.interpolation", "flat")))


@pytest.mark.render
@pytest.mark.parametrize("transform", [{"scale": [1.0, 1.0, 3.0]},
                                       {"shear": [0.9, 0.0, 0.0]}])
def test_naive_normal_matrix_fails_under_anisotropic_transforms(render, transform):
    """Expected failure: mat3(M) as the normal matrix leans the normals of a stretched or
    sheared sphere, > 5/255 mean error against the exact surface; the inverse transpose is
    within 1/255. Under a uniform scale both are right (the corrected model normalises)."""
    def scene(mode, tr):
        return parse_scene({
            "window": {"size": [200, 200]},
            "camera": {"position": [3.0, 1.8, 1.6], "view_up": [0, 0, 1],
                       "view_angle": 40.0},
            "shading": {"normal_matrix": mode},
            "objects": [{"shape": "sphere", "radius": 0.4, "resolution": 96,
                         "transform": tr}],
        })

    def err(mode, tr):
        exact = render_reference(scene("inverse-transpose", tr))
        img, view = render(scene(mode, tr))
        where = metrics.compared_pixels(read_coverage(view.plotter.ren_win), exact.mask)
        return metrics.error_stats(img, exact.image, where).mean

    assert err("model", transform) > 5.0
    assert err("inverse-transpose", transform) < 1.0
    uniform = {"scale": [2.0, 2.0, 2.0]}
    assert err("model", uniform) < 1.0
    assert any("normals lean" in w for w in regime_warnings(scene("model", transform)))
    assert not any("normals lean" in w for w in regime_warnings(scene("model", uniform)))


@pytest.mark.render
def test_lecture_diffuse_goes_negative_on_the_dark_side(render):
    """Expected failure: the lecture's b = dot(l, n) is not clamped: on the side facing
    away from the light the diffuse term is negative (-0.5*kd at worst), which the
    framebuffer clamps to black, ambient and all. The corrected Lambert term is never
    negative and the dark side keeps its ambient light."""
    base = {"window": {"size": [200, 150]},
            "camera": {"position": [0.0, 0.0, 3.0]},
            "light": {"position": [3.0, 0.0, 0.5]},  # from the side: half the sphere is dark
            "objects": [{"shape": "sphere", "resolution": 64,
                         "material": {"ka": [0.3, 0.3, 0.3], "kd": [0.8, 0.6, 0.4]}}]}
    lec = parse_scene({**base, "shading": {"model": "lecture"}})
    ref = render_reference(lec)
    dark = ref.mask & (ref.diffuse[..., 0] < -0.05)
    assert dark.sum() > 2000
    assert -0.5 * 0.8 - 1e-12 <= ref.diffuse.min() < -0.25  # 0.5 * b * kd, b down to -1
    img, view = render(lec)
    inner = metrics.erode(dark, 3) & metrics.erode(read_coverage(view.plotter.ren_win), 3)
    assert img[inner].max() == 0  # clamped to black
    corr = parse_scene({**base, "shading": {"model": "phong"}})
    ref_c = render_reference(corr)
    assert ref_c.diffuse.min() >= 0.0
    img_c, _ = render(corr)
    assert img_c[inner].min() >= round(0.3 * 0.3 * 255) - 1  # ambient survives
    assert any("negative on the dark side" in w for w in regime_warnings(lec))
    assert not any("negative" in w for w in regime_warnings(corr))


def test_lecture_brightness_follows_the_scale_it_does_not_renormalise():
    """Expected failure: the lecture model lights with |n| as the matrix leaves it, so a
    sphere scaled 2x uniformly is twice as bright with the naive matrix; the corrected
    model is unchanged. The warning says by how much."""
    def scene(model, scale):
        return parse_scene({"window": {"size": [160, 120]},
                            "shading": {"model": model, "normal_matrix": "model"},
                            "objects": [{"shape": "sphere", "radius": 0.5 / scale,
                                         "transform": {"scale": [scale] * 3}}]})

    a, b = render_reference(scene("lecture", 2.0)), render_reference(scene("lecture", 1.0))
    lit = a.mask & (b.diffuse[..., 0] > 0.05)
    assert np.allclose(a.diffuse[lit], 2.0 * b.diffuse[lit])
    c, d = render_reference(scene("phong", 2.0)), render_reference(scene("phong", 1.0))
    assert np.allclose(c.unclamped[c.mask], d.unclamped[c.mask])
    assert any("scales its brightness by 2" in w for w in regime_warnings(scene("lecture", 2.0)))
