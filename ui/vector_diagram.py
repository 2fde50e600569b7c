"""The lecture's vector figure, live: n, l, r, v and h at the probed point, in the n-l plane.

The slide of the specular term draws the surface as a line, the normal n up, l towards
the light, its mirror image r, the viewer's v, the angle theta between n and l (and
between n and r) and alpha between r and v, and the cos^n lobe round r. This dock draws
that figure for the point the probe picked (:class:`vislight_ui.probe.QtProbePanel`), for
the light selected in the Light panel, and draws it again whenever the probe's result
changes: a new click, the light moved, the camera moved, the material or the shading
changed (the probe lights the same surface point again after each of these).

**The plane.** The figure is the plane of n and l (it holds r too: r = 2 (n.l) n - l), with
n up and l on the left, as on the slide. The viewer is generally not in it: v (and, for
Blinn-Phong, the half-vector h) is drawn *projected* onto the plane, dashed, and the
caption says by how many degrees it leaves it; the angle alpha written is the angle in
space, arccos(r.v), not the projected one. (A second diagram of the r-v plane would show
alpha true but lose the slide's single picture, in which the mirror law, n.l and the lobe
round r are read together; the projection keeps that picture and says what it hides.)
When l is along n the plane is the one of n and v.

**The lobe.** A polar curve of the specular factor: for Phong (and the lecture's model,
whose exponent is fixed at 8) ``cos^n`` of the angle from r, round r, so a viewer along v
sees the factor where v's direction meets the curve; for Blinn-Phong ``(n.h)^n`` round n,
in h's angle from n (the half-vector's exponent). Lambert has none.

Drawn with QPainter: about a millisecond a redraw (``docs/gui.md`` gives the figure
measured), so the figure follows a drag.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from PySide6 import QtCore, QtGui, QtWidgets
from vislight_ui.panels.base import QtPanel
from vislight_ui.probe import ARROW_COLORS
from vislight_ui.translation import tr

from vislight.core.lighting import LECTURE_SHININESS, reflect
from vislight.core.transforms import unit

#: the colours of the arrows: the probe's 3D arrows' (n white, l yellow, r cyan, v magenta),
#: h green, the lobe red (the Specular lobe chart's curve)
COLORS = {**ARROW_COLORS, "h": (0.35, 0.9, 0.35), "lobe": (0.95, 0.3, 0.25)}
#: the figure's background: the 3D view's, so the arrows' colours are the same there
BACKGROUND = (0.09, 0.09, 0.1)
#: a vector leaving the plane by less than this (degrees) is said to lie in it
IN_PLANE_DEG = 0.5
#: the lobe is drawn where the factor is above this
LOBE_FLOOR = 1e-3


@dataclass(frozen=True)
class VectorFigure:
    """The vectors of one light at one point, and the figure's plane (all unit, world).

    ``ex``, ``ey`` span the plane (``ey`` = n, ``ex`` away from l's side: l is drawn on
    the left), ``ez`` is its normal. Angles are in degrees.
    """

    light: int
    n: np.ndarray
    l: np.ndarray  # noqa: E741 - the lecture's names
    r: np.ndarray
    v: np.ndarray
    h: np.ndarray
    ex: np.ndarray
    ey: np.ndarray
    ez: np.ndarray
    model: str
    exponent: float | None
    """The lobe's exponent (the shininess; 8 for the lecture model; None: Lambert)."""

    def xy(self, name: str) -> np.ndarray:
        """A vector's coordinates in the plane (x right, y up along n): its projection."""
        a = getattr(self, name)
        return np.array([a @ self.ex, a @ self.ey])

    def out_of_plane(self, name: str) -> float:
        """How far a vector leaves the plane of n and l, in degrees (0 for n, l, r)."""
        return float(np.degrees(np.arcsin(min(abs(float(getattr(self, name) @ self.ez)), 1.0))))

    @property
    def theta(self) -> float:
        """The angle between n and l (and between n and r), degrees."""
        return _angle(self.n, self.l)

    @property
    def alpha(self) -> float:
        """The angle between r and v in space, degrees."""
        return _angle(self.r, self.v)

    @property
    def half_angle(self) -> float:
        """The angle between n and h, degrees (Blinn-Phong's lobe variable)."""
        return _angle(self.n, self.h)

    @property
    def lobe_axis(self) -> str | None:
        """What the lobe is drawn round: ``"r"`` (Phong, lecture), ``"n"`` (Blinn-Phong)."""
        if self.exponent is None:
            return None
        return "n" if self.model == "blinn-phong" else "r"

    @property
    def factor(self) -> float:
        """The specular factor at this v: (r.v)^n, or (n.h)^n for Blinn-Phong.

        The corrected models give none where n.l <= 0 (the shader's test); the lecture's
        shader has no such test.
        """
        if self.exponent is None:
            return 0.0
        if self.model != "lecture" and float(self.n @ self.l) <= 0.0:
            return 0.0
        c = self.n @ self.h if self.model == "blinn-phong" else self.r @ self.v
        return float(max(float(c), 0.0) ** self.exponent)


