"""The probe reports the surface point the view shows: the nearest along the pixel's ray.

Real clicks (QTest) on the shipped three_spheres scene at 1400x900, where a click at the
view centre once gave the back of the middle sphere (p.z = -0.499): the ray ran through the
coarse sphere's front pole, along an edge, and ``vtkCellPicker`` kept a back triangle.
Each probed point is checked against the depth buffer at that pixel and against the
analytic sphere (the nearest intersection of the ray, with n.v > 0); rays exactly through
mesh vertices are made by moving the camera until a pixel's ray passes through the vertex.
"""

from __future__ import annotations

import numpy as np
import pytest
from gui_support import vtk_to_qt

from vislight.core.resources import SCENES_DIR
from vislight.core.transforms import transform_points
from vislight.rendering.pick import display_to_world, pick_ray
from vislight.rendering.readback import read_depth

pytestmark = pytest.mark.gui

SCENE = SCENES_DIR / "three_spheres.toml"


def _click(qtbot, probe, pane, x: int, y: int):
    """A real left click at VTK display position ``(x, y)`` of ``pane``; the probe's result."""
    from PySide6 import QtCore

    probe.result = None
    qtbot.mouseClick(pane.interactor, QtCore.Qt.MouseButton.LeftButton,
                     pos=vtk_to_qt(pane.interactor, x, y))
    return probe.result


def _shown(pane, depth, x: int, y: int) -> np.ndarray:
    """World points the four pixels around display corner ``(x, y)`` show (depth buffer)."""
    h = depth.shape[0]
    ren = pane.view.renderer
    out = []
    for i in (x - 1, x):
        for j in (y - 1, y):
            z = float(depth[h - 1 - j, i])
            if z < 1.0:
                out.append(display_to_world(ren, i + 0.5, j + 0.5, z))
    return np.array(out).reshape(-1, 3)


def _sphere_hits(pane, x, y):
    """Each object's analytic sphere against the pixel's ray: (t of the front hit, index)."""
    near, far = pick_ray(pane.view.renderer, x, y)
    d = far - near
    hits = []
    for i, obj in enumerate(pane.view.scene.objects):
        c = np.asarray(obj.center, float)
        oc = near - c
        a, b, cc = d @ d, 2 * d @ oc, oc @ oc - obj.radius ** 2
        disc = b * b - 4 * a * cc
        if disc >= 0:
            hits.append(((-b - np.sqrt(disc)) / (2 * a), i))
    return sorted(hits), near, d


def _assert_visible(pane, res, x, y, what, depth=None):
    """``res`` is the front point under ``(x, y)``: the sphere's, and the depth buffer's."""
    assert res is not None, what
    p = res.point
    if depth is not None:
        # the depth buffer at that pixel (the pick is at the pixel's corner, the fragments
        # at the centres around it: within 2.5 pixels; front and back are a sphere apart)
        px = 2.0 * np.tan(np.radians(pane.view.renderer.GetActiveCamera().GetViewAngle()) / 2)
        px *= np.linalg.norm(p - pane.view.eye()) / depth.shape[0]
        shown = _shown(pane, depth, x, y)
        assert len(shown), what
        assert np.linalg.norm(shown - p, axis=1).min() < 2.5 * px, (what, p, shown)
    # the nearest intersection of the ray with the analytic spheres: the same object, the
    # same point up to the tessellation (16 segments: sagitta 0.0096 at radius 0.5)
    hits, near, d = _sphere_hits(pane, x, y)
    assert hits and res.index == hits[0][1], (what, res.index, hits)
    front = near + hits[0][0] * d
    assert np.linalg.norm(p - front) < 0.02, (what, p, front)
    obj = pane.view.scene.objects[res.index]
    n = (p - np.asarray(obj.center)) / np.linalg.norm(p - np.asarray(obj.center))
    eye = np.asarray(pane.view.scene.camera.position, float)
    assert n @ (eye - p) > 0, (what, p)  # facing the eye
    assert res.v @ n > 0, what


