"""The point probe: click the surface, see n, l, r, v there and each lighting term.

:func:`vislight.rendering.pick.pick_surface` finds the triangle and the point under the mouse:
the intersection of the pixel's ray with the triangles nearest to the eye, the point the
view shows (not VTK's cell picker, which can prefer a far triangle where the ray runs
through a vertex or along an edge). The normal is the one the shader uses there: the
mesh's object-space vertex normals interpolated with the pick's barycentric weights (or
the face normal for flat shading) and taken to world space by the scene's normal matrix.
The numbers are :func:`vislight.core.lighting.shade` at that point, the numpy twin of the
GLSL, per RGB channel, as the lecture writes them, for every light::

    I = e + Ga ka + sum_i att_i spot_i (Ia_i ka + Id_i kd (n.l_i) + Is_i ks (r_i.v)^n)

Each enabled light's terms are listed with its attenuation and spot factor; the arrows
show l and r for the first enabled light.

For Gouraud (vertex) interpolation the shader lit the triangle's three vertices and
interpolated the colours, so the probe does the same.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
import pyvista as pv
from PySide6 import QtCore, QtGui, QtWidgets
from vislight_ui.panels.base import QtPanel
from vislight_ui.panels.light import TYPE_NAMES
from vislight_ui.translation import tr
from vislight_ui.widgets import mono_label
from vtkmodules.vtkCommonCore import vtkCommand

from vislight.core.lighting import LightingParams, light_vectors, reflect
from vislight.core.shading_point import shade_point, shade_triangle
from vislight.core.transforms import normal_matrix, transform_points, unit
from vislight.rendering.pick import pick_surface
from vislight.scene.changes import Change, Kind

ARROW_COLORS = {"n": (1.0, 1.0, 1.0), "l": (1.0, 0.85, 0.2), "r": (0.3, 0.9, 1.0),
                "v": (1.0, 0.4, 1.0)}
#: changes that leave the probed surface point where it is: the same point is lit again
RELIT = frozenset({Kind.LIGHTS, Kind.LIGHTING, Kind.MATERIAL, Kind.SHADING,
                   Kind.OBJECT_SHADING})


@dataclass
class ProbeResult:
    """What the probe found at one point (world space)."""

    index: int
    point: np.ndarray
    normal: np.ndarray
    l: np.ndarray  # noqa: E741 - the lecture's names
    r: np.ndarray
    v: np.ndarray
    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray
    interpolation: str
    emission: np.ndarray = field(default_factory=lambda: np.zeros(3))
    """Emission plus global ambient times ka (what no light brings)."""
    lights: list[LightProbe] = field(default_factory=list)
    """Each enabled light's share, in the scene's order."""
    shown: np.ndarray | None = None
    """Gouraud: the colour drawn, from the clamped vertex colours (None: the clamped sum)."""

    @property
    def total(self) -> np.ndarray:
        """The colour on screen: the sum clamped to [0, 1] (Gouraud: :attr:`shown`)."""
        if self.shown is not None:
            return np.asarray(self.shown, float)
        return np.clip(self.emission + self.ambient + self.diffuse + self.specular, 0.0, 1.0)


@dataclass
class LightProbe:
    """One light's terms at the probed point (its attenuation and spot factor applied)."""

    index: int
    type: str
    l: np.ndarray  # noqa: E741
    ndl: float
    attenuation: float
    spot: float
    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray


