"""The Vectors dock (the lecture's figure of n, l, r, v, h at the probed point) and
File > Open example, driven by real clicks.

The oracle of the figure is the sphere's own geometry, worked by hand: at a point p of the
sphere of radius 0.5 round the origin the normal is p / |p|; a directional light shining
straight down (direction (0, -1, 0)) has l = (0, 1, 0) everywhere, so theta = arccos(p_y /
|p|); r = 2 (n.l) n - l, v = (eye - p) / |eye - p|, alpha = arccos(r.v); the plane of n and
l has the normal n x l, and v leaves it by arcsin(|v.(n x l)| / |n x l|).
"""

from __future__ import annotations

import numpy as np
import pytest
from gui_support import answer_dialog

from vislight.core.resources import SCENES_DIR

pytestmark = pytest.mark.gui

#: the docks the window factory hides here (the Vectors dock stays)
HIDDEN = ("Probe", "Shader")

EYE = np.array([0.0, 0.2, 2.6])
SCENE = {
    "window": {"size": [320, 240]},
    "camera": {"position": EYE.tolist()},
    "lights": [{"type": "directional", "direction": [0.0, -1.0, 0.0]},
               {"type": "point", "position": [-2.0, 0.5, 1.0]}],
    "objects": [{"shape": "sphere", "radius": 0.5, "resolution": 64,
                 "material": {"shininess": 24.0}}],
}


def _deg(a, b) -> float:
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.degrees(np.arccos(np.clip(a @ b / np.linalg.norm(a) / np.linalg.norm(b),
                                              -1, 1))))


def _by_hand(p, light_l, eye=EYE):
    """theta, alpha and v's angle out of the n-l plane at sphere point p, by hand."""
    n = np.asarray(p, float) / np.linalg.norm(p)
    l = np.asarray(light_l, float) / np.linalg.norm(light_l)  # noqa: E741
    r = 2.0 * (n @ l) * n - l
    v = (eye - p) / np.linalg.norm(eye - p)
    plane = np.cross(n, l)
    out = float(np.degrees(np.arcsin(abs(v @ plane) / np.linalg.norm(plane))))
    return _deg(n, l), _deg(r, v), out


def _probe_click(win, qtbot, dx: float = 0.16, dy: float = -0.14):
    """Probe mode on, a real click right of and above the view's centre; the result."""
    from PySide6 import QtCore

    win.render_all()
    win.probe_action.trigger()
    vp = win.viewport.interactor
    c = vp.rect().center()
    qtbot.mouseClick(vp, QtCore.Qt.MouseButton.LeftButton,
                     pos=QtCore.QPoint(c.x() + int(dx * vp.width()), c.y() + int(dy * vp.height())))
    assert win.probe.result is not None
    return win.probe.result


def _shown(win, qtbot):
    """The Vectors dock in front, painted; its canvas."""
    win.docks["Vectors"].raise_()
    canvas = win.vectors.canvas
    qtbot.waitUntil(lambda: bool(canvas.isVisible() and canvas.drawn.get("arrows")), timeout=3000)
    return canvas


def _drawn_angle(canvas, a: str, b: str) -> float:
    """The angle between two drawn arrows, in screen pixels (y flipped back up)."""
    def vec(name):
        (x0, y0), (x1, y1) = canvas.drawn["arrows"][name]
        return np.array([x1 - x0, y0 - y1])
    return _deg(vec(a), vec(b))