def _angle(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.degrees(np.arccos(np.clip(float(a @ b), -1.0, 1.0))))


def _perpendicular(n: np.ndarray) -> np.ndarray:
    """Some unit vector perpendicular to unit ``n``."""
    axis = np.eye(3)[int(np.argmin(np.abs(n)))]
    return unit(axis - (axis @ n) * n)


def vector_figure(normal, l, v, model: str, shininess: float, light: int = 0) -> VectorFigure:  # noqa: E741
    """The figure of one light at a point.

    Parameters
    ----------
    normal, l, v : sequence of 3 float
        The normal lit with (any length), the unit vector towards the light and the one
        towards the viewer, world space (the probe's).
    model : str
        The object's lighting model (``phong``, ``blinn-phong``, ``lecture``, ``lambert``).
    shininess : float
        The material's exponent (the lecture's model uses 8 whatever it is).
    light : int
        The scene's index of the light.

    Examples
    --------
    A light 60 degrees from the normal, the viewer on the mirror side, 30 degrees off r:

    >>> import numpy as np
    >>> s, c = np.sin(np.radians(60)), np.cos(np.radians(60))
    >>> f = vector_figure([0, 0, 2], [-s, 0, c], [np.sin(np.radians(30)), 0,
    ...                   np.cos(np.radians(30))], "phong", 10)
    >>> round(f.theta, 6), round(f.alpha, 6), f.xy("r").round(6).tolist()
    (60.0, 30.0, [0.866025, 0.5])
    """
    n = unit(np.asarray(normal, float))
    lv = unit(np.asarray(l, float))
    vv = unit(np.asarray(v, float))
    r = reflect(-lv[None], n[None])[0]
    h = unit(lv + vv) if np.linalg.norm(lv + vv) > 1e-12 else n.copy()
    side = lv - (lv @ n) * n
    if np.linalg.norm(side) > 1e-9:
        ex = -unit(side)  # l on the left
    else:  # l along n: the plane of n and v (v on the right)
        side = vv - (vv @ n) * n
        ex = unit(side) if np.linalg.norm(side) > 1e-9 else _perpendicular(n)
    ez = np.cross(ex, n)
    exponent = None if model == "lambert" else (
        float(LECTURE_SHININESS) if model == "lecture" else float(shininess))
    return VectorFigure(light, n, lv, r, vv, h, ex, n, ez, model, exponent)


def lobe_curve(fig: VectorFigure, samples: int = 97) -> np.ndarray:
    """The lobe as points of the plane ``(k, 2)``: radius = the factor, round its axis.

    Sampled where the factor is above :data:`LOBE_FLOOR` (a high exponent's narrow lobe
    gets every sample), from the axis' direction out to either side.
    """
    if fig.lobe_axis is None:
        return np.zeros((0, 2))
    ax, ay = fig.xy(fig.lobe_axis)
    centre = np.arctan2(ay, ax)
    reach = float(np.arccos(LOBE_FLOOR ** (1.0 / fig.exponent)))
    d = np.linspace(-reach, reach, samples)
    rho = np.maximum(np.cos(d), 0.0) ** fig.exponent
    return np.column_stack([rho * np.cos(centre + d), rho * np.sin(centre + d)])


