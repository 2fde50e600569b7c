"""Level of detail while dragging: previews within the budget, the full mesh back exactly."""

from __future__ import annotations

import numpy as np
import pytest

from vislight.core.geometry import sphere
from vislight.lab.lod import MIN_PREVIEW_RESOLUTION, PreviewLOD, decimate, preview_resolution
from vislight.scene import parse_scene


def test_decimation_keeps_the_shape_and_hits_the_target():
    mesh = sphere(0.5, 200)  # 39,600 triangles
    d = decimate(mesh, 5000)
    assert 4500 <= d.n_faces <= 5500
    r = np.linalg.norm(d.points, axis=1)
    assert np.abs(r - 0.5).max() < 0.01  # still the sphere, within 2 % of its radius
    n = np.linalg.norm(d.normals, axis=1)
    assert np.allclose(n, 1.0, atol=1e-5)
    # the normals point outwards, like the surface's
    assert (np.einsum("ij,ij->i", d.normals, d.points / r[:, None]) > 0.9).mean() > 0.99


@pytest.mark.render
def test_preview_of_an_analytic_shape_is_coarser_but_not_below_the_floor():
    s = parse_scene({"window": {"size": [200, 150]},
                     "objects": [{"shape": "sphere", "resolution": 700}]})
    res = preview_resolution(s, 0)
    assert MIN_PREVIEW_RESOLUTION <= res < 200


def test_preview_swap_draws_fewer_triangles_and_restores_the_exact_picture(render):
    s = parse_scene({"window": {"size": [200, 150]},
                     "objects": [{"shape": "sphere", "resolution": 700}]})  # 489,300 tris
    _, view = render(s)
    full = view.image()
    lod = PreviewLOD(view, budget=100_000)
    assert lod.needed
    lod.prepare()
    assert lod.preview_triangles < 100_000 < view.triangles
    assert lod.start() and lod.active
    preview = view.image()
    assert (preview.sum(2) > 0).sum() > 0.9 * (full.sum(2) > 0).sum()  # the same sphere
    lod.stop()
    assert not lod.active
    assert np.array_equal(view.image(), full)


def test_small_scenes_get_no_preview(render):
    s = parse_scene({"window": {"size": [160, 120]},
                     "objects": [{"shape": "sphere", "resolution": 64}]})
    _, view = render(s)
    lod = PreviewLOD(view)
    lod.prepare()
    assert not lod.needed and not lod.previews and not lod.start()
