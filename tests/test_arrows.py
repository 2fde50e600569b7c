"""Normals drawn as arrows: the overlay, its density rule, both normal matrices, a screenshot."""

from __future__ import annotations

import numpy as np
import pytest

from vislight.rendering.arrows import (
    COLORS,
    TECHNIQUES,
    ArrowSet,
    NormalArrows,
    priority_order,
)
from vislight.scene import apply_override, parse_scene

pytestmark = pytest.mark.render


def ellipsoid(**arrows):
    return parse_scene({
        "window": {"size": [240, 180]},
        "camera": {"position": [3.4, 1.6, 1.2], "view_up": [0, 0, 1], "view_angle": 40.0},
        "arrows": {"show": True, **arrows},
        "objects": [{"shape": "sphere", "radius": 0.4, "resolution": 32,
                     "transform": {"scale": [1.0, 1.0, 3.0]}}],
    })


def _near(img, color, tol=40):
    c = np.asarray(color) * 255
    return np.all(np.abs(img.astype(float) - c) < tol, axis=2)


def test_arrows_screenshot_both_normal_matrices(render, image_baseline):
    img, view = render(ellipsoid(which="both", density=14))
    ov = NormalArrows.of(view)
    n_it, n_model = ov.counts[(0, "inverse-transpose")], ov.counts[(0, "model")]
    assert n_it == n_model > 20
    # both colours are on screen, and the model's arrows lean away from the true normals
    assert _near(img, COLORS["inverse-transpose"]).sum() > 100
    assert _near(img, COLORS["model"]).sum() > 100
    err = ov.error_deg(0, "model")
    assert err.shape == (view.objects[0].mesh.n_points,)
    assert np.nanmax(err) == pytest.approx(2 * np.degrees(np.arctan(3.0)) - 90, abs=1.0)
    assert np.nanmax(ov.error_deg(0, "inverse-transpose")) < 1e-6
    image_baseline("arrows_ellipsoid_both", img)