def probe_point(scene, view, index: int, cell: int, weights: np.ndarray,
                point: np.ndarray) -> ProbeResult:
    """Evaluate the lighting of object ``index`` at a point of triangle ``cell``.

    Parameters
    ----------
    scene : Scene
        The scene drawn.
    view : SceneView
        Holds the object's mesh and model matrix.
    index, cell : int
        The object and the triangle.
    weights : ndarray (3,)
        Barycentric weights of the point in the triangle's vertices.
    point : ndarray (3,)
        The picked world point.
    """
    oa = view.objects[index]
    sh = scene.shading_for(index)
    # the eye is the document's camera (the one the view draws once an interaction ends)
    eye = np.asarray(scene.camera.position, float)
    towards_viewer = unit(eye - np.asarray(scene.camera.focal_point, float))
    params = _with_camera(LightingParams.from_scene(scene, index), eye, towards_viewer)
    tri = oa.mesh.faces[cell]
    # the normal, its length and its side as the shader takes them (shading_point)
    seen = {"eye": eye, "towards_viewer": towards_viewer, "world": oa.world, "closed": oa.closed}
    if sh.interpolation == "flat":  # the face's own normal, turned to its winding's front
        p = oa.mesh.points[tri]
        n_obj = unit(np.cross(p[1] - p[0], p[2] - p[0]))
        world_face = np.cross(*(transform_points(oa.world, p)[1:] - transform_points(oa.world, p)[0]))
        if np.dot(normal_matrix(oa.world, sh.normal_matrix) @ n_obj, world_face) < 0:
            n_obj = -n_obj
    else:
        n_obj = weights @ oa.mesh.normals[tri]
    n_w, t = shade_point(scene, index, point, n_obj, **seen)
    shown = None
    if sh.interpolation == "vertex":  # Gouraud: the vertices lit, the colours interpolated
        t, shown = shade_triangle(scene, index, transform_points(oa.world, oa.mesh.points[tri]),
                                  oa.mesh.normals[tri], weights, **seen)

    def at(a):
        return a[0]

    terms = [at(getattr(t, k)) for k in ("ambient", "diffuse", "specular")]
    _, v = light_vectors(point[None], params)
    enabled = [j for j, li in enumerate(scene.lights) if li.enabled]
    per_light = []
    for k, (j, lt) in enumerate(zip(enabled, t.lights)):
        l_k, _ = light_vectors(point[None], params, k)
        per_light.append(LightProbe(
            j, scene.lights[j].type, l_k[0], float(np.dot(unit(n_w), l_k[0])),
            float(at(lt.attenuation)[0]), float(at(lt.spot)[0]),
            at(lt.ambient), at(lt.diffuse), at(lt.specular)))
    l0 = per_light[0].l if per_light else np.zeros(3)
    r = reflect(-l0[None], unit(n_w[None]))
    # the lights' ambient terms, and what no light brings: e + Ga ka
    light_ambient = sum((lp.ambient for lp in per_light), np.zeros(3))
    constant = at(t.emission + t.ambient) - light_ambient
    return ProbeResult(index, point, n_w, l0, r[0], v[0], light_ambient, terms[1], terms[2],
                       sh.interpolation, constant, per_light, shown)


def _with_camera(params: LightingParams, eye: np.ndarray,
                 towards_viewer: np.ndarray | None = None) -> LightingParams:
    out = replace(params, camera_position=np.asarray(eye, float))
    if towards_viewer is not None:
        out = replace(out, view_direction=np.asarray(towards_viewer, float))
    return out


def _vec(a) -> str:
    return "(" + ", ".join(f"{x:6.3f}" for x in np.asarray(a, float)) + ")"


#: the width of the terms table's row names (``"  Is ks (r.v)^n"``)
_LABEL = 16


def format_point(res: ProbeResult, scene) -> list[str]:
    """The probed point's lines: where, the vectors n, l, r, v and their dot products."""
    obj = scene.objects[res.index]
    ndl = float(np.dot(unit(res.normal), res.l))
    rdv = float(np.dot(res.r, res.v))
    lines = [
        tr("object {0} ({1})   [{2}]").format(res.index, obj.shape, res.interpolation),
        f"p = {_vec(res.point)}",
        f"n = {_vec(res.normal)}",
        f"l = {_vec(res.l)}",
        f"r = {_vec(res.r)}",
        f"v = {_vec(res.v)}",
        f"n.l = {ndl:.4f}   r.v = {rdv:.4f}",
        tr("shininess n = {0}").format(f"{obj.material.shininess:g}")
        + ("" if scene.lighting.local_viewer else "   " + tr("(infinite viewer)")),
    ]
    if res.interpolation == "vertex":
        lines += tr("(Gouraud: lit at the triangle's vertices,\nthe colours interpolated)"
                    ).split("\n")
    return lines


def format_terms(res: ProbeResult, scene) -> list[str]:
    """The equation's terms per channel (R, G, B), per light, their sum and the screen's."""
    total_label, screen_label = tr("sum"), tr("on screen")
    lines = [f"{'':{_LABEL}}{'R':>9}{'G':>9}{'B':>9}",
             f"{'e + Ga ka':{_LABEL}}{_row(res.emission)}"]
    for lp in res.lights:
        lines += [
            tr("light {0} ({1}): n.l = {2}").format(lp.index, tr(TYPE_NAMES[lp.type]),
                                                   f"{lp.ndl:.4f}"),
            "  " + tr("att = {0}  spot = {1}").format(f"{lp.attenuation:.4f}", f"{lp.spot:.4f}"),
            *(["  " + tr("l = unit(-direction) = {0}").format(_vec(lp.l))]
              if lp.type == "directional" else []),
            f"{'  Ia ka':{_LABEL}}{_row(lp.ambient)}",
            f"{'  Id kd (n.l)':{_LABEL}}{_row(lp.diffuse)}",
            f"{'  Is ks (r.v)^n':{_LABEL}}{_row(lp.specular)}",
        ]
    if not res.lights:
        lines.append(tr("(no light on)"))
    lines += [
        f"{total_label:{_LABEL}}{_row(res.emission + res.ambient + res.diffuse + res.specular)}",
        f"{screen_label:{_LABEL}}{_row(res.total)}",
        f"{'':{_LABEL}} = {tuple(int(round(255 * x)) for x in res.total)} / 255",
    ]
    return lines


