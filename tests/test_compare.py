"""Error metrics against the reference, and the ``vislight compare`` command."""

from __future__ import annotations

import json

import numpy as np
import pytest

from vislight.cli import main
from vislight.core import metrics
from vislight.core.reference import render_reference
from vislight.scene import parse_scene

SCENE_TOML = """
[window]
size = [200, 150]
[[objects]]
shape = "sphere"
resolution = 24
shading = { interpolation = "vertex" }
material = { shininess = 80.0 }
"""


def test_erode_removes_a_band_of_the_given_width():
    m = np.zeros((20, 30), bool)
    m[5:15, 5:25] = True
    e = metrics.erode(m, 2)
    assert e.sum() == 6 * 16
    assert e[7, 7] and not e[6, 7]
    assert np.array_equal(metrics.erode(m, 0), m)
    # the image border counts as outside
    assert not metrics.erode(np.ones((5, 5), bool), 1)[0].any()


def test_error_stats_in_255_units():
    ref = np.full((4, 4, 3), 0.5)
    img = np.full((4, 4, 3), 128, np.uint8)
    img[0, 0] = (138, 128, 128)
    where = np.ones((4, 4), bool)
    st = metrics.error_stats(img, ref, where)
    base = abs(128 - 127.5)
    assert st.max == pytest.approx(10.5)
    assert st.mean == pytest.approx((47 * base + 10.5) / 48)
    assert st.rmse == pytest.approx(np.sqrt((47 * base**2 + 10.5**2) / 48))
    assert st.pixels == 16
    assert metrics.error_stats(img, ref, np.zeros((4, 4), bool)).pixels == 0


def test_compare_leaves_the_silhouette_band_out():
    s = parse_scene({"window": {"size": [120, 90]}, "objects": [{"shape": "sphere"}]})
    ref = render_reference(s)
    img = ref.as_uint8().copy()
    # wreck the silhouette ring only: the band hides it
    ring = ref.mask & ~metrics.erode(ref.mask, 2)
    img[ring] = 255
    c = metrics.compare(img, ref.mask, ref, band=2)
    assert c.error.max <= 0.5
    c0 = metrics.compare(img, ref.mask, ref, band=0)
    assert c0.error.max > 100


def _square_as_polygon():
    """A grey square (the exact image) and a coarser polygon drawn for it (the render).

    The polygon cuts a right triangle with 6-pixel legs off each corner (21 pixels each,
    3 of them more than 2 pixels inside both edges) and sticks a 4 x 4 tab out 3 to 6
    pixels above the top edge (every pixel of it more than 2 pixels outside).
    """
    from types import SimpleNamespace

    n, lo, hi, grey = 40, 8, 32, 100
    mask = np.zeros((n, n), bool)
    mask[lo:hi, lo:hi] = True
    ref = SimpleNamespace(image=np.where(mask[..., None], grey / 255.0, 0.0) * np.ones(3),
                          mask=mask, object_id=np.where(mask, 0, -1))
    poly = mask.copy()
    i, j = np.indices((6, 6))
    cut = i + j < 6
    poly[lo:lo + 6, lo:lo + 6] &= ~cut
    poly[lo:lo + 6, hi - 6:hi] &= ~cut[:, ::-1]
    poly[hi - 6:hi, lo:lo + 6] &= ~cut[::-1, :]
    poly[hi - 6:hi, hi - 6:hi] &= ~cut[::-1, ::-1]
    poly[lo - 6:lo - 2, 18:22] = True
    render = np.where(poly[..., None], grey, 0).astype(np.uint8) * np.ones(3, np.uint8)
    return render, poly, ref, grey


def test_counted_metric_counts_a_coarser_polygon_drawn_for_a_square():
    render, poly, ref, grey = _square_as_polygon()
    c = metrics.compare(render, poly, ref, band=2)  # counted is the default
    assert c.silhouettes == "counted"
    # the square less 2 px inside its outline (20 x 20), plus the tab outside the band
    assert c.error.pixels == 20 * 20 + 16
    assert (c.missed, c.extra) == (4 * 3, 16)
    assert c.error.mean == pytest.approx(grey * (12 + 16) / 416)
    assert c.error.max == grey
    assert c.to_dict()["missed"] == 12 and c.to_dict()["extra"] == 16
    # band 0: every pixel of either shape; every cut-off pixel counts
    c0 = metrics.compare(render, poly, ref, band=0)
    assert (c0.error.pixels, c0.missed, c0.extra) == (24 * 24 + 16, 4 * 21, 16)
    assert c0.error.mean == pytest.approx(grey * (84 + 16) / 592)
    # the banded figure (the lighting alone) sees nothing wrong: it is kept as an option
    b = metrics.compare(render, poly, ref, band=2, silhouettes="banded")
    assert b.silhouettes == "banded" and b.error.max == 0 and b.missed == b.extra == 0
    assert b.error.pixels == int((metrics.erode(poly, 2) & metrics.erode(ref.mask, 2)).sum())
    with pytest.raises(ValueError, match="silhouettes"):
        metrics.compare(render, poly, ref, silhouettes="both")


def test_counted_band_lies_either_side_of_the_exact_outline_only():
    m = np.zeros((12, 12), bool)
    m[4:8, 4:8] = True
    band = metrics.silhouette_band(m, 1)
    assert band.sum() == 6 * 6 - 2 * 2  # one ring outside, one inside
    assert not band[5:7, 5:7].any() and band[3, 3] and band[4, 4] and not band[2, 2]
    # a render offset by 1 px (inside the band) costs nothing; by 3 px it does
    render = np.roll(m, 1, axis=1)
    assert metrics.counted_pixels(render, m, 1).sum() == 2 * 2
    far = np.roll(m, 3, axis=1)
    assert metrics.counted_pixels(far, m, 1).sum() > 2 * 2


