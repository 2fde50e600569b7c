"""Level of detail while dragging: previews within the budget, the full mesh back exactly."""

from __future__ import annotations

import numpy as np
import pytest

from vislight.core.geometry import TriMesh, sphere
from vislight.lab.lod import (
    FRAME_TARGET_S,
    HEADROOM,
    MIN_PREVIEW_RESOLUTION,
    RENDER_SHARE,
    SAMPLES_KEPT,
    FrameTimes,
    PreviewLOD,
    cluster_vertices,
    decimate,
    keep_bounds,
    mesh_level,
    preview_resolution,
)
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


# -- vertex clustering ------------------------------------------------------------------------
def _grid():
    """A 3x3-square grid of the plane z = 0 (vertices at 0..3), two triangles a square."""
    xy = np.array([(x, y) for y in range(4) for x in range(4)], float)
    points = np.column_stack([xy, np.zeros(16)])
    faces = []
    for j in range(3):
        for i in range(3):
            a, b, c, d = 4 * j + i, 4 * j + i + 1, 4 * j + i + 4, 4 * j + i + 5
            faces += [(a, b, d), (a, d, c)]
    return points, np.array(faces)


def test_clustering_merges_each_cube_and_keeps_the_triangles_across_three():
    points, faces = _grid()
    # a repeat of the middle square's first triangle, other corner order: dropped
    faces = np.vstack([faces, [6, 10, 5]])
    normals = np.tile([0.0, 0.0, 1.0], (16, 1))
    normals[5] = [1.0, 0.0, 1.0] / np.sqrt(2.0)  # vertex (1, 1), in the first cube
    p, f, n = cluster_vertices(points, faces, 2.0, normals)
    # by hand: cubes of side 2 split 0,1 | 2,3 on both axes: four clusters of four
    # vertices, at their means; only the middle square has corners in three cubes, and
    # its two triangles keep their order (counter-clockwise, seen from +z)
    assert p.tolist() == [[0.5, 0.5, 0.0], [2.5, 0.5, 0.0], [0.5, 2.5, 0.0], [2.5, 2.5, 0.0]]
    assert f.tolist() == [[0, 1, 3], [0, 3, 2]]
    want = np.array([1.0 / np.sqrt(2.0), 0.0, 3.0 + 1.0 / np.sqrt(2.0)])
    assert n[0] == pytest.approx(want / np.linalg.norm(want))  # the normalised sum
    assert n[1:].tolist() == [[0.0, 0.0, 1.0]] * 3


def test_clustering_a_seam_welds_it_and_a_fine_grid_keeps_the_mesh():
    mesh = sphere(0.5, 40)  # a seam and poles: coincident vertices (861 of them, 762 places)
    # cubes far smaller than an edge (0.078), their side no divisor of the box (a vertex
    # on a cube's face, off by rounding, could fall on either side)
    p, f, _ = cluster_vertices(mesh.points, mesh.faces, 1.23e-3)
    distinct = np.unique(np.round(mesh.points, 9), axis=0)
    assert len(distinct) == 762 < mesh.n_points
    assert len(p) == len(distinct)  # the seam and the poles welded, nothing else merged
    assert len(f) == mesh.n_faces  # no triangle collapsed
    with pytest.raises(ValueError, match="cell"):
        cluster_vertices(mesh.points, mesh.faces, 0.0)
    with pytest.raises(ValueError, match="every triangle collapsed"):
        mesh_level(mesh, 10.0, "computed", 30.0)  # one cube holds the whole sphere


def test_clustering_a_noisy_surface_turns_no_triangle_inside_out():
    from vislight.normals.computed import face_normals

    mesh = sphere(0.5, 300)
    rng = np.random.default_rng(0)
    noisy = mesh.points * (1.0 + 0.002 * rng.standard_normal((mesh.n_points, 1)))
    for cell in (0.1, 0.05):
        # moved to the cubes' means, some triangles fold over: 1.4-1.7 % face inwards when
        # repeats are dropped in any order and folds left as they are (15 of 894 at 0.1,
        # 50 of 3,471 at 0.05); kept and turned as their originals faced: 1 and 4 here
        p, f, _ = cluster_vertices(noisy, mesh.faces, cell)
        centre = p[f].mean(axis=1)
        out = np.einsum("ij,ij->i", face_normals(p, f), centre)
        assert len(f) > 800 and (out <= 0.0).mean() < 0.003


