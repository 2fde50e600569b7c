"""The lecture's "powers of cosine" plot: cos^n against angle, for the current shininess.

The red curve follows the object's model: (r.v)^n for Phong, (n.h)^n for Blinn-Phong (the
angle is then between n and h), n = 8 for the lecture model, none for Lambert.

While the shininess slider moves only the red curve and its caption are redrawn, blitted
over a cached background (a full matplotlib draw costs tens of milliseconds here), and at
most four times a second, so the drag keeps the 3D view's frame rate.
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtCore, QtWidgets
from vislight_ui.panels.base import QtPanel
from vislight_ui.translation import tr

from vislight.core.lighting import LECTURE_SHININESS
from vislight.core.regimes import highlight_width_deg
from vislight.scene.changes import Kind

#: exponents drawn in grey for comparison
REFERENCE_EXPONENTS = (1, 2, 8, 32, 128)


def lobe(angles_deg: np.ndarray, n: float) -> np.ndarray:
    """``max(cos(a), 0)^n``: the specular factor at angle ``a`` between r and v."""
    return np.maximum(np.cos(np.radians(angles_deg)), 0.0) ** n


def caption(n: float, model: str) -> str:
    """The chart's caption for the object's model: which lobe the red curve is."""
    if model == "lambert":
        return tr("Lambert: no specular term, no lobe")
    if model == "blinn-phong":
        w = highlight_width_deg(n, "blinn-phong")
        # short enough for the lobe's column (the axis says the angle is n to h)
        return tr("Blinn-Phong (n.h)^n, n = {0}: half-max {1} deg").format(f"{n:g}", f"{w:.1f}")
    w = highlight_width_deg(n, "phong") * 2.0  # full width in r-v angle
    who = tr("lecture: n fixed at 8") if model == "lecture" else f"n = {n:g}"
    return tr("cos^n ({0}): half-maximum width {1} deg").format(who, f"{w:.1f}")


class QtLobePlot(QtPanel):
    """cos^n for the current object's shininess beside a few others."""

    title = "Specular lobe"
    kinds = frozenset({Kind.MATERIAL, Kind.SHADING, Kind.OBJECT_SHADING})

    def __init__(self, doc, selection, parent=None):
        super().__init__(doc, selection, parent)
        self._layout = QtWidgets.QVBoxLayout(self)
        self._layout.setContentsMargins(0, 0, 0, 0)
        self.setMinimumHeight(180)
        self.figure = None
        self.shininess = None
        self.model = None
        self._timer = QtCore.QTimer(self, singleShot=True, interval=250)
        self._timer.timeout.connect(self.flush)

    def build(self) -> None:
        """Make the chart (matplotlib is imported here, after the first 3D frame)."""
        if self.figure is not None:
            return
        from matplotlib.backends.backend_qtagg import FigureCanvasQTAgg
        from matplotlib.figure import Figure

        lay = self._layout
        self.figure = Figure(figsize=(3.2, 2.4), dpi=90, layout="constrained")
        self.canvas = FigureCanvasQTAgg(self.figure)
        self.canvas.setMinimumHeight(180)
        lay.addWidget(self.canvas)
        self.ax = self.figure.add_subplot(111)
        self.angles = np.linspace(-90.0, 90.0, 361)
        for j, n in enumerate(REFERENCE_EXPONENTS):
            self.ax.plot(self.angles, lobe(self.angles, n), color="0.7", lw=0.8)
            y = 0.9 - 0.17 * j  # labels at different heights, where each curve passes
            a = float(np.degrees(np.arccos(y ** (1.0 / n))))
            self.ax.annotate(f"{n}", (a + 1.5, y), fontsize=7, color="0.45")
        (self.line,) = self.ax.plot(self.angles, lobe(self.angles, 1), color="C3", lw=2.0,
                                    animated=True)
        self.label = self.ax.text(0.5, 1.02, "", transform=self.ax.transAxes, fontsize=8,
                                  ha="center", va="bottom", clip_on=False, animated=True)
        self.ax.set_xlim(-90, 90)
        self.ax.set_ylim(0, 1.05)
        self.ax.set_xlabel(tr("angle between r and v (degrees)"), fontsize=8)
        self.ax.set_ylabel("cos^n", fontsize=8)
        self.ax.tick_params(labelsize=7)
        self.ax.set_title(" ", fontsize=8)  # room for the caption (drawn with the curve)
        self._background = None
        self.canvas.mpl_connect("draw_event", self._on_draw)
        self.flush()

    def _on_draw(self, _event) -> None:
        # a full draw (first show, resize): cache everything but the animated artists
        self._background = self.canvas.copy_from_bbox(self.figure.bbox)
        self._draw_animated()

    def _draw_animated(self) -> None:
        self.ax.draw_artist(self.line)
        self.ax.draw_artist(self.label)

    def refresh(self) -> None:
        """Schedule a redraw (at most one per timer period, however many edits)."""
        if not self._timer.isActive():
            self._timer.start()

    def flush(self) -> None:
        """Redraw now for the current object's shininess."""
        self._timer.stop()
        if self.figure is None:
            self.build()
            return
        model = self.doc.scene.shading_for(self.index).model
        n = LECTURE_SHININESS if model == "lecture" else float(
            self.doc.scene.objects[self.index].material.shininess)
        if (n, model) == (self.shininess, self.model):
            return
        if model != self.model:  # the axis names the angle the model's lobe is of
            self.ax.set_xlabel(tr("angle between n and h (degrees)") if model == "blinn-phong"
                               else tr("angle between r and v (degrees)"), fontsize=8)
            self._background = None  # the axes change: a full draw
        self.shininess, self.model = n, model
        self.line.set_ydata(lobe(self.angles, n))
        self.line.set_visible(model != "lambert")
        self.label.set_text(caption(n, model))
        if self._background is None:
            self.canvas.draw_idle()
            return
        self.canvas.restore_region(self._background)
        self._draw_animated()
        # update(), not canvas.blit(): blit repaints at once, and with an OpenGL widget in
        # the window each immediate repaint composites the whole window again
        self.canvas.update()

    def export(self, path, *, inputs=()) -> None:
        """Save the chart (PNG, SVG or PDF by the file name); ``inputs`` may not be replaced."""
        self.build()
        for a in (self.line, self.label):
            a.set_animated(False)
        try:
            from vislight.core.atomic_write import atomic_output

            with atomic_output(path, inputs=inputs) as tmp:
                self.figure.savefig(tmp, dpi=150)
        finally:
            for a in (self.line, self.label):
                a.set_animated(True)
            self.canvas.draw_idle()