def test_the_figure_of_a_probed_sphere_point_is_the_hand_computed_one(gui_window, qtbot):
    win = gui_window(SCENE, size=(1400, 900), hide=HIDDEN)
    res = _probe_click(win, qtbot)
    p = res.point
    assert np.linalg.norm(p) == pytest.approx(0.5, abs=2e-3) and p[0] > 0.05 and p[1] > 0.05
    theta, alpha, out = _by_hand(p, [0.0, 1.0, 0.0])
    fig = win.vectors.figure
    assert fig.light == 0
    # the 64-segment mesh's interpolated normal is within a few hundredths of a degree
    assert fig.theta == pytest.approx(theta, abs=0.1)
    assert fig.alpha == pytest.approx(alpha, abs=0.1)
    assert fig.out_of_plane("v") == pytest.approx(out, abs=0.1) and out > 2.0
    assert fig.l == pytest.approx([0.0, 1.0, 0.0], abs=1e-9)  # l = -direction
    # what is painted: n straight up, l on its left and r on its right, both theta from n
    canvas = _shown(win, qtbot)
    (x0, y0), (x1, y1) = canvas.drawn["arrows"]["n"]
    assert x1 == pytest.approx(x0) and y1 < y0
    assert canvas.drawn["arrows"]["l"][1][0] < x0 < canvas.drawn["arrows"]["r"][1][0]
    assert _drawn_angle(canvas, "n", "l") == pytest.approx(theta, abs=0.3)
    assert _drawn_angle(canvas, "n", "r") == pytest.approx(theta, abs=0.3)
    # v is drawn projected: shorter than n by cos(out)
    length = np.hypot(*np.subtract(*canvas.drawn["arrows"]["v"]))
    assert length == pytest.approx(canvas.drawn["length"] * np.cos(np.radians(out)), abs=1.0)
    # the arcs and their labels carry the hand's angles
    assert abs(canvas.drawn["arcs"]["theta_l"][3]) == pytest.approx(theta, abs=0.3)
    assert canvas.drawn["labels"]["theta_l"][4] == f"θ {theta:.1f}°"
    assert canvas.drawn["labels"]["alpha"][4] == f"α {alpha:.1f}°"
    # the lobe is round r: its farthest point from the surface point is along r
    lobe = np.array(canvas.drawn["lobe"])
    far = lobe[np.argmax(np.hypot(lobe[:, 0] - x0, lobe[:, 1] - y0))]
    assert _deg(far - [x0, y0], np.subtract(*canvas.drawn["arrows"]["r"][::-1])) < 3.0
    # the caption says which lobe, and by how much v leaves the plane
    text = win.vectors.caption.text()
    assert "Phong (r·v)^n round r, n = 24" in text
    assert f"v leaves it by {out:.1f}°" in text
    # and it is painted: the middle of the l arrow has l's yellow
    img = canvas.grab().toImage()
    mid = np.mean(canvas.drawn["arrows"]["l"], axis=0)
    rgb = img.pixelColor(int(round(mid[0])), int(round(mid[1])))
    assert rgb.red() > 200 and rgb.green() > 150 and rgb.blue() < 120, rgb.name()