def test_a_level_keeps_the_bounds_and_the_added_triangles_cover_nothing(render):
    from vislight.normals.computed import compute_normals
    from vislight.rendering.scene_view import to_polydata

    full = sphere(0.5, 200)
    p, f, _ = cluster_vertices(full.points, full.faces, 0.08)
    bare = compute_normals(TriMesh(p, f), "angle", 30.0)
    # the clusters' means lie inside the sphere: the bare level's box is smaller
    assert (bare.points.max(0) < full.points.max(0) - 5e-4).all()
    level = keep_bounds(bare, full)
    assert level.points.min(0).tolist() == full.points.min(0).tolist()
    assert level.points.max(0).tolist() == full.points.max(0).tolist()
    assert level.n_faces == bare.n_faces + 6  # a sliver per extreme vertex
    s = parse_scene({"window": {"size": [160, 120]},
                     "objects": [{"shape": "sphere", "resolution": 8}]})
    _, view = render(s)
    oa = view.objects[0]
    oa.mapper.SetInputData(to_polydata(bare))
    without = view.image()
    oa.mapper.SetInputData(to_polydata(level))
    assert np.array_equal(view.image(), without)  # VTK draws no pixel of them
    assert (without.sum(2) > 0).sum() > 1000


def test_a_levels_normals_follow_the_objects_strategy():
    full = sphere(0.5, 120)
    up = TriMesh(full.points, full.faces, np.tile([0.0, 0.0, 1.0], (full.n_points, 1)))
    # "file": the file's normals (here all +z, on purpose not the surface's) carried over
    kept = mesh_level(up, 0.05, "file", 30.0)
    assert np.allclose(kept.normals, [0.0, 0.0, 1.0])
    # "computed" (and "analytic", which a mesh file has no formula for): from the faces
    for strategy in ("computed", "analytic"):
        made = mesh_level(up, 0.05, strategy, 30.0)
        r = made.points / np.linalg.norm(made.points, axis=1)[:, None]
        assert (np.einsum("ij,ij->i", made.normals, r) > 0.95).mean() > 0.99


# -- frame times and the level chosen -----------------------------------------------------------
def test_frame_times_predict_from_the_measured_counts():
    t = FrameTimes()
    assert t.predict(1000) is None
    t.add(1000, 100.0)
    assert t.predict(250) == pytest.approx(25.0)  # one count: in proportion
    t.add(100, 30.0)
    # by hand: between (100, 30) and (1000, 100): 30 + 70 * 450 / 900
    assert t.predict(550) == pytest.approx(65.0)
    # below both: along their line, 30 - 50 * 70 / 900 (more than 50/100 * 30 = 15)
    assert t.predict(50) == pytest.approx(30.0 - 50.0 * 70.0 / 900.0)
    assert t.predict(2000) == pytest.approx(100.0 + 1000.0 * 70.0 / 900.0)  # above both
    for ms in (90.0, 31.0):
        t.add(100, ms)
    assert t.measured(100) == 31.0  # the median of 30, 90, 31
    for _ in range(SAMPLES_KEPT):
        t.add(100, 50.0)
    assert t.measured(100) == 50.0  # only the last frames count


def _mesh_view(render, tmp_path, segments=300):
    import pyvista as pv

    mesh = sphere(0.5, segments)
    faces = np.hstack([np.full((mesh.n_faces, 1), 3), mesh.faces]).ravel()
    pv.PolyData(mesh.points, faces).save(tmp_path / "ball.ply")
    _, view = render({"window": {"size": [160, 120]},
                      "objects": [{"shape": "mesh", "path": str(tmp_path / "ball.ply")}]})
    return view