def format_factors(res: ProbeResult, scene) -> str:
    """The factors of the terms (the material's and each light's colours), one per line."""
    m = scene.objects[res.index].material
    lines = [f"e = {_vec(m.emission)}   Ga = {_vec(scene.lighting.global_ambient)}",
             f"ka = {_vec(m.ka)}   kd = {_vec(m.kd)}   ks = {_vec(m.ks)}"]
    for lp in res.lights:
        li = scene.lights[lp.index]
        lines.append(tr("light {0}").format(lp.index) + f": Ia = {_vec(li.ambient)}   "
                     f"Id = {_vec(li.diffuse)}   Is = {_vec(li.specular)}")
    return "\n".join(lines)


def side_by_side(left: list[str], right: list[str], gap: int = 3) -> list[str]:
    """Two blocks of fixed-width lines as columns.

    >>> side_by_side(["ab", "c"], ["1", "2", "3"])
    ['ab   1', 'c    2', '     3']
    """
    width = max((len(x) for x in left), default=0) + gap
    n = max(len(left), len(right))
    left = left + [""] * (n - len(left))
    right = right + [""] * (n - len(right))
    return [(a.ljust(width) + b).rstrip() for a, b in zip(left, right)]


def _row(a) -> str:
    return "".join(f"{x:9.4f}" for x in np.asarray(a, float))


#: probe arrows are this long on screen, in pixels, whatever the zoom
ARROW_PX = 70.0


def aim(actor, direction) -> None:
    """Turn an actor whose geometry points along +x to point along ``direction``.

    The rotation is about the actor's origin (the arrow's foot), before its scale and
    position (VTK's Prop3D matrix: position, then orientation, then scale).
    """
    d = unit(np.asarray(direction, float))
    actor.SetOrientation(0.0, 0.0, 0.0)
    axis = np.cross((1.0, 0.0, 0.0), d)
    s, c = float(np.linalg.norm(axis)), float(d[0])
    if s > 1e-12:
        actor.RotateWXYZ(float(np.degrees(np.arctan2(s, c))), *(axis / s))
    elif c < 0.0:
        actor.RotateWXYZ(180.0, 0.0, 0.0, 1.0)


def pixel_size(renderer, point) -> float:
    """The world length one pixel spans at ``point`` (in the view plane through it)."""
    cam = renderer.GetActiveCamera()
    h = max(renderer.GetSize()[1], 1)
    if cam.GetParallelProjection():
        return 2.0 * cam.GetParallelScale() / h
    depth = float(np.dot(np.asarray(point, float) - np.asarray(cam.GetPosition(), float),
                         np.asarray(cam.GetDirectionOfProjection(), float)))
    return 2.0 * max(depth, 1e-6) * np.tan(np.radians(cam.GetViewAngle()) / 2.0) / h


