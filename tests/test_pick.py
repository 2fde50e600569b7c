"""Which surface point a pixel shows: the ray's nearest hit (core) and the view's pick.

The GUI probe's clicks are in ``test_gui_probe_pick.py``; here the ray cast itself, without
Qt: the nearest of several hits, rays exactly through vertices and along edges, and the
offscreen view's pick against its depth buffer.
"""

from __future__ import annotations

import numpy as np
import pytest

from vislight.core.geometry import sphere
from vislight.core.raycast import EDGE_TOL, nearest_hit
from vislight.core.resources import SCENES_DIR
from vislight.core.transforms import transform_points

EYE = np.array([0.0, 0.0, 3.2])


def _towards(eye, target):
    return np.asarray(target, float) - eye


def unit(v):
    return np.asarray(v, float) / np.linalg.norm(v)


def test_the_nearest_hit_wins_over_one_deeper_inside_its_triangle():
    """vtkCellPicker's flaw: it keeps the hit most inside its cell before the nearest one.
    A near triangle the ray meets on its edge (outside by round-off) must still win over a
    far one the ray meets in its middle."""
    near_tri = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
    far_tri = [[-1.0, -1.0, -1.0], [1.0, -1.0, -1.0], [0.0, 1.0, -1.0]]
    pts = np.array(far_tri + near_tri)
    for faces in ([[0, 1, 2], [3, 4, 5]], [[3, 4, 5], [0, 1, 2]]):  # either order
        # along the near triangle's edge y = 0, a hair outside it (round-off's size)
        hit = nearest_hit([0.3, -1e-15, 5.0], [0.0, 0.0, -1.0], pts, faces)
        assert hit is not None and faces[hit.face] == [3, 4, 5]
        assert hit.t == pytest.approx(5.0) and hit.point[2] == pytest.approx(0.0)
    # farther outside than the tolerance: the far triangle
    hit = nearest_hit([0.3, -10 * EDGE_TOL, 5.0], [0.0, 0.0, -1.0], pts, [[0, 1, 2], [3, 4, 5]])
    assert hit.face == 0 and hit.point[2] == pytest.approx(-1.0)


def test_rays_through_every_vertex_and_edge_of_a_coarse_sphere_hit_it_in_front():
    """From the eye through each vertex and edge midpoint it can see (the front pole: 16
    triangles and 17 coincident vertices): the hit is that point, and the weights give it."""
    mesh = sphere(0.5, 16)
    pts, faces = mesh.points, mesh.faces
    mids = np.concatenate([(pts[faces[:, i]] + pts[faces[:, (i + 1) % 3]]) / 2 for i in range(3)])
    targets = np.concatenate([pts, mids])
    seen = targets[np.einsum("ij,ij->i", targets, EYE - targets) > 1e-3]
    assert len(seen) > 300
    for v in seen:
        d = _towards(EYE, v)
        hit = nearest_hit(EYE, d, pts, faces)
        assert hit is not None and hit.t == pytest.approx(1.0, abs=1e-12), v
        assert np.linalg.norm(hit.point - v) < 1e-12, (v, hit.point)
        assert hit.weights.min() >= 0.0 and hit.weights.sum() == pytest.approx(1.0)
        assert np.allclose(hit.weights @ pts[faces[hit.face]], hit.point, atol=1e-15)
    # straight through the front pole: a triangle of its fan, the pole's weight 1
    hit = nearest_hit(EYE, [0.0, 0.0, -1.0], pts, faces)
    assert hit.point == pytest.approx([0.0, 0.0, 0.5], abs=1e-15)
    assert hit.weights.max() == pytest.approx(1.0)
    assert np.linalg.norm(pts[faces[hit.face][np.argmax(hit.weights)]] - [0, 0, 0.5]) == 0.0