def caption_lines(fig: VectorFigure | None, *, shown_for: int | None = None) -> list[str]:
    """What the caption under the figure says (translated): the lobe and the plane.

    The angles are written on the figure. ``shown_for``: the light selected in the Light
    panel when it is off and ``fig``'s light is drawn instead.
    """
    if fig is None:
        return [tr("Probe a point (View > Probe a point, or the key P) to see n, l, r, v "
                   "and h there.")]
    lines = []
    if shown_for is not None:
        lines.append(tr("light {0} is off: light {1} shown").format(shown_for, fig.light))
    if fig.exponent is None:
        lines.append(tr("Lambert: no specular term, no lobe"))
    elif fig.model == "blinn-phong":
        lines.append(tr("lobe: Blinn-Phong (n·h)^n round n, the half-vector's exponent "
                        "n = {0}; here {1}").format(f"{fig.exponent:g}", f"{fig.factor:.3f}"))
    elif fig.model == "lecture":
        lines.append(tr("lobe: the lecture's (r·v)^8 round r; here {0}").format(
            f"{fig.factor:.3f}"))
    else:
        lines.append(tr("lobe: Phong (r·v)^n round r, n = {0}; here {1}").format(
            f"{fig.exponent:g}", f"{fig.factor:.3f}"))
    if float(fig.n @ fig.l) <= 0.0:
        lines.append(tr("n·l ≤ 0: the light is behind the surface here"))
    away = fig.out_of_plane("v")
    if away >= IN_PLANE_DEG:
        what = "v, h" if fig.model == "blinn-phong" else "v"
        lines.append(tr("dashed {0}: projected onto the plane of n and l; v leaves it by "
                        "{1}° (α is the angle in space)").format(what, f"{away:.1f}"))
    else:
        lines.append(tr("v lies in the plane of n and l"))
    return lines


def figure_notes(fig: VectorFigure) -> list[str]:
    """The figure's own labels, top left: the light, n.l and r.v (translated)."""
    dots = f"n·l {float(fig.n @ fig.l):.3f}   r·v {float(fig.r @ fig.v):.3f}"
    if fig.model == "blinn-phong":
        dots += f"   n·h {float(fig.n @ fig.h):.3f}"
    return [tr("light {0}").format(fig.light), dots]


#: where a label may go when its place is taken: offsets in label widths and heights
_NUDGES = ((0, 0), (1, 0), (-1, 0), (0, -1), (0, 1), (1, -1), (-1, -1), (1, 1), (-1, 1),
           (2, 0), (-2, 0), (0, -2), (0, 2), (2, -1), (-2, -1), (2, 1), (-2, 1))


def _qcolor(rgb, alpha: float = 1.0) -> QtGui.QColor:
    return QtGui.QColor.fromRgbF(*rgb, alpha)