class QtProbePanel(QtPanel):
    """Probe mode: a left click on the surface shows the vectors and the numbers.

    It listens to every view shown (:meth:`set_views`): in a split view a click probes the
    pane clicked, with that pane's method (its scene variant), and draws the arrows there.
    A light, material or shading edit (:data:`RELIT`) lights the same surface point again.

    Signals
    -------
    result_changed()
        :attr:`result` was replaced (a click, a miss, the point lit or seen anew).
    """

    title = "Probe"
    result_changed = QtCore.Signal()

    def __init__(self, doc, selection, viewport, parent=None):
        super().__init__(doc, selection, parent)
        self.viewport = viewport  # the view probed last (or the main one)
        self.viewports = [viewport]
        lay = QtWidgets.QVBoxLayout(self)
        lay.setContentsMargins(6, 6, 6, 6)
        self.active_box = QtWidgets.QCheckBox(tr("probe mode (P): click the surface"))
        self.active_box.setToolTip(tr("a left click on an object shows n, l, r, v there and "
                                      "the terms of I = Ia ka + Id kd (n.l) + Is ks (r.v)^n"))
        self.active_box.toggled.connect(self.set_active)
        lay.addWidget(self.active_box)
        legend = QtWidgets.QLabel(tr("arrows: n white, l yellow, r cyan, v magenta"))
        legend.setWordWrap(True)
        lay.addWidget(legend)
        self.text = mono_label(tr("(no point probed)"))
        self.text.setAlignment(QtCore.Qt.AlignmentFlag.AlignLeft | QtCore.Qt.AlignmentFlag.AlignTop)
        lay.addWidget(self.text, 1)
        # the point and the terms: side by side where the dock is wide enough (the strip
        # under the view), one above the other in a narrow column
        self._blocks: tuple[list[str], list[str]] | None = None
        self._watched = None  # the scroll area's viewport, whose width decides
        self.result: ProbeResult | None = None
        self._pick_at: tuple[int, int] | None = None
        self._picked: tuple | None = None  # (object, cell, weights, world point) picked last
        self._arrows: list = []
        self._arrow_view = None  # the viewport the arrows are drawn in
        self._scale_observer = None
        self._observers: dict = {}  # vtk interactor -> (viewport, observer tag)
        self.active = False
        self._timer = QtCore.QTimer(self, singleShot=True, interval=80)
        # a re-pick after an edit keeps the arrows only if they are shown (not after
        # probe mode went off)
        self._timer.timeout.connect(lambda: self._pick_at and self.pick(
            *self._pick_at, arrows=bool(self._arrows)))
        # a RELIT edit: once the views have the new scene (after every listener), coalesced
        self._relight = QtCore.QTimer(self, singleShot=True, interval=0)
        self._relight.timeout.connect(lambda: self._picked is not None and self._evaluate(
            arrows=bool(self._arrows)))

    def set_views(self, viewports) -> None:
        """Probe in these views from now on (the split view's panes, or the main view).

        The old views' arrows and click observers go (call before closing them).
        """
        was = self.active
        self.set_active(False)
        self._clear_arrows()
        self.viewports = list(viewports)
        self.viewport = self.viewports[0]
        self.result, self._pick_at, self._picked = None, None, None
        self._blocks = None
        self.text.setText(tr("(no point probed)"))
        self.set_active(was)
        self.result_changed.emit()

    def set_active(self, on: bool) -> None:
        """Turn probe mode on or off (left clicks pick instead of rotating while on)."""
        on = bool(on)
        if on == self.active:
            return
        self.active = on
        self.active_box.blockSignals(True)
        self.active_box.setChecked(on)
        self.active_box.blockSignals(False)
        if on:
            for vp in self.viewports:
                iren = vp.interactor.iren.interactor
                tag = iren.AddObserver(vtkCommand.LeftButtonPressEvent, self._on_click, 10.0)
                self._observers[iren] = (vp, tag)
        else:
            for iren, (_vp, tag) in self._observers.items():
                iren.RemoveObserver(tag)
            self._observers = {}
            self._clear_arrows()  # the arrows belong to probe mode: they go with it
            for vp in self.viewports:
                vp.request_render()

    def _on_click(self, iren, _event) -> None:
        vp, tag = self._observers.get(iren, (None, None))
        if vp is None:
            return
        x, y = iren.GetEventPosition()
        self.pick(x, y, vp)
        cmd = iren.GetCommand(tag)
        if cmd is not None:
            cmd.SetAbortFlag(1)  # no camera rotation from a probe click

    def pick(self, x: int, y: int, viewport=None, arrows: bool = True) -> ProbeResult | None:
        """Probe at display position ``(x, y)`` (VTK's: origin bottom left) of ``viewport``.

        ``viewport`` is one of :meth:`set_views`' (default: the one probed last); its own
        scene is evaluated (a split pane's method). ``arrows``: draw n, l, r, v there.
        """
        if viewport is not None:
            self.viewport = viewport
        view = self.viewport.view
        self._pick_at = (x, y)
        hit = pick_surface(view, x, y)
        if hit is None:
            self._blocks = None
            self.text.setText(tr("(missed: no surface there)"))
            self.result = None
            self._clear_arrows()
            self.viewport.request_render()
            self.result_changed.emit()
            return None
        self._picked = (hit.index, hit.cell, hit.weights, hit.point)
        return self._evaluate(arrows)

    def _evaluate(self, arrows: bool) -> ProbeResult | None:
        """The numbers and arrows of the point picked last, in the scene as it is now."""
        view = self.viewport.view
        index, cell, weights, point = self._picked
        if index >= len(view.objects) or cell >= len(view.objects[index].mesh.faces):
            return None
        res = probe_point(view.scene, view, index, cell, weights, point)
        self.result = res
        point = format_point(res, view.scene)
        title = getattr(self.viewport, "pane_title", "")
        if title:
            point.insert(0, tr("in the pane \"{0}\"").format(title))
        self._blocks = (point, format_terms(res, view.scene))
        self._arrange()
        self.text.setToolTip(tr("the factors:") + "\n" + format_factors(res, view.scene))
        if arrows:
            self._draw_arrows(res)
        self.result_changed.emit()
        return res

    def _available_width(self) -> int:
        """The width the panel may take: its scroll area's, when it is in one."""
        parent = self.parentWidget()
        if parent is not None and parent is not self._watched:
            if self._watched is not None:
                self._watched.removeEventFilter(self)
            self._watched = parent
            parent.installEventFilter(self)
        m = self.layout().contentsMargins()
        return (parent.width() if parent is not None else self.width()) - m.left() - m.right()

    def _arrange(self) -> None:
        """Lay the point's and the terms' lines out for the width the panel has."""
        if self._blocks is None:
            return
        point, terms = self._blocks
        fm = QtGui.QFontMetrics(self.text.font())
        both = side_by_side(point, terms)
        fits = max(fm.horizontalAdvance(x) for x in both) <= self._available_width() - 4
        text = "\n".join(both if fits else [*point, "", *terms])
        if text != self.text.text():
            self.text.setText(text)

    def eventFilter(self, obj, event) -> bool:  # noqa: N802 - Qt's name
        """Re-arrange the text when the scroll area around the panel changes width."""
        if obj is self._watched and event.type() == QtCore.QEvent.Type.Resize:
            self._arrange()
        return False

    def _on_doc_change(self, key: str) -> None:
        # the camera moved (the document's camera changed): the same surface point seen
        # from the new eye (v, r.v and the specular term change), not whatever now lies
        # under the old screen position
        if Change(key).camera:
            if self.result is not None and self._picked is not None:
                from vislight_ui.light_handles import to_display

                # where the point is on screen now: a later edit re-picks there
                x, y, _ = to_display(self.viewport.view.renderer, self._picked[3])
                self._pick_at = (int(round(x)), int(round(y)))
                self._evaluate(arrows=bool(self._arrows))  # arrows only if shown
            return
        if Change(key).kind in RELIT:
            if self.result is not None and self._picked is not None:
                self._relight.start()
            return
        super()._on_doc_change(key)

    def refresh(self) -> None:
        """Re-evaluate the probed point after a change (same screen position)."""
        if self.result is not None and self._pick_at is not None:
            self._timer.start()

    def arrow_length(self) -> float:
        """The arrows' world length now: :data:`ARROW_PX` pixels at the probed point."""
        if self.result is None or self._arrow_view is None:
            return 0.0
        return ARROW_PX * pixel_size(self._arrow_view.view.renderer, self.result.point)

    def _draw_arrows(self, res: ProbeResult) -> None:
        vectors = (("n", unit(res.normal)), ("l", res.l), ("r", res.r), ("v", res.v))
        if not (self._arrows and self._arrow_view is self.viewport):
            self._clear_arrows()
            plotter = self.viewport.interactor
            self._arrow_view = self.viewport
            for name, _vec in vectors:
                # a unit arrow along x, aimed, placed and scaled per frame: a fixed length
                # on screen
                arrow = pv.Arrow(start=(0.0, 0.0, 0.0), direction=(1.0, 0.0, 0.0), scale=1.0,
                                 tip_length=0.25, tip_radius=0.06, shaft_radius=0.02)
                actor = plotter.add_mesh(arrow, color=ARROW_COLORS[name], reset_camera=False,
                                         pickable=False, name=f"probe-{name}", lighting=False)
                self._arrows.append(actor)
            self._scale_observer = self.viewport.view.renderer.AddObserver(
                vtkCommand.StartEvent, self._scale_arrows)
        # the arrows shown are aimed again, not made again (add_mesh costs ~40 ms an arrow
        # here, and a light drag re-lights the point every frame)
        for actor, (_name, vec) in zip(self._arrows, vectors):
            aim(actor, vec)
            actor.SetPosition(*res.point)
        self._scale_arrows()
        self.viewport.request_render()

    def _scale_arrows(self, *_a) -> None:
        size = self.arrow_length()
        for a in self._arrows:
            a.SetScale(size, size, size)

    def _clear_arrows(self) -> None:
        view = self._arrow_view
        if view is not None:
            if self._scale_observer is not None:
                view.view.renderer.RemoveObserver(self._scale_observer)
            for a in self._arrows:
                view.interactor.remove_actor(a, render=False)
            view.request_render()
        self._scale_observer = None
        self._arrows = []
        self._arrow_view = None

    def detach(self) -> None:
        """Stop following the document and drop the arrows."""
        super().detach()
        self.set_active(False)
        self._clear_arrows()
