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
    from vislight.render.measure import render_terms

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
    from vislight.render.measure import render_terms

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
    from vislight.render.measure import measure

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