def test_arrows_coloured_by_error_with_a_colour_bar(render):
    img, view = render(ellipsoid(which="model", color_by_error=True))
    ov = NormalArrows.of(view)
    assert ov.bar.GetVisibility() and view.renderer.HasViewProp(ov.bar)
    assert ov.vmax == 60.0  # the largest error, 53 degrees, rounded up to a round angle
    colours = img[img.max(axis=2) > 60].reshape(-1, 3)
    assert len(np.unique(colours // 32, axis=0)) > 8  # a range of colours, not one


def test_colour_bar_title_stays_inside_a_narrow_window(render):
    scene = apply_override(ellipsoid(which="model", color_by_error=True), "window.size",
                           [200, 150])
    img, view = render(scene)
    assert NormalArrows.of(view).bar.GetVisibility()
    # the white title "error (deg)" at the top right: none of it runs into the right edge
    top_right = img[:40, -4:].astype(int)
    assert (top_right.min(axis=2) > 150).sum() == 0
    assert (img[:40, 100:].min(axis=2) > 150).sum() > 20  # and it is drawn


def test_density_follows_the_projected_area_and_zoom(render):
    bare = parse_scene({"window": {"size": [300, 240]},
                        "objects": [{"shape": "sphere", "resolution": 96}]})
    img, view = render(bare)
    area = int(np.sum(img.max(axis=2) > 0))
    view.set_scene(apply_override(bare, "arrows.show", True), "arrows.show")
    view.render()
    ov = NormalArrows.of(view)
    n12 = ov.count
    # about one per 12x12 pixels (the excess: cells cut by the silhouette)
    assert 0.7 * area / 144 < n12 <= 1.2 * area / 144
    # zoom in: the count follows, with no scene edit (as an interactive camera does)
    cam = view.renderer.GetActiveCamera()
    cam.Dolly(1.5)
    before = ov.selections
    view.render()
    assert ov.selections == before + 1 and ov.count > 1.5 * n12
    view.render()  # nothing moved: no new choice
    assert ov.selections == before + 1
    view.set_scene(apply_override(view.scene, "arrows.density", 24.0), "arrows.density")
    view.render()
    assert ov.count < 0.4 * n12 * 2.25
    view.set_scene(apply_override(view.scene, "arrows.density", "all"), "arrows.density")
    view.render()
    mesh = view.objects[0].mesh
    assert ov.count == mesh.n_points  # every vertex, front and back


def test_arrows_spread_evenly_over_the_surface():
    from vislight.core.geometry import sphere
    from vislight.rendering.arrows import candidates

    m = sphere(0.5, 64)  # vertices crowd at the poles, the area does not
    c = candidates(m)
    first = m.points[c.order.prefix(400)]
    polar = np.mean(np.abs(first[:, 2]) > 0.45)  # caps holding 10% of the area
    assert 0.04 < polar < 0.18
    assert np.mean(np.abs(m.points[:, 2]) > 0.45) > 0.2  # while a quarter of the vertices
    assert sorted(priority_order(np.ones(5), seed=1)) == list(range(5))
    # the lazily sorted prefix is the prefix of the full order
    from vislight.rendering.arrows import PriorityOrder

    w = np.random.default_rng(3).uniform(0.1, 1.0, 50000)
    lazy = PriorityOrder(w, seed=2)
    head = lazy.prefix(100).copy()
    assert np.array_equal(lazy.prefix(30000)[:100], head)
    assert np.array_equal(priority_order(w, seed=2)[:30000], lazy.prefix(30000))


def test_zero_normals_get_no_arrow(render):
    scene = parse_scene({"window": {"size": [200, 150]}, "camera": {"position": [1.5, 1.0, 2.0]},
                         "arrows": {"show": True, "density": "all"},
                         "objects": [{"shape": "cone", "resolution": 12, "apex": "zero"}]})
    _img, view = render(scene)
    ov = NormalArrows.of(view)
    aset = ov.sets[(0, "inverse-transpose")]
    assert ov.count == view.objects[0].mesh.n_points - 1  # all but the zero apex
    pts = np.asarray(aset.poly.GetPoints().GetData())
    assert np.all(np.isfinite(pts))
    shaft = pts.reshape(-1, 4, 3)
    assert np.all(np.linalg.norm(shaft[:, 1] - shaft[:, 0], axis=1) > 1e-6)


def test_show_off_and_one_overlay_per_view(render):
    img_on, view = render(ellipsoid())
    ov = NormalArrows.of(view)
    assert ov.count > 0
    view.set_scene(apply_override(view.scene, "arrows.show", False), "arrows.show")
    img_off = view.image()
    assert ov.count == 0 and not ov.sets
    assert np.mean(np.any(img_on != img_off, axis=2)) > 0.01
    # a GUI that appends its own overlay: that one draws, the built-in one stands down
    view.set_scene(apply_override(view.scene, "arrows.show", True), "arrows.show")
    mine = NormalArrows()
    view.overlays.append(mine)
    mine.apply(view, "")
    img2 = view.image()
    assert NormalArrows.of(view) is mine and mine.count > 0 and ov.count == 0 and not ov.sets
    assert np.mean(np.any(img2 != img_on, axis=2)) < 0.01  # drawn once, not twice


@pytest.mark.parametrize("technique", TECHNIQUES)
def test_every_glyph_technique_draws(technique):
    import pyvista as pv

    pl = pv.Plotter(off_screen=True, window_size=[200, 150])
    try:
        aset = ArrowSet(technique)
        pl.renderer.AddActor(aset.actor)
        base = np.array([[0.0, 0.0, 0.0], [0.3, 0.0, 0.0]])
        aset.set_arrows(base, np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
                        np.array([[0.0, 0.0, -1.0]]), 0.5, None)
        aset.set_color((1.0, 0.0, 0.0))
        pl.camera_position = [(0.15, 0.2, 2.0), (0.15, 0.2, 0.0), (0, 1, 0)]
        img = pl.screenshot(return_img=True)
        assert aset.count == 2 and np.sum(img[..., 0] > 128) > 20
    finally:
        pl.close()


def test_normals_command_renders_arrows(tmp_path, capsys):
    from PIL import Image

    from vislight.cli import main

    out = tmp_path / "n.png"
    scene = tmp_path / "s.toml"
    scene.write_text('[window]\nsize = [200, 150]\n[[objects]]\nshape = "torus"\nresolution = 24\n')
    assert main(["normals", str(scene), "-o", str(out), "--set", "arrows.which=both"]) == 0
    text = capsys.readouterr().out
    assert "arrows (both" in text
    img = np.asarray(Image.open(out).convert("RGB"))
    assert img.shape == (150, 200, 3) and _near(img, COLORS["model"]).sum() > 30


def test_transform_edit_updates_arrows_and_errors(render):
    _img, view = render(ellipsoid(which="model", color_by_error=True))
    ov = NormalArrows.of(view)
    assert np.nanmax(ov.error_deg(0, "model")) > 50 and ov.vmax == 60.0
    before = ov.selections
    for sz in (2.0, 1.5, 1.0):  # a dragged slider: the cache keeps only the current matrix
        view.set_scene(apply_override(view.scene, "objects.0.transform.scale", [1.0, 1.0, sz]),
                       "objects.0.transform.scale")
        view.render()
        ov.error_deg(0, "model")
    assert ov.selections == before + 3
    assert np.nanmax(ov.error_deg(0, "model")) < 1e-6 and ov.vmax == 1.0  # a sphere again
    assert sum(1 for k in ov._errors if k[0] == 0) == 1


@pytest.mark.parametrize("key, value", [
    ("lights.0.position", [1.0, 2.0, 3.0]), ("lights.0.diffuse", [0.5, 0.5, 0.5]),
    ("lighting.global_ambient", [0.1, 0.1, 0.1]), ("shading.model", "blinn-phong"),
    ("objects.0.material.shininess", 70.0), ("camera.view_angle", 35.0),
])
def test_edits_that_move_no_vertex_leave_the_arrows_alone(render, key, value):
    """A light drag (``lights.N.*``, as the GUI writes it), a material, shading or camera
    edit neither re-selects nor rebuilds the arrows (they were rebuilt on every light edit)."""
    _img, view = render(ellipsoid(which="both", density=14))
    ov = NormalArrows.of(view)
    synced = []
    ov._sync = lambda: synced.append(1)
    view.set_scene(apply_override(view.scene, key, value), key)
    assert synced == [], f"{key}: the arrows were rebuilt"
    # control: a transform edit moves the vertices, and the arrows follow
    key = "objects.0.transform.scale"
    view.set_scene(apply_override(view.scene, key, [1.0, 2.0, 3.0]), key)
    assert synced == [1]