def _all_hits(o, d, pts, faces):
    """Every intersection's t, sorted: the plane of each triangle, then inside by the
    signed areas of the point with each edge (not Moller-Trumbore)."""
    tri = pts[faces]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    nd = n @ d
    ok = np.abs(nd) > 1e-12
    t = np.einsum("ij,ij->i", n, tri[:, 0] - o) / np.where(ok, nd, 1.0)
    p = o + t[:, None] * d
    area = np.stack([np.einsum("ij,ij->i", np.cross(tri[:, (i + 1) % 3] - p,
                                                    tri[:, (i + 2) % 3] - p), n)
                     for i in range(3)], 1)
    ok &= area.min(1) >= -1e-12 * np.einsum("ij,ij->i", n, n)
    return np.sort(t[ok])


def test_random_rays_get_the_nearest_of_all_their_hits_the_front_of_the_sphere():
    mesh = sphere(0.5, 16)
    rng = np.random.default_rng(7)
    hits = misses = 0
    for target in rng.uniform(-0.6, 0.6, (300, 3)) * [1, 1, 0]:
        d = _towards(EYE, target)
        hit = nearest_hit(EYE, d, mesh.points, mesh.faces)
        every = _all_hits(EYE, d, mesh.points, mesh.faces)
        if len(every) == 0:
            assert hit is None, target
            misses += 1
            continue
        hits += 1
        assert hit.t == pytest.approx(every[0], abs=1e-12), target  # the nearest
        assert np.allclose(hit.point, EYE + hit.t * d, atol=1e-12)
        # and the analytic sphere's front: n.v > 0; away from the outline within 0.05
        # of the sphere's nearest hit (a triangle is at most 0.02 inside the sphere)
        a, b, c = d @ d, 2 * d @ EYE, EYE @ EYE - 0.25
        front = EYE + (-b - np.sqrt(max(b * b - 4 * a * c, 0.0))) / (2 * a) * d
        n = unit(front)
        assert n @ (EYE - hit.point) > 0, target
        if n @ unit(-d) > 0.5:
            assert np.linalg.norm(hit.point - front) < 0.05, target
    assert hits > 100 and misses > 50


def test_the_ray_part_counts_and_edge_on_triangles_are_not_hit():
    mesh = sphere(0.5, 16)
    # from inside the sphere, the near half of the ray excluded: the far side only
    hit = nearest_hit([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], mesh.points, mesh.faces)
    assert hit.point[2] == pytest.approx(0.5)
    hit = nearest_hit([0.0, 0.0, 0.0], [0.0, 0.0, -1.0], mesh.points, mesh.faces, t_min=0.0)
    assert hit.point[2] == pytest.approx(-0.5)
    # the near plane beyond the front: the back is what is left
    hit = nearest_hit(EYE, [0.0, 0.0, -1.0], mesh.points, mesh.faces, t_min=3.0)
    assert hit.point[2] == pytest.approx(-0.5)
    assert nearest_hit(EYE, [0.0, 0.0, -1.0], mesh.points, mesh.faces, t_max=2.0) is None
    tri = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
    assert nearest_hit([0.2, 0.2, 0.0], [1.0, 0.0, 0.0], tri, [[0, 1, 2]]) is None
    assert nearest_hit([0.2, 0.2, 1.0], [0.0, 0.0, -1.0], tri, np.zeros((0, 3), int)) is None


def _three_spheres(render, size=(698, 579)):
    from vislight.scene import apply_override, load_scene

    scene = apply_override(load_scene(SCENES_DIR / "three_spheres.toml"), "window.size",
                           list(size))
    _, view = render(scene)
    return view


def _through(view, v):
    """Shift the camera (no turn) until the ray of a pixel runs exactly through ``v``."""
    from vislight.rendering.pick import pick_ray

    ren = view.renderer
    ren.SetWorldPoint(*v, 1.0)
    ren.WorldToDisplay()
    x, y = (int(round(c)) for c in ren.GetDisplayPoint()[:2])
    near, far = pick_ray(ren, x, y)
    d = unit(far - near)
    delta = v - (near + ((v - near) @ d) * d)
    cam = ren.GetActiveCamera()
    cam.SetPosition(*(np.asarray(cam.GetPosition()) + delta))
    cam.SetFocalPoint(*(np.asarray(cam.GetFocalPoint()) + delta))
    near, far = pick_ray(ren, x, y)
    assert np.linalg.norm(np.cross(v - near, unit(far - near))) < 1e-9
    return x, y