def test_the_figure_follows_the_light_the_camera_and_the_material(gui_window, qtbot):
    """Edits as the panels and the light handles make them: no new probe click."""
    win = gui_window(SCENE, size=(1400, 900), hide=HIDDEN)
    res = _probe_click(win, qtbot)
    p = res.point
    canvas = _shown(win, qtbot)
    # the light turned: now travelling along (-1, -1, 0), so l = (1, 1, 0) / sqrt 2
    win.doc.set("lights.0.direction", [-1.0, -1.0, 0.0])
    theta, _alpha, _out = _by_hand(p, [1.0, 1.0, 0.0])
    qtbot.waitUntil(lambda: abs(win.vectors.figure.theta - theta) < 0.1, timeout=3000)
    assert win.probe.result.point == pytest.approx(p)  # the same surface point
    qtbot.waitUntil(lambda: abs(_drawn_angle(canvas, "n", "l") - theta) < 0.3, timeout=3000)
    assert win.probe.result.l == pytest.approx([0.7071068, 0.7071068, 0.0])  # the table too
    # and the probe's l arrow in the 3D view is aimed along the new l (its foot at p)
    m = win.probe._arrows[1].GetMatrix()
    mat = np.array([[m.GetElement(i, j) for j in range(4)] for i in range(4)])
    along = mat[:3, 0] / np.linalg.norm(mat[:3, 0])
    assert along == pytest.approx([0.7071068, 0.7071068, 0.0], abs=1e-6)
    assert mat[:3, 3] == pytest.approx(p)
    assert "n.l = " + f"{np.cos(np.radians(theta)):.4f}" in win.probe.text.text()
    # the camera moved: v, and so alpha, from the new eye
    eye = np.array([1.2, 0.9, 2.2])
    win.doc.set_camera({"position": eye.tolist()})
    _theta, alpha, _out = _by_hand(p, [1.0, 1.0, 0.0], eye)
    qtbot.waitUntil(lambda: abs(win.vectors.figure.alpha - alpha) < 0.1, timeout=3000)
    # the material: the lobe's exponent, then Blinn-Phong's lobe round n with h drawn
    win.doc.set("objects.0.material.shininess", 90.0)
    qtbot.waitUntil(lambda: win.vectors.figure.exponent == 90.0, timeout=3000)
    assert "n = 90" in win.vectors.caption.text()
    win.doc.set("shading.model", "blinn-phong")
    qtbot.waitUntil(lambda: win.vectors.figure.lobe_axis == "n", timeout=3000)
    qtbot.waitUntil(lambda: "h" in canvas.drawn["arrows"], timeout=3000)
    l_hand = np.array([1.0, 1.0, 0.0]) / np.sqrt(2.0)
    v_hand = (eye - p) / np.linalg.norm(eye - p)
    h_hand = (l_hand + v_hand) / np.linalg.norm(l_hand + v_hand)
    assert win.vectors.figure.h == pytest.approx(h_hand, abs=2e-3)
    assert "Blinn-Phong (n·h)^n round n" in win.vectors.caption.text()
    # the lecture's model: exponent 8 whatever the material says
    win.doc.set("shading.model", "lecture")
    qtbot.waitUntil(lambda: win.vectors.figure.exponent == 8.0, timeout=3000)


def test_with_two_lights_the_figure_is_the_light_selected_in_the_light_panel(gui_window,
                                                                            qtbot):
    from PySide6 import QtCore

    win = gui_window(SCENE, size=(1400, 900), hide=HIDDEN)
    res = _probe_click(win, qtbot)
    assert win.vectors.figure.light == 0
    win.docks["Light"].raise_()
    lst = win.light_panel.list
    qtbot.waitUntil(lst.isVisible, timeout=3000)
    qtbot.mouseClick(lst.viewport(), QtCore.Qt.MouseButton.LeftButton,
                     pos=lst.visualItemRect(lst.item(1)).center())
    assert win.light_panel.current == 1
    fig = win.vectors.figure
    light = np.array([-2.0, 0.5, 1.0])
    assert fig.light == 1
    assert fig.l == pytest.approx((light - res.point) / np.linalg.norm(light - res.point),
                                  abs=1e-9)
    assert fig.theta == pytest.approx(_by_hand(res.point, light - res.point)[0], abs=0.1)
    assert win.vectors.caption.text().count("light 1 is off") == 0
    # the selected light switched off: the first one lit is drawn, and the caption says so
    win.doc.set("lights.1.enabled", False)
    qtbot.waitUntil(lambda: win.vectors.figure.light == 0, timeout=3000)
    assert "light 1 is off: light 0 shown" in win.vectors.caption.text()


def test_nothing_probed_says_how_to_probe(gui_window):
    win = gui_window(SCENE)
    assert win.vectors.figure is None
    assert "Probe a point" in win.vectors.caption.text()
    assert win.probe.pick(2, 2) is None and win.vectors.figure is None  # a miss