class QtVectorCanvas(QtWidgets.QWidget):
    """The figure itself, painted with QPainter (scales with the widget).

    After each paint, :attr:`drawn` holds what was drawn, in widget pixels: each arrow's
    ``(start, end)`` by name, the arcs' ``(centre, radius, start deg, span deg)``, the
    lobe's points; :attr:`paint_ms` the time the paint took.
    """

    def __init__(self, parent=None):
        super().__init__(parent)
        self.figure: VectorFigure | None = None
        self.drawn: dict = {}
        self.paint_ms = 0.0
        self.setMinimumSize(200, 100)
        self.setSizePolicy(QtWidgets.QSizePolicy.Policy.Expanding,
                           QtWidgets.QSizePolicy.Policy.Expanding)

    def set_figure(self, fig: VectorFigure | None) -> None:
        """Draw ``fig`` (None: an empty plane) at the next paint."""
        self.figure = fig
        self.update()

    def sizeHint(self) -> QtCore.QSize:  # noqa: N802 - Qt's name
        """The size the dock's layout prefers: the right column's width, the strip's height.

        The figure takes whatever its dock has; a short preferred height keeps the dock
        from scrolling in the strip under the view of a compact window.
        """
        return QtCore.QSize(320, 100)

    def geometry_for(self, w: int, h: int) -> tuple[QtCore.QPointF, float]:
        """The point's place and the arrows' length (px) in a ``w`` x ``h`` widget.

        Room for the labels above the arrows, a fifth of the height under the surface
        (the object's side, where a vector behind the surface points).
        """
        top = 18.0
        length = max(20.0, min(0.42 * w, 0.8 * h - top))
        return QtCore.QPointF(w / 2.0, top + length), length

    def paintEvent(self, _event) -> None:  # noqa: N802 - Qt's name
        """Paint the surface, the lobe, the arcs, the arrows, then their labels."""
        timer = QtCore.QElapsedTimer()
        timer.start()
        p = QtGui.QPainter(self)
        p.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing)
        p.fillRect(self.rect(), _qcolor(BACKGROUND))
        o, length = self.geometry_for(self.width(), self.height())
        self.drawn = {"point": (o.x(), o.y()), "length": length, "arrows": {}, "arcs": {},
                      "labels": {}}
        self._labels: list[tuple[str, str, np.ndarray, tuple, bool]] = []
        fig = self.figure

        room = self.height() - o.y() - 4.0  # under the surface

        def at(xy, scale=length) -> QtCore.QPointF:
            """A vector's tip; one behind the surface shortened to fit (its angle kept)."""
            x, y = scale * float(xy[0]), scale * float(xy[1])
            if -y > room:
                x, y = x * room / -y, -room
            return QtCore.QPointF(o.x() + x, o.y() - y)

        if fig is not None and fig.lobe_axis is not None:
            pts = lobe_curve(fig)
            poly = QtGui.QPolygonF([o, *(at(q) for q in pts), o])
            p.setPen(QtGui.QPen(_qcolor(COLORS["lobe"]), 1.5))
            p.setBrush(_qcolor(COLORS["lobe"], 0.22))
            p.setClipRect(QtCore.QRectF(0, 0, self.width(), o.y()))  # the surface hides the rest
            p.drawPolygon(poly)
            p.setClipping(False)
            self.drawn["lobe"] = [(q.x(), q.y()) for q in poly]
        self._surface(p, o)
        if fig is not None:
            self._arcs(p, fig, o, length)
            names = ["n", "l", "r", "v"] + (["h"] if fig.model == "blinn-phong" else [])
            for name in names:
                dashed = name in ("v", "h") and fig.out_of_plane(name) >= IN_PLANE_DEG
                self._arrow(p, name, o, at(fig.xy(name)), dashed)
            font = p.font()
            font.setBold(False)
            font.setItalic(False)
            p.setFont(font)
            fm = QtGui.QFontMetricsF(font)
            notes = []  # bottom left, under the surface (the object's side)
            lines = figure_notes(fig)
            for k, line in enumerate(lines):
                y = self.height() - 3 - (len(lines) - k) * fm.height()
                rect = QtCore.QRectF(6, y, fm.horizontalAdvance(line) + 4, fm.height())
                p.setPen(QtCore.Qt.PenStyle.NoPen)
                p.setBrush(_qcolor(BACKGROUND, 0.8))
                p.drawRect(rect)
                p.setPen(_qcolor((0.85, 0.85, 0.85)))
                p.drawText(rect, QtCore.Qt.AlignmentFlag.AlignCenter, line)
                notes.append(rect)
            self._place_labels(p, notes)
        p.end()
        self.paint_ms = timer.nsecsElapsed() / 1e6

    def _surface(self, p: QtGui.QPainter, o: QtCore.QPointF) -> None:
        """The surface as a line through the point, hatched on the object's side."""
        w = self.width()
        pen = QtGui.QPen(_qcolor((0.75, 0.75, 0.75)), 2.0)
        p.setPen(pen)
        p.drawLine(QtCore.QPointF(8, o.y()), QtCore.QPointF(w - 8, o.y()))
        p.setPen(QtGui.QPen(_qcolor((0.5, 0.5, 0.5)), 1.0))
        for x in range(14, w - 8, 12):
            p.drawLine(QtCore.QPointF(x, o.y()), QtCore.QPointF(x - 8, o.y() + 8))
        p.setBrush(_qcolor((1, 1, 1)))
        p.setPen(QtCore.Qt.PenStyle.NoPen)
        p.drawEllipse(o, 3.0, 3.0)

    def _arrow(self, p: QtGui.QPainter, name: str, o: QtCore.QPointF, tip: QtCore.QPointF,
               dashed: bool) -> None:
        color = _qcolor(COLORS[name])
        pen = QtGui.QPen(color, 2.0)
        if dashed:
            pen.setStyle(QtCore.Qt.PenStyle.DashLine)
        p.setPen(pen)
        p.drawLine(o, tip)
        d = np.array([tip.x() - o.x(), tip.y() - o.y()])
        size = float(np.hypot(*d))
        self.drawn["arrows"][name] = ((o.x(), o.y()), (tip.x(), tip.y()))
        if size < 1.0:
            return
        u = d / size
        head = min(9.0, 0.4 * size)
        back = np.array([tip.x(), tip.y()]) - head * u
        side = np.array([-u[1], u[0]]) * head * 0.45
        p.setPen(QtCore.Qt.PenStyle.NoPen)
        p.setBrush(color)
        p.drawPolygon(QtGui.QPolygonF([tip, QtCore.QPointF(*(back + side)),
                                       QtCore.QPointF(*(back - side))]))
        self._labels.append((name, name, np.array([tip.x(), tip.y()]) + 10.0 * u,
                             COLORS[name], True))

    def _place_labels(self, p: QtGui.QPainter, taken: list[QtCore.QRectF]) -> None:
        """Draw the labels collected, each moved off the ones before it, on a dark box.

        An arc's label (``key`` not a vector's name) extends away from the point, beside
        the arc's outer arm, so that it covers none of the arrows inside the angle.
        """
        placed: list[QtCore.QRectF] = list(taken)
        o = self.drawn["point"]
        bounds = QtCore.QRectF(self.rect()).adjusted(1, 1, -1, -1)
        for key, text, centre, rgb, bold in self._labels:
            font = p.font()
            font.setBold(bold)
            font.setItalic(bold)  # the vectors' names in bold italic, as the slides write them
            p.setFont(font)
            fm = QtGui.QFontMetricsF(font)
            w, h = fm.horizontalAdvance(text) + 4, fm.height()
            c = centre.astype(float).copy()
            if not bold:  # an arc's label: beside its anchor, on the far side from the point
                c[0] += (w / 2 - 2) * (1.0 if c[0] >= o[0] else -1.0)
            rect = None
            for dx, dy in _NUDGES:  # the first place near the anchor that is free
                rect = QtCore.QRectF(c[0] + dx * w - w / 2, c[1] + dy * h - h / 2, w, h)
                rect.moveLeft(min(max(rect.left(), bounds.left()), bounds.right() - w))
                rect.moveTop(min(max(rect.top(), bounds.top()), bounds.bottom() - h))
                if not any(q.intersects(rect) for q in placed):
                    break
            placed.append(rect)
            p.setPen(QtCore.Qt.PenStyle.NoPen)
            p.setBrush(_qcolor(BACKGROUND, 0.75))
            p.drawRoundedRect(rect, 3, 3)
            p.setPen(_qcolor(rgb))
            p.drawText(rect, QtCore.Qt.AlignmentFlag.AlignCenter, text)
            self.drawn["labels"][key] = (rect.x(), rect.y(), rect.width(), rect.height(), text)

    def _arcs(self, p: QtGui.QPainter, fig: VectorFigure, o: QtCore.QPointF,
              length: float) -> None:
        """The arcs: theta between n and l and n and r, alpha between r and v (projected)."""

        def deg(name: str) -> float:
            x, y = fig.xy(name)
            return float(np.degrees(np.arctan2(y, x)))

        arcs = [("theta_l", "n", "l", 0.3, COLORS["l"], f"θ {fig.theta:.1f}°"),
                ("theta_r", "n", "r", 0.3, COLORS["r"], "θ")]
        up = deg("n")
        if np.hypot(*fig.xy("v")) > 0.05:  # v not (nearly) across the plane
            arcs.append(("alpha", "r", "v", 0.55, COLORS["v"], f"α {fig.alpha:.1f}°"))
        for key, a, b, frac, rgb, label in arcs:
            start = deg(a)
            span = (deg(b) - start + 180.0) % 360.0 - 180.0
            if abs(span) < 0.5:
                continue
            radius = frac * length
            rect = QtCore.QRectF(o.x() - radius, o.y() - radius, 2 * radius, 2 * radius)
            p.setPen(QtGui.QPen(_qcolor(rgb, 0.9), 1.2))
            p.setBrush(QtCore.Qt.BrushStyle.NoBrush)
            p.drawArc(rect, int(round(start * 16)), int(round(span * 16)))
            self.drawn["arcs"][key] = ((o.x(), o.y()), radius, start, span)
            # the label beside the arm further from n, a little beyond it
            ends = (start, start + span)
            outer = max(ends, key=lambda a: abs((a - up + 180.0) % 360.0 - 180.0))
            beyond = np.sign((outer - up + 180.0) % 360.0 - 180.0) or 1.0
            where = np.radians(outer + 8.0 * beyond)
            self._labels.append((key, label, np.array([o.x() + radius * np.cos(where),
                                                       o.y() - radius * np.sin(where)]), rgb, False))