def test_highlight_shift_is_found():
    s = parse_scene({"window": {"size": [160, 120]}, "objects": [{"shape": "sphere"}],
                     "shading": {"terms": ["specular"]}})
    ref = render_reference(s)
    spec = ref.as_uint8()
    moved = np.roll(spec, 6, axis=1)
    hl = metrics.highlights(moved, ref.specular, ref.object_id, metrics.erode(ref.mask, 8))
    assert len(hl) == 1
    assert hl[0].distance_px == pytest.approx(6.0, abs=1.0)
    same = metrics.highlights(spec, ref.specular, ref.object_id, ref.mask)
    assert same[0].distance_px == 0.0 and same[0].ratio == pytest.approx(1.0, abs=0.01)


@pytest.mark.render
def test_render_terms_sum_to_the_render_where_nothing_clamps(render):
    from vislight.rendering.measure import render_terms

    s = parse_scene({"window": {"size": [200, 150]},
                     "objects": [{"shape": "sphere", "resolution": 48}]})
    img, view = render(s)
    terms = render_terms(view)
    total = sum(terms[t].astype(int) for t in ("ambient", "diffuse", "specular"))
    unclamped = img.max(axis=2) < 250
    assert unclamped.sum() > 5000
    assert np.abs(total - img.astype(int))[unclamped].max() <= 2  # one rounding per term
    assert all(terms[t].max() > 20 for t in terms)


@pytest.mark.render
def test_render_terms_follow_object_overrides_and_restore_them(render):
    from vislight.rendering.measure import render_terms

    s = parse_scene({"window": {"size": [200, 150]},
                     "objects": [{"shape": "sphere", "resolution": 48,
                                  "shading": {"terms": ["diffuse"]}}]})
    img, view = render(s)
    terms = render_terms(view)
    assert terms["specular"].max() > 100  # switched on despite the object's override
    assert view.scene.objects[0].shading.terms == ["diffuse"]
    assert np.array_equal(view.image(), img)


@pytest.mark.render
def test_measure_per_term_figures_and_vertex_highlight_failure():
    from vislight.rendering.measure import measure

    s = parse_scene({"window": {"size": [200, 150]},
                     "objects": [{"shape": "sphere", "resolution": 16,
                                  "material": {"shininess": 200.0}}],
                     "shading": {"interpolation": "vertex"}})
    m = measure(s)
    c = m.comparison
    assert set(c.terms) == {"ambient", "diffuse", "specular"}
    assert c.terms["ambient"].max <= 0.5  # ambient is constant: only rounding
    assert c.terms["specular"].max > c.terms["diffuse"].max
    assert c.highlights and c.highlights[0].ratio < 0.5  # Gouraud misses the highlight


@pytest.mark.render
def test_cli_compare_json_and_heatmap(tmp_path, capsys):
    scene = tmp_path / "s.toml"
    scene.write_text(SCENE_TOML)
    heat = tmp_path / "h.png"
    rc = main(["compare", str(scene), "--json", "--heatmap", str(heat)])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    for key in ("error_mean", "error_rmse", "error_p99", "error_max", "terms", "highlights"):
        assert key in out
    assert out["error_mean"] > 1.0  # vertex lighting at 24 segments is visibly off
    assert out["error_p99"] >= out["error_mean"]
    assert set(out["terms"]) == {"ambient", "diffuse", "specular"}
    from PIL import Image

    im = Image.open(heat)
    assert im.format == "PNG" and im.size[0] > 3 * 200


@pytest.mark.render
def test_cli_compare_text_and_overrides(tmp_path, capsys):
    scene = tmp_path / "s.toml"
    scene.write_text(SCENE_TOML)
    rc = main(["compare", str(scene), "--no-terms", "--size", "160x120",
               "--set", "shading.interpolation=fragment", "--set", "objects.0.resolution=128"])
    assert rc == 0
    text = capsys.readouterr().out
    assert "mean" in text and "p99" in text
    mean = float(text.split("mean")[1].split()[0])
    assert mean < 1.0


@pytest.mark.render
def test_cli_compare_bad_scene_exits_2(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text('[light]\nposition = [1, 2]\n')
    assert main(["compare", str(bad)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "bad.toml" in err and "[light].position" in err


@pytest.mark.render
def test_cli_compare_mesh_exits_2(tmp_path, capsys):
    (tmp_path / "tri.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    s = tmp_path / "m.toml"
    s.write_text('[[objects]]\nshape = "mesh"\npath = "tri.obj"\n')
    assert main(["compare", str(s)]) == 2
    err = capsys.readouterr().err
    assert "no analytic reference for meshes" in err and "[[objects]][0].shape" in err


@pytest.mark.render
def test_cli_compare_negative_band_exits_2(tmp_path, capsys):
    scene = tmp_path / "s.toml"
    scene.write_text(SCENE_TOML)
    assert main(["compare", str(scene), "--band", "-1"]) == 2
    err = capsys.readouterr().err
    assert err == "error: --band: expected a band of 0 or more pixels, got -1\n"


@pytest.mark.render
def test_cli_compare_warns_when_no_pixel_is_compared(tmp_path, capsys):
    scene = tmp_path / "s.toml"
    scene.write_text(SCENE_TOML)
    rc = main(["compare", str(scene), "--no-terms", "--size", "160x120", "--band", "500"])
    assert rc == 0
    out = capsys.readouterr()
    assert "on 0 pixels" in out.out
    assert "warning:" in out.err and "no pixel is covered" in out.err