@pytest.mark.render
def test_the_view_picks_every_vertex_and_edge_of_the_three_spheres_in_front(render):
    """Each visible vertex and edge midpoint of the three coarse spheres, a pixel's ray
    exactly through it (the camera shifted): the view's pick is that point, that object.
    (vtkCellPicker got 22 of these 510 wrong, the back of a sphere.)"""
    from vislight.rendering.pick import pick_surface

    view = _three_spheres(render)
    cam = view.renderer.GetActiveCamera()
    home = cam.GetPosition(), cam.GetFocalPoint()
    n = 0
    for oa in view.objects:
        c = np.asarray(view.scene.objects[oa.index].center, float)
        pts = transform_points(oa.world, np.asarray(oa.mesh.points, float))
        f = oa.mesh.faces
        mids = np.concatenate([(pts[f[:, i]] + pts[f[:, (i + 1) % 3]]) / 2 for i in range(3)])
        for v in np.concatenate([pts, mids]):
            if (v - c) @ (EYE - v) <= 0.05:
                continue
            cam.SetPosition(*home[0])
            cam.SetFocalPoint(*home[1])
            x, y = _through(view, v)
            hit = pick_surface(view, x, y)
            assert hit is not None and hit.index == oa.index, v
            assert np.linalg.norm(hit.point - v) < 1e-6, (v, hit.point)
            assert 0.0 < hit.t < 1.0
            n += 1
    assert n > 1000


@pytest.mark.render
@pytest.mark.parametrize("parallel", [False, True])
def test_the_view_picks_what_its_depth_buffer_shows(render, parallel):
    """Over a grid of pixels: a pick where something is drawn, at the depth drawn there
    (the pick is at a pixel's corner: its depth is between the four pixels' around it),
    and none on the background."""
    from vislight.rendering.pick import pick_surface
    from vislight.rendering.readback import read_depth

    view = _three_spheres(render, (420, 200))
    ren = view.renderer
    cam = ren.GetActiveCamera()
    if parallel:
        cam.ParallelProjectionOn()
        cam.SetParallelScale(0.8)
    view.render()
    depth = read_depth(view.plotter.ren_win)
    h, w = depth.shape
    picked = background = 0
    for x in range(1, w, 7):
        for y in range(1, h, 7):
            hit = pick_surface(view, x, y)
            zs = depth[h - 1 - y:h + 1 - y, x - 1:x + 1]  # the four pixels at this corner
            if (zs >= 1.0).all():
                assert hit is None, (x, y)
                background += 1
                continue
            if (zs >= 1.0).any():
                continue  # the outline
            assert hit is not None, (x, y)
            ren.SetWorldPoint(*hit.point, 1.0)
            ren.WorldToDisplay()
            z = ren.GetDisplayPoint()[2]
            assert zs.min() - 1e-4 <= z <= zs.max() + 1e-4, (x, y, z, zs)
            picked += 1
    assert picked > 150 and background > 200


@pytest.mark.render
def test_a_hidden_object_is_not_picked_and_the_nearer_object_wins(render):
    from vislight.rendering.pick import pick_surface
    from vislight.scene import parse_scene

    # a small sphere in front of a big one, both on the axis
    _, view = render(parse_scene({
        "window": {"size": [200, 200]},
        "camera": {"position": [0.0, 0.0, 4.0]},
        "objects": [{"shape": "sphere", "radius": 1.0, "resolution": 16},
                    {"shape": "sphere", "radius": 0.2, "center": [0.0, 0.0, 1.5],
                     "resolution": 16}]}))
    hit = pick_surface(view, 100, 100)
    assert hit.index == 1 and hit.point[2] == pytest.approx(1.7, abs=1e-3)
    view.objects[1].actor.VisibilityOff()
    hit = pick_surface(view, 100, 100)
    assert hit.index == 0 and hit.point[2] == pytest.approx(1.0, abs=1e-3)