class QtVectorDiagram(QtPanel):
    """The Vectors dock: the figure of the probed point and its caption.

    Parameters
    ----------
    doc, selection
        As every panel's.
    probe : QtProbePanel
        Whose result is drawn (its ``result_changed`` signal redraws).
    selected_light : callable, optional
        The scene index of the light selected in the Light panel (default: the first).
    """

    title = "Vectors"

    def __init__(self, doc, selection, probe, selected_light: Callable[[], int] | None = None,
                 parent=None):
        super().__init__(doc, selection, parent)
        self.probe = probe
        self.selected_light = selected_light or (lambda: 0)
        self.figure: VectorFigure | None = None
        lay = QtWidgets.QVBoxLayout(self)
        lay.setContentsMargins(4, 4, 4, 4)
        lay.setSpacing(3)
        self.canvas = QtVectorCanvas()
        self.canvas.setToolTip(tr(
            "The plane of n and l at the probed point, as the lecture draws it:\n"
            "the surface a line, n up, l towards the light, r its mirror image,\n"
            "v towards the viewer, h halfway between l and v.\n"
            "θ: between n and l (and n and r); α: between r and v.\n"
            "Dashed: a vector out of the plane, projected onto it.\n"
            "The red curve: the specular factor round r (Blinn-Phong: round n)."))
        lay.addWidget(self.canvas, 1)
        self.caption = QtWidgets.QLabel()
        self.caption.setTextFormat(QtCore.Qt.TextFormat.PlainText)
        self.caption.setWordWrap(True)
        font = self.caption.font()
        font.setPointSizeF(font.pointSizeF() * 0.9)
        self.caption.setFont(font)
        lay.addWidget(self.caption)
        probe.result_changed.connect(self.redraw)
        self.redraw()

    def refresh(self) -> None:
        """A new scene or other objects: the probe's result says what is left to draw."""
        self.redraw()

    def redraw(self) -> None:
        """Draw the probe's result for the selected light (or the first one lit)."""
        res = self.probe.result
        self.figure, shown_for = None, None
        if res is not None and res.lights:
            want = self.selected_light()
            chosen = [lp for lp in res.lights if lp.index == want]
            lp = chosen[0] if chosen else res.lights[0]
            if not chosen:
                shown_for = want
            scene = self.probe.viewport.view.scene  # the pane's own scene in a split view
            if res.index < len(scene.objects):
                self.figure = vector_figure(
                    res.normal, lp.l, res.v, scene.shading_for(res.index).model,
                    scene.objects[res.index].material.shininess, lp.index)
        if res is not None and not res.lights:
            lines = [tr("no light on: no vectors to draw")]
        else:
            lines = caption_lines(self.figure, shown_for=shown_for)
        self.caption.setText("\n".join(lines))
        self.canvas.set_figure(self.figure)