def test_the_level_follows_the_frame_times_coarser_when_slow_finer_when_fast(render, tmp_path):
    view = _mesh_view(render, tmp_path)  # 89,400 triangles
    full = view.triangles
    lod = PreviewLOD(view, budget=50_000, times=FrameTimes())
    lod.prepare(background=False)
    levels = [lod.level_triangles(k) for k in range(lod.ready_levels())]
    assert len(levels) == 3  # about 1k, 4k, 16k (64k > half the mesh)
    target = 1e3 * FRAME_TARGET_S * (HEADROOM - (1.0 - RENDER_SHARE))  # 50 ms
    assert lod.choose() == 0  # nothing measured yet: the coarsest
    # a 250 ms full frame: ~16k triangles ~44 ms by proportion, within the target
    lod.record(full, 250.0)
    assert levels[2] * 250.0 / full <= target
    assert lod.start() and lod.level == 2 and lod.preview_triangles == levels[2]
    # its frames are measured at 200 ms: by the line through (16k, 200) and (89k, 250)
    # level 1 (~4k) is ~192 ms and level 0 (~1k) ~190: the coarsest
    for _ in range(3):
        lod.record(levels[2], 200.0)
    assert lod.adapt() and lod.level == 0
    # the coarsest measured at 5 ms: level 1 interpolated between (1k, 5) and (16k, 200)
    # is ~47 ms, within the target: finer again (level 2 stays measured at 200)
    for _ in range(3):
        lod.record(levels[0], 5.0)
    assert lod.adapt() and lod.level == 1
    assert not lod.adapt()  # settled
    lod.stop()
    assert not lod.active and lod.level is None
    oa = view.objects[0]
    assert oa.actor.GetMapper() is oa.mapper  # its own mapper back, the full mesh in it
    assert oa.mapper.GetInput().GetNumberOfCells() == full
    # a fast machine: the full frame meets the target, no preview at all
    lod.times.clear()
    lod.record(full, 0.5 * target)
    assert lod.choose() is None and not lod.start()


def test_the_time_a_drag_frame_spends_outside_its_render_shrinks_the_budget(render, tmp_path):
    view = _mesh_view(render, tmp_path)
    full = view.triangles
    lod = PreviewLOD(view, budget=50_000, times=FrameTimes())
    lod.prepare(background=False)
    levels = [lod.level_triangles(k) for k in range(lod.ready_levels())]
    frame = 1e3 * FRAME_TARGET_S  # 66.7 ms; a drag plans for 90 % of it: 60 ms
    assert lod.budget_ms == pytest.approx(HEADROOM * frame - (1.0 - RENDER_SHARE) * frame)
    lod.record(full, 250.0)
    assert lod.choose() == 2  # ~44 ms by proportion, within 60 - 10 = 50
    # drag frames 20 ms apart more than their render (Qt composing the window): the render
    # may take 60 - 20 = 40 ms; an interval longer than a frame (the mouse held still) is
    # not overhead
    for interval, ms in ((58.0, 38.0), (59.0, 39.0), (57.0, 37.0), (500.0, 38.0)):
        lod.record(levels[2], ms, interval)
    assert lod.times.overhead() == 20.0
    assert lod.budget_ms == pytest.approx(HEADROOM * frame - 20.0)
    assert lod.choose() == 2  # measured at 38 ms: within 40
    for interval, ms in ((83.0, 38.0), (84.0, 38.0), (82.0, 38.0), (83.0, 38.0)):
        lod.record(levels[2], ms, interval)
    # now the overhead is the median of 20, 20, 20, 45, 46, 44, 45: 44 ms; 16 ms are left
    # for the render: level 2 (38 ms) no more; level 1 (~4.3k), coarser than every count
    # measured, by the line through level 2 (~16k, 38 ms) and the full mesh (250 ms)
    # ~5 ms, but never less than in proportion to level 2: ~10 ms, within 16
    assert lod.times.overhead() == 44.0
    n1, n2 = levels[1], levels[2]
    assert 38.0 * n1 / n2 > 38.0 - (n2 - n1) * 212.0 / (full - n2)
    assert 38.0 * n1 / n2 <= HEADROOM * frame - 44.0
    assert lod.choose() == 1


def test_a_level_that_cannot_be_made_leaves_the_ones_built(render, tmp_path, monkeypatch,
                                                            caplog):
    import vislight.lab.lod as lod_module

    view = _mesh_view(render, tmp_path)
    made = lod_module.mesh_level
    calls = []

    def second_fails(*args):
        calls.append(1)
        if len(calls) == 2:
            raise ValueError("every triangle collapsed in cubes of 1")
        return made(*args)

    monkeypatch.setattr(lod_module, "mesh_level", second_fails)
    lod = PreviewLOD(view, budget=50_000, times=FrameTimes())
    lod.prepare(background=False)
    assert len(calls) == 2 and len(lod.ladders[0]) == 1  # the coarsest, then no more tries
    assert lod.ready_levels() == 1 and lod.start() and lod.level == 0
    assert "preview level 1 not built (every triangle collapsed" in caplog.text