def _visible_pixels(pane, per_sphere=4):
    """The view centre and pixels on each sphere (inside 60% of its projected radius)."""
    ren = pane.view.renderer
    w, h = pane.interactor.ren_win.GetSize()
    out = [(w // 2, h // 2)]
    for obj in pane.view.scene.objects:
        c = np.asarray(obj.center, float)
        ren.SetWorldPoint(*c, 1.0)
        ren.WorldToDisplay()
        cx, cy, _ = ren.GetDisplayPoint()
        ren.SetWorldPoint(*(c + [0.0, obj.radius, 0.0]), 1.0)
        ren.WorldToDisplay()
        r = abs(ren.GetDisplayPoint()[1] - cy)
        for k in range(per_sphere):
            a = 2 * np.pi * k / per_sphere + 0.4
            out.append((int(cx + 0.6 * r * np.cos(a)), int(cy + 0.6 * r * np.sin(a))))
    return out


def _app_window(qtbot, tmp_path):
    """The window as ``vislight gui three_spheres.toml`` opens it (fresh settings), shown."""
    from PySide6 import QtCore
    from vislight_ui.app import make_window

    settings = QtCore.QSettings(str(tmp_path / "app.ini"), QtCore.QSettings.Format.IniFormat)
    win = make_window(str(SCENE), (1400, 900), settings)
    qtbot.addWidget(win, before_close_func=lambda w: setattr(w, "ask_on_close", False))
    win.show()
    qtbot.waitExposed(win)
    qtbot.wait(300)  # its first frames
    return win


def test_a_click_at_the_view_centre_probes_the_front_of_the_middle_sphere(qtbot, tmp_path):
    """The report: the app's window at 1400x900, probe mode, a click at the view centre
    (698x579 here: the ray runs along the meridian edge x = 0 by the front pole)."""
    win = _app_window(qtbot, tmp_path)
    vp, probe = win.viewport, win.probe
    depth = read_depth(vp.interactor.ren_win)  # the frame shown (not rendered again)
    w, h = vp.interactor.ren_win.GetSize()
    win.probe_action.trigger()
    res = _click(qtbot, probe, vp, w // 2, h // 2)
    _assert_visible(vp, res, w // 2, h // 2, "centre", depth)
    assert res.index == 1 and res.point[2] > 0.49  # the front (the back is at -0.5)
    assert "p = (" in probe.text.text() and f"{res.point[2]:6.3f})" in probe.text.text()


def test_clicks_on_the_three_spheres_probe_what_the_depth_buffer_shows(gui_window, qtbot):
    win = gui_window(path=SCENE, size=(1400, 900), hide=())
    vp, probe = win.viewport, win.probe
    win.probe_action.trigger()
    assert probe.active
    vp.render_now()
    depth = read_depth(vp.interactor.ren_win)
    w, h = vp.interactor.ren_win.GetSize()
    pixels = _visible_pixels(vp)
    assert pixels[0] == (w // 2, h // 2) and len(pixels) == 13
    for x, y in pixels:
        res = _click(qtbot, probe, vp, x, y)
        _assert_visible(vp, res, x, y, (x, y), depth)


def _through_vertex(win, vp, v: np.ndarray) -> tuple[int, int]:
    """Move the document's camera (no turn) so that a pixel's ray runs through ``v``."""
    ren = vp.view.renderer
    ren.SetWorldPoint(*v, 1.0)
    ren.WorldToDisplay()
    x, y = (int(round(c)) for c in ren.GetDisplayPoint()[:2])
    near, far = pick_ray(ren, x, y)
    d = (far - near) / np.linalg.norm(far - near)
    delta = v - (near + ((v - near) @ d) * d)
    cam = win.doc.scene.camera
    win.doc.set_camera({"position": list(np.asarray(cam.position) + delta),
                        "focal_point": list(np.asarray(cam.focal_point) + delta)})
    near, far = pick_ray(ren, x, y)
    d = (far - near) / np.linalg.norm(far - near)
    miss = np.linalg.norm(np.cross(v - near, d))
    assert miss < 1e-9, miss  # the ray through that pixel now runs through the vertex
    return x, y


def test_clicks_exactly_through_mesh_vertices_probe_the_vertex_in_front(gui_window, qtbot):
    """Rays exactly through vertices and edges of the coarse spheres: each sphere's front
    pole (16 triangles meet there; 17 coincident vertices: two of them), two vertices of
    its rings, and the midpoints of the 16 edges from the middle sphere's pole (the edge
    the reported ray ran along is one): the probe gives that very point, in front."""
    win = gui_window(path=SCENE, size=(1400, 900), hide=())
    vp, probe = win.viewport, win.probe
    win.probe_action.trigger()
    eye = np.asarray(win.doc.scene.camera.position, float)
    targets = []
    for index, oa in enumerate(vp.view.objects):
        pts = transform_points(oa.world, np.asarray(oa.mesh.points, float))
        c = np.asarray(win.doc.scene.objects[index].center, float)
        out, to_eye = pts - c, eye - pts
        facing = np.einsum("ij,ij->i", out, to_eye) / (
            np.linalg.norm(out, axis=1) * np.linalg.norm(to_eye, axis=1))
        chosen = [0, 8] + [int(np.argmin(np.abs(facing - f))) for f in (0.85, 0.55)]
        targets += [(index, pts[k]) for k in chosen]
        if index == 1:
            fan = [f for f in oa.mesh.faces if 0 in (np.asarray(f) // 17)]
            assert len(fan) == 16
            targets += [(index, 0.5 * (pts[f[0]] + pts[f[1]])) for f in fan]
    assert len(targets) == 3 * 4 + 16
    for index, v in targets:
        x, y = _through_vertex(win, vp, v)
        res = _click(qtbot, probe, vp, x, y)
        what = (index, v)
        _assert_visible(vp, res, x, y, what)
        assert res.index == index, what
        assert np.linalg.norm(res.point - v) < 1e-6, (what, res.point)


@pytest.mark.parametrize("mode", ["flat | Gouraud | Phong", "lecture | corrected"])
def test_a_click_in_a_split_pane_probes_the_visible_side(gui_window, qtbot, mode):
    win = gui_window(path=SCENE, size=(1400, 900), hide=())
    win.set_split_mode(mode)
    win.render_all()
    win.probe_action.trigger()
    probe = win.probe
    for pane in win.split.panes:
        pane.render_now()
        depth = read_depth(pane.interactor.ren_win)
        for x, y in _visible_pixels(pane, per_sphere=2):
            res = _click(qtbot, probe, pane, x, y)
            _assert_visible(pane, res, x, y, (pane.pane_title, x, y), depth)
            assert probe.viewport is pane