def test_the_redraw_is_fast(gui_window, qtbot):
    """A redraw (the figure computed, the caption set, the canvas painted into a pixmap) at
    the dock's size and at a floating dock's: under 20 ms.

    (Showing it costs what any widget's update costs in this window: Qt composites the
    window with the 3D view's GL surface, measured the same for a status-bar label.)
    """
    import time

    win = gui_window(SCENE, size=(1400, 900), hide=HIDDEN)
    _probe_click(win, qtbot)
    canvas = _shown(win, qtbot)
    for size in (None, (700, 520)):
        if size is not None:
            win.docks["Vectors"].setFloating(True)
            win.docks["Vectors"].resize(*size)
            qtbot.waitUntil(lambda: canvas.width() > 600, timeout=3000)
        times = []
        for _ in range(20):
            t = time.perf_counter()
            win.vectors.redraw()
            canvas.grab()
            times.append((time.perf_counter() - t) * 1e3)
        assert canvas.drawn["arrows"], "nothing painted"
        assert np.median(times) < 20.0, times
        assert canvas.paint_ms < 20.0


# -- File > Open example --------------------------------------------------------------

def test_the_examples_menu_lists_every_shipped_scene_with_its_description():
    from vislight_ui.menus import EXAMPLE_DESCRIPTIONS, example_scenes, scene_description

    found = example_scenes()
    assert [p.name for p, _ in found] == sorted(p.name for p in SCENES_DIR.glob("*.toml"))
    # each description is the file's opening sentence, and is marked for translation
    assert {d for _, d in found} == set(EXAMPLE_DESCRIPTIONS)
    cone = dict((p.stem, d) for p, d in found)["cone"]
    assert (SCENES_DIR / "cone.toml").read_text().startswith("# " + cone)
    assert all(10 <= len(d) <= 90 for _, d in found)
    assert scene_description("[window]\nsize = [1, 1]\n# late\n") == ""


def _open_example(qtbot, win, stem: str) -> None:
    """File > Open example > the scene's entry, by real clicks on the menus."""
    from PySide6 import QtCore, QtWidgets

    left = QtCore.Qt.MouseButton.LeftButton
    bar = win.menuBar()
    file_action = bar.actions()[0]
    qtbot.mouseClick(bar, left, pos=bar.actionGeometry(file_action).center())
    file_menu = file_action.menu()
    qtbot.waitUntil(file_menu.isVisible, timeout=3000)
    sub = win.examples_menu
    qtbot.mouseClick(file_menu, left, pos=file_menu.actionGeometry(sub.menuAction()).center())
    qtbot.waitUntil(sub.isVisible, timeout=3000)
    entry = next(a for a in sub.actions() if a.statusTip() == f"{stem}.toml")
    qtbot.mouseClick(sub, left, pos=sub.actionGeometry(entry).center())
    QtWidgets.QApplication.processEvents()


def test_open_example_opens_a_shipped_scene_and_asks_about_unsaved_work(gui_window, qtbot):
    win = gui_window(SCENE)
    sub = win.examples_menu
    assert len(sub.actions()) == len(list(SCENES_DIR.glob("*.toml")))
    texts = [a.text() for a in sub.actions()]
    assert "A cone: the side normal follows the slope; at the apex the normal is not unique" \
        in texts
    win.doc.set("objects.0.material.shininess", 55.0)  # unsaved work
    seen = []
    answer_dialog("Cancel", seen)
    _open_example(qtbot, win, "cone")
    qtbot.waitUntil(lambda: len(seen) == 1, timeout=5000)
    assert "unsaved changes" in seen[0][0]
    assert win.doc.scene.objects[0].shape == "sphere" and win.doc.path is None
    answer_dialog("Discard")
    _open_example(qtbot, win, "cone")
    qtbot.waitUntil(lambda: win.doc.path is not None, timeout=5000)
    assert win.doc.path == SCENES_DIR / "cone.toml"
    assert win.doc.scene.objects[0].shape == "cone" and not win.doc.dirty
    assert win.windowTitle().startswith("cone.toml")
    win.doc.undo()  # one undo step, as File > Open
    assert win.doc.scene.objects[0].shape == "sphere"
